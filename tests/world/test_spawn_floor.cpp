// The spawn floor (world::spawn_floor) and the success rule that can leave it out
// (`success: count: avoidable`): pairs overlapping at reset, and the fewest steps they
// still overlap whatever anyone does.
#include <gtest/gtest.h>

#include <cmath>

#include "swarm/world/config.hpp"
#include "swarm/world/episode.hpp"
#include "swarm/world/rng.hpp"
#include "swarm/world/world.hpp"

namespace sw = swarm::world;

namespace {

sw::State reset_of(const sw::MissionParams& p) {
  sw::Rng rng(7);
  return sw::reset(p, rng);
}

// Spreads every agent far apart and far from the fixed places, so only the pair a test
// builds overlaps.
void spread(const sw::MissionParams& p, sw::State& s) {
  for (std::size_t i = 0; i < s.p.size(); ++i) s.p[i] = {-0.9 + 0.6 * static_cast<double>(i), 0.9};
  if (p.mission == sw::Mission::kRoundup) {
    for (std::size_t k = 0; k < s.fixed.size(); ++k) s.fixed[k] = {-0.5 + 1.0 * static_cast<double>(k), -0.6};
  }
}

// Steps the (agent a, obstacle k) pair (k < 0: agents a and b) overlaps in its first
// contact when every agent flies the constant action u_of(i).
template <class F>
int first_contact_steps(const sw::MissionParams& p, sw::State s, int a, int b, int k, F u_of) {
  std::vector<sw::Vec2> u(s.p.size());
  int steps = 0;
  for (int t = 1; t <= p.episode_length; ++t) {
    for (std::size_t i = 0; i < u.size(); ++i) u[i] = u_of(static_cast<int>(i), t);
    sw::step(p, s, u.data());
    const bool overlap = k >= 0 ? sw::norm(s.p[a] - s.fixed[k]) < p.uav.size + p.obstacle_size
                                : sw::norm(s.p[a] - s.p[b]) < 2.0 * p.uav.size;
    if (!overlap) break;
    ++steps;
  }
  return steps;
}

}  // namespace

TEST(SpawnFloor, NoOverlapAtResetIsNoFloor) {
  const sw::MissionParams p = sw::default_params(sw::Mission::kRoundup);
  sw::State s = reset_of(p);
  spread(p, s);
  const sw::SpawnFloor f = sw::spawn_floor(p, s);
  EXPECT_EQ(f.uav_pairs + f.obstacle_pairs + f.uav_steps + f.obstacle_steps, 0);
}

TEST(SpawnFloor, ADeepObstacleOverlapTakesSeveralStepsAndNoPolicyClearsItSooner) {
  const sw::MissionParams p = sw::default_params(sw::Mission::kRoundup);
  sw::State s = reset_of(p);
  spread(p, s);
  s.p[0] = s.fixed[0] + sw::Vec2{0.02, 0.01};  // pursuer 0 almost at the obstacle's centre
  const sw::SpawnFloor f = sw::spawn_floor(p, s);
  EXPECT_EQ(f.obstacle_pairs, 1);
  EXPECT_EQ(f.uav_pairs, 0);
  // 0.25 m to go at most 0.1 m per step under the speed cap, and the first step cannot move it.
  EXPECT_GE(f.obstacle_steps, 3);
  // Straight out at full action reaches the floor; still, waiting, or diagonal escapes do not beat it.
  const sw::Vec2 out = sw::Vec2{1.0, 0.5};
  EXPECT_EQ(first_contact_steps(p, s, 0, -1, 0, [&](int i, int) { return i == 0 ? out : sw::Vec2{}; }),
            f.obstacle_steps);
  EXPECT_GE(first_contact_steps(p, s, 0, -1, 0, [](int, int) { return sw::Vec2{}; }), f.obstacle_steps);
  for (int d = 0; d < 8; ++d) {
    const double a = 0.7 + d * 0.785;
    const sw::Vec2 u{std::cos(a), std::sin(a)};
    EXPECT_GE(first_contact_steps(p, s, 0, -1, 0, [&](int i, int t) { return i == 0 && t > d % 3 ? u : sw::Vec2{}; }),
              f.obstacle_steps);
  }
}

