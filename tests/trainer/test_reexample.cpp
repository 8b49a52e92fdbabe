// swarm-trainer reexample's library part: new examples from the observations of episodes of
// the stored world, the weights and every other field kept, a version-1 file made version 2
// in the same world.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "swarm/policy/actor.hpp"
#include "swarm/trainer/reexample.hpp"
#include "swarm/trainer/rollout.hpp"
#include "swarm/world/config.hpp"

namespace sp = swarm::policy;
namespace st = swarm::trainer;
namespace sw = swarm::world;

namespace {

// A 3-UAV team of random actors with the meta of the version-1 test file (its training
// config overrides episode_length to 7 and the reward to paper).
std::vector<sp::Actor> v1_team() {
  const sp::Actor v1 =
      sp::load_actor(SWARM_SOURCE_DIR "/tests/data/models/v1_navigate_overridden.actor");
  std::vector<sp::Actor> team;
  for (int i = 0; i < 3; ++i) {
    sp::ActorMeta m = v1.meta;
    m.agent_index = i;
    sp::Actor a = sp::make_actor(m, {16, 16}, 40 + static_cast<std::uint64_t>(i));
    a.meta.format_version = 1;
    team.push_back(a);
  }
  return team;
}

}  // namespace

TEST(Reexample, ObservesEveryAgentAtEveryActedStep) {
  const std::vector<sp::Actor> team = v1_team();
  const sw::MissionParams p = st::params_from_meta(team[0].meta, "v1");
  ASSERT_EQ(p.episode_length, 7);
  const std::vector<std::vector<float>> obs = st::observe_episodes(p, team, 5, 3);
  ASSERT_EQ(obs.size(), 3u);
  for (const std::vector<float>& o : obs) EXPECT_EQ(o.size(), 3u * 7u * 18u);
  // The first is the reset observation of episode 0.
  sw::Rng rng(sw::episode_seed(5, 0));
  const sw::State s = sw::reset(p, rng);
  std::vector<float> first;
  sw::observe_all(p, s, first);
  EXPECT_EQ(std::vector<float>(obs[1].begin(), obs[1].begin() + 18),
            std::vector<float>(first.begin() + 18, first.begin() + 36));
  EXPECT_THROW(st::observe_episodes(p, {team[0], team[1]}, 5, 1), std::invalid_argument);
}

TEST(Reexample, KeepsWeightsAndFieldsAndTheWorld) {
  const std::vector<sp::Actor> team = v1_team();
  const std::vector<sp::Actor> fresh = st::reexample(team, "team", 1, 4);
  ASSERT_EQ(fresh.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const sp::ActorMeta& a = team[i].meta;
    const sp::ActorMeta& b = fresh[i].meta;
    ASSERT_EQ(fresh[i].layers.size(), team[i].layers.size());
    for (std::size_t l = 0; l < team[i].layers.size(); ++l) {
      EXPECT_TRUE(fresh[i].layers[l].w == team[i].layers[l].w);
      EXPECT_TRUE(fresh[i].layers[l].b == team[i].layers[l].b);
      EXPECT_EQ(fresh[i].layers[l].act, team[i].layers[l].act);
    }
    EXPECT_EQ(b.mission, a.mission);
    EXPECT_EQ(b.role, a.role);
    EXPECT_EQ(b.agent_index, a.agent_index);
    EXPECT_EQ(b.num_agents, a.num_agents);
    EXPECT_EQ(b.obs_layout, a.obs_layout);
    EXPECT_EQ(b.algorithm, a.algorithm);
    EXPECT_EQ(b.git_commit, a.git_commit);
    EXPECT_EQ(b.train_config, a.train_config);
    EXPECT_EQ(b.num_examples(), static_cast<std::size_t>(sp::kDefaultExamples));
    // Written and read back: version 2, in the world the version-1 file was trained in.
    const sp::Actor back = sp::decode_actor(sp::encode_actor(fresh[i]), "back");
    EXPECT_EQ(back.meta.format_version, 2u);
    EXPECT_EQ(sw::mission_yaml(st::params_from_meta(back.meta, "back"), ""),
              sw::mission_yaml(st::params_from_meta(a, "v1"), ""));
    EXPECT_EQ(st::params_from_meta(back.meta, "back").episode_length, 7);
    // The stored run: section is kept.
    const YAML::Node run = st::mission_from_meta(back.meta, "back").run;
    ASSERT_TRUE(run.IsMap());
    EXPECT_EQ(YAML::Dump(run), YAML::Dump(st::mission_from_meta(a, "v1").run));
  }
  // The same seed gives the same examples.
  EXPECT_EQ(st::reexample(team, "team", 1, 4)[0].meta.example_input, fresh[0].meta.example_input);
}

TEST(Reexample, RefusesATeamThatIsNotTheMissions) {
  std::vector<sp::Actor> team = v1_team();
  team.pop_back();
  try {
    st::reexample(team, "two", 1, 1);
    FAIL() << "two actors for three UAVs";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("two: 2 actor files, its mission has 3 agents"),
              std::string::npos)
        << e.what();
  }
  team = v1_team();
  std::swap(team[0], team[1]);
  EXPECT_THROW(st::reexample(team, "swapped", 1, 1), std::runtime_error);
}
