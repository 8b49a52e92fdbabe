// ActorRunner: same numbers as the reference forward pass, and run() never allocates.
#include <gtest/gtest.h>

#include <cmath>

#include "alloc_counter.hpp"
#include "swarm/policy/actor.hpp"

namespace swarm::policy {
namespace {

ActorMeta meta(int obs) {
  ActorMeta m;
  m.mission = "roundup";
  m.role = "pursuer";
  m.agent_index = 0;
  m.num_agents = 4;
  m.obs_dim = obs;
  return m;
}

TEST(ActorRunner, MatchesForwardAndExample) {
  const Actor a = make_actor(meta(16), {128, 128}, 11);
  ActorRunner runner(a);
  EXPECT_EQ(runner.obs_dim(), 16);
  EXPECT_EQ(runner.act_dim(), 2);
  float act[2];
  runner.run(a.meta.example_input.data(), act);
  EXPECT_NEAR(act[0], a.meta.example_output[0], 1e-6);
  EXPECT_NEAR(act[1], a.meta.example_output[1], 1e-6);
  std::vector<float> obs(16);
  for (int i = 0; i < 16; ++i) obs[i] = 3.0f * std::sin(static_cast<float>(i));
  const std::vector<float> ref = forward(a, obs);
  runner.run(obs.data(), act);
  EXPECT_NEAR(act[0], ref[0], 1e-6);
  EXPECT_NEAR(act[1], ref[1], 1e-6);
  EXPECT_LE(std::fabs(act[0]), 1.0f);
  EXPECT_LE(std::fabs(act[1]), 1.0f);
}

TEST(ActorRunner, HandComputedNetwork) {
  Actor a;
  a.meta = meta(2);
  Layer l1;
  l1.w.resize(2, 2);
  l1.w << 1, -1, 2, 0.5;
  l1.b.resize(2);
  l1.b << 0.5, -10;
  l1.act = Activation::kRelu;
  Layer l2;
  l2.w.resize(2, 2);
  l2.w << 0.25, 1, -0.5, 0;
  l2.b.resize(2);
  l2.b << 0, 0.1f;
  l2.act = Activation::kTanh;
  a.layers = {l1, l2};
  // in (1, 2): hidden = relu(1-2+0.5, 2+1-10) = (0, 0); out = tanh(0, 0.1).
  ActorRunner runner(a);
  const float obs[2] = {1, 2};
  float act[2];
  runner.run(obs, act);
  EXPECT_FLOAT_EQ(act[0], 0.0f);
  EXPECT_FLOAT_EQ(act[1], std::tanh(0.1f));
}

TEST(ActorRunner, RunDoesNotAllocate) {
  const Actor a = make_actor(meta(16), {128, 128}, 5);
  swarm::test::start_counting_allocations();
  ActorRunner runner(a);
  // The counter works: configuring allocates.
  EXPECT_GT(swarm::test::stop_counting_allocations(), 0u);
  std::vector<float> obs = a.meta.example_input;
  float act[2];
  runner.run(obs.data(), act);  // warm-up
  swarm::test::start_counting_allocations();
  for (int i = 0; i < 1000; ++i) {
    obs[i % 16] += 0.01f;
    runner.run(obs.data(), act);
  }
  EXPECT_EQ(swarm::test::stop_counting_allocations(), 0u);
}

TEST(ActorRunner, OutlivesTheActor) {
  float expected[2];
  std::vector<float> input;
  ActorRunner* runner = nullptr;
  {
    const Actor a = make_actor(meta(16), {8}, 2);
    input = a.meta.example_input;
    expected[0] = a.meta.example_output[0];
    expected[1] = a.meta.example_output[1];
    runner = new ActorRunner(a);
  }
  float act[2];
  runner->run(input.data(), act);
  delete runner;
  EXPECT_NEAR(act[0], expected[0], 1e-6);
  EXPECT_NEAR(act[1], expected[1], 1e-6);
}

}  // namespace
}  // namespace swarm::policy
