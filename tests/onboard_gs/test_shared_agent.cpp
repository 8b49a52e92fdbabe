// swarm::onboard::Agent flying a shared actor (issue 19): one model file for every UAV of a
// navigate mission of any N observing what it was trained on; a mission observing otherwise
// is refused naming both observations; a per-UAV actor keeps its exact-N rule.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "swarm/onboard/agent.hpp"
#include "swarm/policy/actor.hpp"
#include "swarm/world/config.hpp"
#include "swarm/world/rng.hpp"
#include "swarm/world/world.hpp"

namespace {

using swarm::link::MissionInfo;
using swarm::link::StepStatesMsg;
namespace world = swarm::world;
namespace policy = swarm::policy;

constexpr std::uint32_t kMission = 9;

world::Observation local(int k, int m, double r) {
  world::Observation o;
  o.kind = world::ObservationKind::kLocal;
  o.neighbours = k;
  o.landmarks = m;
  o.range = r;
  return o;
}

world::MissionParams navigate(int n, const world::Observation& o) {
  world::MissionParams p = world::default_params(world::Mission::kNavigate);
  p.num_uavs = n;
  p.num_landmarks = n;
  p.observation = o;
  return p;
}

// A random shared actor trained, as it were, on `trained`; saved under `name`.
std::string shared_file(const world::MissionParams& trained, const std::string& name, std::uint64_t seed = 5,
                        policy::Actor* out = nullptr) {
  policy::ActorMeta m;
  m.mission = "navigate";
  m.role = policy::kSharedRole;
  m.num_agents = trained.num_uavs;
  m.obs_dim = world::obs_dim(trained, 0);
  m.obs_layout = world::obs_layout(trained, 0);
  m.algorithm = "random";
  m.git_commit = "unknown";
  m.mission_config = world::mission_yaml(trained, "unit test");
  const policy::Actor a = policy::make_actor(m, {16}, seed);
  const std::string path = ::testing::TempDir() + "unit_shared_" + name + ".actor";
  policy::save_actor(path, a);
  if (out) *out = a;
  return path;
}

// A per-UAV actor of MPE's full observation for agent 0 of `n`.
std::string per_uav_file(int n) {
  const world::MissionParams p = navigate(n, world::Observation{});
  policy::ActorMeta m;
  m.mission = "navigate";
  m.role = "uav";
  m.num_agents = n;
  m.obs_dim = world::obs_dim(p, 0);
  m.algorithm = "random";
  m.git_commit = "unknown";
  const std::string path = ::testing::TempDir() + "unit_per_uav" + std::to_string(n) + ".actor";
  policy::save_actor(path, policy::make_actor(m, {16}, 6));
  return path;
}

MissionInfo mission_of(const world::MissionParams& p, const world::State& s) {
  MissionInfo m;
  m.mission_id = kMission;
  m.kind = world::Mission::kNavigate;
  m.num_uavs = p.num_uavs;
  m.fixed = s.fixed;
  for (int i = 0; i < p.num_uavs; ++i) m.uavs.push_back({i, world::Role::kUav, ""});
  m.dt = p.dt;
  m.step_limit = p.episode_length;
  m.observation = p.observation;
  return m;
}

StepStatesMsg step_msg(const world::State& s, int step) {
  StepStatesMsg m;
  m.mission_id = kMission;
  m.step = step;
  for (std::size_t i = 0; i < s.p.size(); ++i) m.uavs.push_back({static_cast<int>(i), s.p[i], s.v[i]});
  return m;
}

}  // namespace