TEST(SpawnFloor, AShallowUavOverlapCostsOneStep) {
  const sw::MissionParams p = sw::default_params(sw::Mission::kNavigate);
  sw::State s = reset_of(p);
  spread(p, s);
  s.p[1] = s.p[0] + sw::Vec2{2.0 * p.uav.size - 0.01, 0.0};
  const sw::SpawnFloor f = sw::spawn_floor(p, s);
  EXPECT_EQ(f.uav_pairs, 1);
  EXPECT_EQ(f.uav_steps, 1);  // the first step cannot move them; then the contact force alone parts them
  // Navigate has no speed cap: the contact force parts even a deep pair after one step.
  s.p[1] = s.p[0] + sw::Vec2{0.0, 0.01};
  EXPECT_EQ(sw::spawn_floor(p, s).uav_steps, 1);
}

TEST(SpawnFloor, ADeepPursuerPairPartsAfterOneStepFlyingApart) {
  const sw::MissionParams p = sw::default_params(sw::Mission::kRoundup);
  sw::State s = reset_of(p);
  spread(p, s);
  s.p[1] = s.p[0] + sw::Vec2{0.0, 0.01};
  const sw::SpawnFloor f = sw::spawn_floor(p, s);
  EXPECT_EQ(f.uav_pairs, 1);
  EXPECT_EQ(f.uav_steps, 1);  // both fly apart: 0.2 m per step under the cap, 0.15 m to go
  // Flying apart along the pair's axis reaches it; holding still does not beat it.
  EXPECT_EQ(first_contact_steps(p, s, 0, 1, -1, [](int i, int) { return i == 0 ? sw::Vec2{0.0, -1.0} : i == 1 ? sw::Vec2{0.0, 1.0} : sw::Vec2{}; }),
            f.uav_steps);
  EXPECT_GE(first_contact_steps(p, s, 0, 1, -1, [](int, int) { return sw::Vec2{}; }), f.uav_steps);
}

TEST(SpawnFloor, CountAvoidableLeavesTheFloorOutOfTheSuccessRule) {
  const sw::MissionParams p = sw::default_params(sw::Mission::kNavigate);
  sw::EpisodeMetrics m;
  m.start(p.num_uavs);
  sw::StepMetrics step;
  step.landmarks_occupied = p.num_landmarks;
  step.uav_collisions = 1;
  m.add(1, step, std::vector<double>(3, 0.0).data());
  sw::SpawnFloor f;
  f.uav_pairs = 1;
  f.uav_steps = 1;
  sw::SuccessRule all;
  sw::SuccessRule avoidable;
  avoidable.avoidable_only = true;
  EXPECT_FALSE(sw::mission_success(p, m, f, all));
  EXPECT_TRUE(sw::mission_success(p, m, f, avoidable));
  EXPECT_EQ(sw::counted_collisions(m, f, avoidable), 0);
  m.add(2, step, std::vector<double>(3, 0.0).data());  // a second collision is avoidable
  EXPECT_EQ(sw::counted_collisions(m, f, avoidable), 1);
  EXPECT_FALSE(sw::mission_success(p, m, f, avoidable));
  EXPECT_FALSE(sw::mission_success(p, m, sw::SpawnFloor{}, avoidable));
}

TEST(SpawnFloor, CountIsReadFromTheSuccessSection) {
  const sw::MissionFile a = sw::parse_mission(YAML::Load("mission: navigate\nsuccess:\n  count: avoidable\n"), "t.yaml");
  EXPECT_TRUE(a.success.avoidable_only);
  const sw::MissionFile b = sw::parse_mission(YAML::Load("mission: navigate\n"), "t.yaml");
  EXPECT_FALSE(b.success.avoidable_only);
  EXPECT_THROW(sw::parse_mission(YAML::Load("mission: navigate\nsuccess:\n  count: some\n"), "t.yaml"), sw::ConfigError);
}
