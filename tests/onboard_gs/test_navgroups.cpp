// Navigate in groups of three without DDS (world/groups.hpp): the ground station's groups
// (assigned on the places it flies, matched again at a replace) travel in its mission sample,
// and an onboard UAV builds from it exactly the group observation eval builds.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "swarm/groundstation/mission_run.hpp"
#include "swarm/link/validate.hpp"
#include "swarm/onboard/agent.hpp"
#include "swarm/policy/actor.hpp"
#include "swarm/world/groups.hpp"

namespace {

namespace gs = swarm::groundstation;
namespace world = swarm::world;
namespace policy = swarm::policy;
namespace link = swarm::link;

world::MissionParams six_in_groups() {
  world::MissionParams p = world::default_params(world::Mission::kNavigate);
  p.num_uavs = 6;
  p.num_landmarks = 6;
  p.group_size = 3;
  p.episode_length = 10;
  return p;
}

// A random-weight 3-UAV navigate actor of slot `i`.
std::string three_uav_model(int i, policy::Actor* out) {
  const world::MissionParams p = world::default_params(world::Mission::kNavigate);
  policy::ActorMeta meta;
  meta.mission = "navigate";
  meta.role = "uav";
  meta.agent_index = i;
  meta.num_agents = 3;
  meta.obs_dim = world::obs_dim(p, i);
  meta.algorithm = "random";
  meta.git_commit = "unknown";
  *out = policy::make_actor(meta, {16, 16}, 70 + i);
  const std::string path = ::testing::TempDir() + "unit_navgroup" + std::to_string(i) + ".actor";
  policy::save_actor(path, *out);
  return path;
}

const std::vector<world::Vec2> kPoints = {{0.6, 0.0}, {-0.6, 0.0}, {0.6, 0.6}, {-0.6, 0.6}, {0.6, -0.6}, {-0.6, -0.6}};

}  // namespace

TEST(NavigateGroupsRun, GroupsOnThePlacesFlownAndMatchedAgainAtAReplace) {
  gs::MissionRun run(six_in_groups(), 3, 11, 10);
  run.set_initial_fixed(kPoints);
  world::State s = run.state();
  EXPECT_EQ(run.groups().landmark_of, world::assign_groups(six_in_groups(), s).landmark_of);
  EXPECT_EQ(run.groups().landmarks, world::assign_groups(six_in_groups(), s).landmarks);
  link::MissionInfo m = run.mission_info(link::Command::kStart, 1.0);
  ASSERT_TRUE(link::check(m).ok()) << link::check(m).what();
  EXPECT_EQ(m.group_size, 3);
  const world::Groups sent = link::groups_of(m);
  EXPECT_EQ(sent.members, run.groups().members);
  EXPECT_EQ(sent.landmarks, run.groups().landmarks);
  // A replace with the points mirrored: the members stay, the landmarks are matched again.
  std::vector<world::Vec2> mirrored;
  for (const world::Vec2& q : kPoints) mirrored.push_back({-q.x, q.y});
  const std::vector<int> members = run.groups().members;
  run.replace_fixed(mirrored);
  s = run.state();
  EXPECT_EQ(run.groups().members, members);
  EXPECT_EQ(run.groups().landmark_of, world::match_landmarks(six_in_groups(), s));
  m = run.mission_info(link::Command::kReplace, 1.0);
  ASSERT_TRUE(link::check(m).ok()) << link::check(m).what();
  EXPECT_EQ(link::groups_of(m).landmarks, run.groups().landmarks);
  EXPECT_EQ(run.model_index(members[4]), 1);  // group 1, slot 1: agent1.actor
}

TEST(NavigateGroupsRun, OnboardObservesItsGroupAsEvalDoes) {
  gs::MissionRun run(six_in_groups(), 5, 12, 10);
  run.set_initial_fixed(kPoints);
  const link::MissionInfo m = run.mission_info(link::Command::kStart, 1.0);
  const world::State& s = run.state();
  link::StepStatesMsg states;
  run.fill_states(0, states);
  const world::AgentsView view{s.p.data(), s.v.data(), s.fixed.data()};
  for (int uav = 0; uav < 6; ++uav) {
    policy::Actor actor;
    swarm::onboard::Agent agent(uav, three_uav_model(run.model_index(uav), &actor));
    ASSERT_EQ(agent.accept(m), "") << "uav " << uav;
    agent.on_states(states);
    const link::ActionMsg a = agent.act(0);
    std::vector<float> expected(world::group_obs_dim(six_in_groups(), uav));
    world::observe_group(six_in_groups(), run.groups(), uav, view, expected.data());
    EXPECT_EQ(agent.last_observation(), expected) << "uav " << uav;
    policy::ActorRunner runner(actor);
    float out[2];
    runner.run(expected.data(), out);
    EXPECT_FALSE(a.failsafe);
    EXPECT_EQ(a.ax, out[0]);
  }
  // A 6-UAV model does not fly a mission in groups of three.
  policy::ActorMeta meta;
  meta.mission = "navigate";
  meta.role = "uav";
  meta.num_agents = 6;
  meta.obs_dim = world::obs_dim(six_in_groups(), 0);
  meta.algorithm = "random";
  meta.git_commit = "unknown";
  const std::string path = ::testing::TempDir() + "unit_navgroup6.actor";
  policy::save_actor(path, policy::make_actor(meta, {8}, 3));
  swarm::onboard::Agent six(0, path);
  EXPECT_NE(six.accept(m).find("mission flies groups of 3 UAVs"), std::string::npos);
}