// The same file flies UAV 0 and UAV N-1 of N = 3, 12 and 30, building world::observe's
// local observation and acting as the actor does on it.
TEST(OnboardSharedAgent, FliesAnySwarmSizeWithTheLocalObservation) {
  const world::Observation obs = local(5, 6, 3.0);
  policy::Actor actor;
  const std::string file = shared_file(navigate(3, obs), "anyn", 5, &actor);
  policy::ActorRunner runner(actor);
  for (int n : {3, 12, 30}) {
    const world::MissionParams p = navigate(n, obs);
    world::Rng rng(static_cast<std::uint64_t>(n));
    world::State s = world::reset(p, rng);
    for (int i = 0; i < n; ++i) s.v[static_cast<std::size_t>(i)] = {0.01 * i, -0.02 * i};
    std::vector<float> all;
    world::observe_all(p, s, all);
    const int dim = world::obs_dim(p, 0);
    for (int me : {0, n - 1}) {
      swarm::onboard::Agent agent(me, file);
      ASSERT_EQ(agent.accept(mission_of(p, s)), "") << "N " << n << " uav " << me;
      agent.on_states(step_msg(s, 0));
      ASSERT_TRUE(agent.complete(0));
      const swarm::link::ActionMsg a = agent.act(0);
      const std::vector<float> expected(all.begin() + me * dim, all.begin() + (me + 1) * dim);
      EXPECT_EQ(agent.last_observation(), expected) << "N " << n << " uav " << me;
      float out[2];
      runner.run(expected.data(), out);
      EXPECT_FALSE(a.failsafe);
      EXPECT_EQ(a.ax, out[0]);
      EXPECT_EQ(a.ay, out[1]);
    }
  }
}

TEST(OnboardSharedAgent, AnotherObservationIsRefusedNamingBoth) {
  const world::Observation trained = local(5, 6, 3.0);
  swarm::onboard::Agent agent(0, shared_file(navigate(3, trained), "other"));
  for (const world::Observation& o : {local(4, 6, 3.0), local(5, 6, 2.0), world::Observation{}}) {
    const world::MissionParams p = navigate(12, o);
    world::Rng rng(1);
    const std::string why = agent.accept(mission_of(p, world::reset(p, rng)));
    EXPECT_NE(why.find("trained observing " + world::to_string(trained)), std::string::npos) << why;
    EXPECT_NE(why.find("but the mission observes " + world::to_string(o)), std::string::npos) << why;
  }
  EXPECT_FALSE(agent.has_mission());
}

// Today's rule for a per-UAV actor: trained for exactly N, and its full observation's size.
TEST(OnboardSharedAgent, PerUavActorKeepsItsExactSwarmSize) {
  swarm::onboard::Agent agent(0, per_uav_file(3));
  const world::MissionParams p12 = navigate(12, local(5, 6, 3.0));
  world::Rng rng(2);
  const world::State s12 = world::reset(p12, rng);
  EXPECT_NE(agent.accept(mission_of(p12, s12)).find("model trained for 3 UAVs, mission has 12"),
            std::string::npos);
  const world::MissionParams p3 = navigate(3, local(5, 6, 3.0));
  const world::State s3 = world::reset(p3, rng);
  EXPECT_NE(agent.accept(mission_of(p3, s3)).find("model obs_dim 18, mission needs 47"), std::string::npos);
  const world::MissionParams full3 = navigate(3, world::Observation{});
  EXPECT_EQ(agent.accept(mission_of(full3, world::reset(full3, rng))), "");
}

// Deploy over the air without a mission: a shared actor replaces a shared actor of the same
// observation, not one of another observation nor a per-UAV actor.
TEST(OnboardSharedAgent, FitsLikeASharedActorOfTheSameObservation) {
  const swarm::onboard::Agent current(4, shared_file(navigate(3, local(5, 6, 3.0)), "current"));
  const swarm::onboard::Agent same(4, shared_file(navigate(30, local(5, 6, 3.0)), "same", 8));
  EXPECT_EQ(same.fits_like(current), "");
  // Same obs_dim (4 + 5x2 + 3x2 = 20), other range.
  const swarm::onboard::Agent a(4, shared_file(navigate(3, local(2, 2, 1.0)), "a"));
  const swarm::onboard::Agent b(4, shared_file(navigate(3, local(2, 2, 2.0)), "b"));
  const std::string why = b.fits_like(a);
  EXPECT_NE(why.find(world::to_string(local(2, 2, 2.0))), std::string::npos) << why;
  EXPECT_NE(why.find(world::to_string(local(2, 2, 1.0))), std::string::npos) << why;
  const swarm::onboard::Agent per_uav(4, per_uav_file(5));
  EXPECT_NE(same.fits_like(per_uav).find("role"), std::string::npos);
  EXPECT_NE(per_uav.fits_like(same).find("role"), std::string::npos);
}
