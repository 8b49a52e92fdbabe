// The model file's examples: several inputs chosen away from saturation, so that changing
// a weight changes an example output; and version-1 files (one example) still load.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "swarm/policy/actor.hpp"

namespace swarm::policy {
namespace {

ActorMeta nav_meta() {
  ActorMeta m;
  m.mission = "navigate";
  m.role = "uav";
  m.agent_index = 0;
  m.num_agents = 3;
  m.obs_dim = 18;
  m.act_dim = 2;
  m.obs_layout = "v2,p2,rel_landmarks6,rel_others4,comm4";
  m.algorithm = "maddpg";
  return m;
}

void reseal(std::vector<std::uint8_t>& b) {
  const std::uint64_t h = fnv1a64(b.data(), b.size() - 8);
  for (int i = 0; i < 8; ++i) b[b.size() - 8 + i] = static_cast<std::uint8_t>(h >> (8 * i));
}

// A trained actor's typical shape: outputs saturated at about -1 on real observations
// (big last-layer weights and bias), and a real observation whose comm inputs are 0.
Actor saturated_actor() {
  Actor a = make_actor(nav_meta(), {32, 32}, 11);
  a.layers.back().w *= 25.0f;
  a.layers.back().b.setConstant(-5.0f);
  return a;
}
std::vector<float> real_observation() {
  std::vector<float> obs(18, 0.0f);
  for (int i = 0; i < 14; ++i) obs[i] = 0.3f * std::sin(1.7f * static_cast<float>(i) + 0.2f);
  return obs;  // the last 4 (comm) stay 0, as in every navigate observation
}

// Flips `bit` of every weight and bias in the file (checksum recomputed) and returns the
// fraction the reader refuses.
double fraction_caught(const Actor& a, int bit) {
  const std::vector<std::uint8_t> good = encode_actor(a);
  std::size_t params = 0;
  for (const Layer& l : a.layers) params += static_cast<std::size_t>(l.w.size() + l.b.size());
  const std::size_t first = good.size() - 8 - 4 * params;
  std::size_t caught = 0;
  for (std::size_t k = 0; k < params; ++k) {
    std::vector<std::uint8_t> bad = good;
    bad[first + 4 * k + static_cast<std::size_t>(bit / 8)] ^= static_cast<std::uint8_t>(1u << (bit % 8));
    reseal(bad);
    try {
      decode_actor(bad, "flipped.model");
    } catch (const ModelError&) {
      ++caught;
    }
  }
  return static_cast<double>(caught) / static_cast<double>(params);
}

TEST(ModelExamples, ChosenExamplesAreAwayFromSaturation) {
  Actor a = saturated_actor();
  set_example(a, real_observation());
  EXPECT_GT(std::fabs(a.meta.example_output[0]), 0.998f);  // the old single example
  choose_examples(a, real_observation(), kDefaultExamples, 1);
  ASSERT_EQ(a.meta.num_examples(), static_cast<std::size_t>(kDefaultExamples));
  int unsaturated = 0;
  for (float y : a.meta.example_output) unsaturated += std::fabs(y) < 0.9f;
  // Some of the 2 x 32 outputs (the single example had none): this actor is saturated for
  // most inputs, and only inputs that real observations do not reach bring it off -1.
  EXPECT_GE(unsaturated, kDefaultExamples / 4);
  EXPECT_NO_THROW(validate_actor(a, "mem"));
  EXPECT_EQ(decode_actor(encode_actor(a), "mem").meta.num_examples(), a.meta.num_examples());
}

TEST(ModelExamples, ExamplesCatchWeightFlips) {
  Actor one = saturated_actor();
  set_example(one, real_observation());
  Actor several = saturated_actor();
  choose_examples(several, real_observation(), kDefaultExamples, 1);
  // Sign flips (bit 31) and a factor of 2 (bit 23, the lowest exponent bit).
  const double one_sign = fraction_caught(one, 31);
  const double sign = fraction_caught(several, 31);
  const double exponent = fraction_caught(several, 23);
  std::printf("weight flips caught: one saturated example %.3f (sign); %d chosen examples "
              "%.3f (sign), %.3f (x2)\n",
              one_sign, kDefaultExamples, sign, exponent);
  EXPECT_LT(one_sign, 0.5);  // what the issue found: most flips pass a saturated example
  EXPECT_GT(sign, 0.95);
  EXPECT_GT(exponent, 0.95);
}

TEST(ModelExamples, RandomActorExamplesCatchWeightFlips) {
  const Actor a = make_actor(nav_meta(), {16, 16}, 3);
  EXPECT_GT(fraction_caught(a, 31), 0.95);
}

TEST(ModelExamples, VersionOneFileStillLoads) {
  const Actor a = load_actor(SWARM_SOURCE_DIR "/tests/data/models/v1_navigate_overridden.actor");
  EXPECT_EQ(a.meta.format_version, 1u);
  EXPECT_EQ(a.meta.num_examples(), 1u);
  EXPECT_EQ(a.meta.obs_dim, 18);
  EXPECT_NE(a.meta.train_config.find("episode_length: 7"), std::string::npos);
  // Written again, it is a version-2 file with the same network and example.
  const Actor b = decode_actor(encode_actor(a), "mem");
  EXPECT_EQ(b.meta.format_version, 2u);
  EXPECT_EQ(b.meta.example_output, a.meta.example_output);
  EXPECT_TRUE(b.layers[0].w == a.layers[0].w);
}

}  // namespace
}  // namespace swarm::policy
