// swarm::onboard::Agent without DDS: it builds exactly world::observe's vector from the
// step sample (every UAV's state) it received, runs the actor on it, and answers stale or
// non-finite input with the failsafe action, counting it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "alloc_counter.hpp"
#include "swarm/onboard/agent.hpp"
#include "swarm/policy/actor.hpp"
#include "swarm/world/rng.hpp"
#include "swarm/world/world.hpp"

namespace {

using swarm::link::MissionInfo;
using swarm::link::StepStatesMsg;
namespace world = swarm::world;
namespace policy = swarm::policy;

constexpr std::uint32_t kMission = 7;

world::MissionParams navigate3() { return world::default_params(world::Mission::kNavigate); }

// A random-weight navigate actor for agent `i` of 3, saved where the Agent can load it.
std::string model_file(int i, policy::Actor* out = nullptr) {
  const world::MissionParams p = navigate3();
  policy::ActorMeta meta;
  meta.mission = "navigate";
  meta.role = "uav";
  meta.agent_index = i;
  meta.num_agents = 3;
  meta.obs_dim = world::obs_dim(p, i);
  meta.algorithm = "random";
  meta.git_commit = "unknown";
  const policy::Actor a = policy::make_actor(meta, {16, 16}, 40 + i);
  const std::string path = ::testing::TempDir() + "unit_agent" + std::to_string(i) + ".actor";
  policy::save_actor(path, a);
  if (out) *out = a;
  return path;
}

MissionInfo mission_of(const world::State& s, std::uint32_t revision = 0) {
  MissionInfo m;
  m.mission_id = kMission;
  m.revision = revision;
  m.kind = world::Mission::kNavigate;
  m.num_uavs = 3;
  m.fixed = s.fixed;
  for (int i = 0; i < 3; ++i) m.uavs.push_back({i, world::Role::kUav, ""});
  m.dt = 0.1;
  m.step_limit = 25;
  return m;
}

// The sample of `step` with the states of `uavs` taken from `s`.
StepStatesMsg step_msg(const world::State& s, int step, std::uint32_t revision = 0,
                       const std::vector<int>& uavs = {0, 1, 2}) {
  StepStatesMsg m;
  m.mission_id = kMission;
  m.revision = revision;
  m.step = step;
  for (int i : uavs) m.uavs.push_back({i, s.p[i], s.v[i]});
  return m;
}

world::State some_state(std::uint64_t seed) {
  world::Rng rng(seed);
  world::State s = world::reset(navigate3(), rng);
  for (int i = 0; i < 3; ++i) s.v[i] = {0.1 * i - 0.05, 0.2 - 0.1 * i};  // non-zero velocities
  return s;
}

// The observation agent `me` must build from `s` with `fixed` as the places.
std::vector<float> expected_obs(world::State s, const std::vector<world::Vec2>& fixed, int me) {
  s.fixed = fixed;
  std::vector<float> all;
  world::observe_all(navigate3(), s, all);
  const int dim = world::obs_dim(navigate3(), me);
  return {all.begin() + me * dim, all.begin() + (me + 1) * dim};
}

TEST(OnboardAgent, ObservationIsWorldObserveOfReceivedStates) {
  const world::State s = some_state(3);
  for (int me = 0; me < 3; ++me) {
    policy::Actor actor;
    swarm::onboard::Agent agent(me, model_file(me, &actor));
    ASSERT_EQ(agent.accept(mission_of(s)), "");
    agent.on_states(step_msg(s, 0));
    ASSERT_TRUE(agent.complete(0));
    const swarm::link::ActionMsg a = agent.act(0);

    std::vector<float> all;
    world::observe_all(navigate3(), s, all);
    const int dim = world::obs_dim(navigate3(), me);
    const std::vector<float> expected(all.begin() + me * dim, all.begin() + (me + 1) * dim);
    EXPECT_EQ(agent.last_observation(), expected) << "agent " << me;

    policy::ActorRunner runner(actor);
    float out[2];
    runner.run(expected.data(), out);
    EXPECT_FALSE(a.failsafe);
    EXPECT_EQ(a.ax, out[0]);
    EXPECT_EQ(a.ay, out[1]);
    EXPECT_EQ(a.step, 0);
    EXPECT_EQ(a.uav_id, me);
    EXPECT_EQ(a.mission_id, kMission);
    EXPECT_EQ(agent.failsafe_count(), 0u);
  }
}

TEST(OnboardAgent, StaleInputGivesCountedFailsafe) {
  const world::State s = some_state(4);
  swarm::onboard::Agent agent(0, model_file(0));
  ASSERT_EQ(agent.accept(mission_of(s)), "");
  agent.on_states(step_msg(s, 4));
  agent.on_states(step_msg(s, 5, 0, {0, 1}));  // uav 2's state of step 5 is missing
  EXPECT_EQ(agent.own_step(), 5);
  EXPECT_FALSE(agent.complete(5));
  const swarm::link::ActionMsg a = agent.act(5);
  EXPECT_TRUE(a.failsafe);
  EXPECT_EQ(a.ax, 0.0f);
  EXPECT_EQ(a.ay, 0.0f);
  EXPECT_EQ(agent.failsafe_count(), 1u);
}

TEST(OnboardAgent, NonFiniteInputGivesCountedFailsafe) {
  const world::State s = some_state(5);
  swarm::onboard::Agent agent(1, model_file(1));
  ASSERT_EQ(agent.accept(mission_of(s)), "");
  StepStatesMsg bad = step_msg(s, 0);
  bad.uavs[2].v.x = std::numeric_limits<double>::quiet_NaN();
  agent.on_states(bad);
  const swarm::link::ActionMsg a = agent.act(0);
  EXPECT_TRUE(a.failsafe);
  EXPECT_EQ(a.ax, 0.0f);
  EXPECT_EQ(a.ay, 0.0f);
  EXPECT_EQ(agent.failsafe_count(), 1u);
  // The next step with finite input flies the actor again.
  agent.on_states(step_msg(s, 1));
  EXPECT_FALSE(agent.act(1).failsafe);
  EXPECT_EQ(agent.failsafe_count(), 1u);
}

TEST(OnboardAgent, IgnoresStatesOfAnotherMissionAndOlderSteps) {
  const world::State s = some_state(6);
  swarm::onboard::Agent agent(0, model_file(0));
  ASSERT_EQ(agent.accept(mission_of(s)), "");
  StepStatesMsg other = step_msg(s, 3);
  other.mission_id = kMission + 1;
  agent.on_states(other);
  EXPECT_EQ(agent.own_step(), -1);
  agent.on_states(step_msg(s, 4));
  world::State moved = s;
  moved.p[1] = {0.9, 0.9};
  agent.on_states(step_msg(moved, 2));  // late duplicate: never replaces the newer one
  EXPECT_EQ(agent.own_step(), 4);
  ASSERT_TRUE(agent.complete(4));
  EXPECT_FALSE(agent.act(4).failsafe);
  EXPECT_EQ(agent.last_observation(), expected_obs(s, s.fixed, 0));
}

TEST(OnboardAgent, RefusesMissionsItsModelDoesNotFit) {
  const world::State s = some_state(7);
  swarm::onboard::Agent agent(0, model_file(0));
  MissionInfo wrong_role = mission_of(s);
  wrong_role.uavs[0].role = world::Role::kPursuer;
  EXPECT_NE(agent.accept(wrong_role).find("role"), std::string::npos);
  MissionInfo four = mission_of(s);
  four.num_uavs = 4;
  four.fixed.push_back({0.0, 0.0});
  four.uavs.push_back({3, world::Role::kUav, ""});
  EXPECT_NE(agent.accept(four).find("model trained for 3 UAVs, mission has 4"), std::string::npos);
  MissionInfo checksum = mission_of(s);
  checksum.uavs[0].model_checksum = "0000000000000000";
  EXPECT_NE(agent.accept(checksum).find("checksum"), std::string::npos);
  EXPECT_FALSE(agent.has_mission());
}

TEST(OnboardAgent, ReplaceUsesThePlacesOfTheRevisionTheStepWasComputedWith) {
  const world::State s = some_state(8);
  swarm::onboard::Agent agent(0, model_file(0));
  ASSERT_EQ(agent.accept(mission_of(s, 0)), "");
  agent.on_states(step_msg(s, 5, 0));
  // The replace reaches the UAV before it answered step 5, which was flown with rev 0.
  MissionInfo replaced = mission_of(s, 1);
  replaced.command = swarm::link::Command::kReplace;
  replaced.fixed = {{0.5, 0.5}, {-0.5, 0.5}, {0.0, -0.7}};
  ASSERT_NE(replaced.fixed, s.fixed);
  ASSERT_EQ(agent.accept(replaced), "");
  swarm::link::ActionMsg a = agent.act(5);
  EXPECT_FALSE(a.failsafe);
  EXPECT_EQ(a.revision, 0u);
  EXPECT_EQ(agent.last_observation(), expected_obs(s, s.fixed, 0));
  // Step 6 is flown with revision 1: its places.
  agent.on_states(step_msg(s, 6, 1));
  a = agent.act(6);
  EXPECT_FALSE(a.failsafe);
  EXPECT_EQ(a.revision, 1u);
  EXPECT_EQ(agent.last_observation(), expected_obs(s, replaced.fixed, 0));
}

TEST(OnboardAgent, StatesOfARevisionNotReceivedYetWaitThenFailsafe) {
  const world::State s = some_state(9);
  swarm::onboard::Agent agent(2, model_file(2));
  ASSERT_EQ(agent.accept(mission_of(s, 0)), "");
  agent.on_states(step_msg(s, 3, 1));  // rev 1 not here yet
  EXPECT_FALSE(agent.complete(3));
  EXPECT_FALSE(agent.has_revision(1));
  MissionInfo replaced = mission_of(s, 1);
  replaced.command = swarm::link::Command::kReplace;
  replaced.fixed = {{0.1, 0.2}, {0.3, 0.4}, {0.5, 0.6}};
  // Without the revision (the onboard's state timeout expired): failsafe, counted.
  swarm::onboard::Agent late(2, model_file(2));
  ASSERT_EQ(late.accept(mission_of(s, 0)), "");
  late.on_states(step_msg(s, 3, 1));
  EXPECT_TRUE(late.act(3).failsafe);
  EXPECT_EQ(late.failsafe_count(), 1u);
  // With it (it arrived while waiting): the actor, on the new places.
  ASSERT_EQ(agent.accept(replaced), "");
  EXPECT_TRUE(agent.complete(3));
  EXPECT_FALSE(agent.act(3).failsafe);
  EXPECT_EQ(agent.last_observation(), expected_obs(s, replaced.fixed, 2));
}

TEST(OnboardAgent, DuplicateUnknownOrMissingEntriesMakeTheStepIncomplete) {
  const world::State s = some_state(10);
  swarm::onboard::Agent agent(0, model_file(0));
  ASSERT_EQ(agent.accept(mission_of(s)), "");
  agent.on_states(step_msg(s, 2, 0, {0, 1, 1}));  // uav 1 twice, uav 2 missing
  EXPECT_EQ(agent.own_step(), 2);
  EXPECT_FALSE(agent.complete(2));
  StepStatesMsg unknown = step_msg(s, 3);
  unknown.uavs.push_back({7, {0.0, 0.0}, {0.0, 0.0}});  // not an agent of the mission
  agent.on_states(unknown);
  EXPECT_FALSE(agent.complete(3));
  agent.on_states(step_msg(s, 4, 0, {1, 2}));  // without this UAV's own state
  EXPECT_EQ(agent.own_step(), 3);
  EXPECT_FALSE(agent.complete(4));
  EXPECT_TRUE(agent.act(3).failsafe);
  agent.on_states(step_msg(s, 5));
  EXPECT_TRUE(agent.complete(5));
}

TEST(OnboardAgent, TakingAStepAndActingDoNotAllocate) {
  const world::State s = some_state(11);
  swarm::onboard::Agent agent(1, model_file(1));
  ASSERT_EQ(agent.accept(mission_of(s)), "");
  std::vector<StepStatesMsg> steps;
  for (int k = 0; k < 6; ++k) steps.push_back(step_msg(s, k));
  agent.on_states(steps[0]);  // step 0 may warm up
  agent.act(0);
  swarm::test::start_counting_allocations();
  int flown = 0;
  for (int k = 1; k < 6; ++k) {
    agent.on_states(steps[k]);
    flown += agent.act(k).failsafe ? 0 : 1;
  }
  EXPECT_EQ(swarm::test::stop_counting_allocations(), 0u);
  EXPECT_EQ(flown, 5);
}

TEST(OnboardAgent, ShieldFiltersTheActorsActionAsEvalDoesAndCounts) {
  // Three UAVs closer than the sum of radii plus margin, 0 and 1 overlapping (the contact
  // force pushes them apart): the shield has work to do, with the contacts predicted.
  world::State s = some_state(12);
  s.p = {{0.0, 0.0}, {0.28, 0.05}, {-0.1, 0.36}};
  MissionInfo m = mission_of(s);
  m.shield_enabled = true;
  m.shield_margin = 0.1;
  m.shield_horizon = 6;
  m.shield_contacts = true;
  policy::Actor actor;
  swarm::onboard::Agent agent(0, model_file(0, &actor));
  ASSERT_EQ(agent.accept(m), "");
  // The reference: the same actor and one shield::Shield fed the same views.
  policy::ActorRunner runner(actor);
  swarm::shield::Params sp;
  sp.enabled = true;
  sp.margin = 0.1;
  sp.horizon = 6;
  sp.contacts = true;
  swarm::shield::Shield reference(navigate3(), 0, sp);
  std::uint32_t changed = 0;
  for (int k = 0; k < 4; ++k) {
    for (int i = 0; i < 3; ++i) s.p[i] += world::Vec2{0.01 * k, -0.02 * i};
    agent.on_states(step_msg(s, k));
    const swarm::link::ActionMsg a = agent.act(k);
    ASSERT_FALSE(a.failsafe);
    std::vector<float> obs = expected_obs(s, s.fixed, 0);
    float out[2];
    runner.run(obs.data(), out);
    const world::Vec2 u = reference.filter(k, world::AgentsView{s.p.data(), s.v.data(), s.fixed.data()},
                                           {static_cast<double>(out[0]), static_cast<double>(out[1])});
    EXPECT_EQ(a.ax, static_cast<float>(u.x)) << "step " << k;
    EXPECT_EQ(a.ay, static_cast<float>(u.y)) << "step " << k;
    EXPECT_EQ(a.shielded, reference.last_changed());
    changed += a.shielded ? 1 : 0;
  }
  EXPECT_GT(changed, 0u);
  EXPECT_EQ(agent.shield_interventions(), changed);
  // Out-of-range shield settings from the wire are refused with a reason.
  MissionInfo bad = m;
  bad.mission_id = kMission + 1;
  bad.shield_horizon = 0;
  EXPECT_NE(agent.accept(bad).find("shield parameters invalid"), std::string::npos);
}

TEST(OnboardAgent, ShieldedActingDoesNotAllocate) {
  world::State s = some_state(13);
  s.p = {{0.0, 0.0}, {0.33, 0.05}, {-0.1, 0.36}};
  MissionInfo m = mission_of(s);
  m.shield_enabled = true;
  swarm::onboard::Agent agent(2, model_file(2));
  ASSERT_EQ(agent.accept(m), "");
  std::vector<StepStatesMsg> steps;
  for (int k = 0; k < 6; ++k) steps.push_back(step_msg(s, k));
  agent.on_states(steps[0]);
  agent.act(0);
  swarm::test::start_counting_allocations();
  for (int k = 1; k < 6; ++k) {
    agent.on_states(steps[k]);
    agent.act(k);
  }
  EXPECT_EQ(swarm::test::stop_counting_allocations(), 0u);
}

}  // namespace
