// The collision shield on the encounters of issue 10: a head-on pair, a crossing at right
// angles, three UAVs converging on one point, and a UAV parked on a landmark with another
// arriving. Each UAV flies a simple go-to-goal controller (the "actor"); without the shield
// the encounter overlaps, with it no two UAVs ever overlap.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "alloc_counter.hpp"
#include "swarm/shield/shield.hpp"

namespace sh = swarm::shield;
namespace sw = swarm::world;

namespace {

struct Encounter {
  std::vector<sw::Vec2> start;  // m
  std::vector<sw::Vec2> goal;   // m
};

sw::MissionParams navigate(int n) {
  sw::MissionParams p = sw::default_params(sw::Mission::kNavigate);
  p.num_uavs = n;
  p.num_landmarks = n;
  return p;
}

// Full-authority proportional-derivative flight to the goal, clamped to the action box.
sw::Vec2 go_to(sw::Vec2 p, sw::Vec2 v, sw::Vec2 goal) {
  const double kp = 2.0, kd = 0.4;
  return {std::clamp(kp * (goal.x - p.x) - kd * v.x, -1.0, 1.0),
          std::clamp(kp * (goal.y - p.y) - kd * v.y, -1.0, 1.0)};
}

struct Flight {
  double min_gap = 1e9;  // m, smallest centre distance minus the sum of radii over the flight
  int overlaps = 0;      // overlapping pairs summed over steps (the eval's collisions)
  std::uint32_t interventions = 0;
  double final_goal_error = 0.0;  // m, largest distance to the goal at the end
};

Flight fly(const sw::MissionParams& p, const Encounter& e, bool with_shield, int steps = 50) {
  sw::State s;
  s.p = e.start;
  s.v.assign(e.start.size(), {});
  s.fixed = e.goal;  // navigate landmarks: they do not collide
  s.force.assign(e.start.size(), {});
  sh::Params sp;
  sp.enabled = with_shield;
  sh::TeamShield shield(p, sp);
  std::vector<sw::Vec2> u(e.start.size());
  Flight f;
  const int n = static_cast<int>(e.start.size());
  for (int t = 0; t < steps; ++t) {
    for (int i = 0; i < n; ++i) u[i] = go_to(s.p[i], s.v[i], e.goal[i]);
    shield.apply(s, u.data());
    sw::step(p, s, u.data());
    for (int a = 0; a < n; ++a) {
      for (int b = a + 1; b < n; ++b) {
        const double gap = sw::norm(s.p[a] - s.p[b]) - 2.0 * p.uav.size;
        f.min_gap = std::min(f.min_gap, gap);
        f.overlaps += gap < 0.0 ? 1 : 0;
      }
    }
  }
  for (int i = 0; i < n; ++i) f.final_goal_error = std::max(f.final_goal_error, sw::norm(s.p[i] - e.goal[i]));
  f.interventions = shield.interventions();
  return f;
}

void expect_shield_separates(const Encounter& e, double goal_tolerance) {
  const sw::MissionParams p = navigate(static_cast<int>(e.start.size()));
  const Flight without = fly(p, e, false);
  const Flight with = fly(p, e, true);
  EXPECT_GT(without.overlaps, 0) << "the encounter must collide without the shield";
  EXPECT_EQ(with.overlaps, 0) << "closest gap " << with.min_gap << " m";
  EXPECT_GE(with.min_gap, 0.0);
  EXPECT_GT(with.interventions, 0u);
  // Still a useful controller: every UAV gets to its goal.
  EXPECT_LT(with.final_goal_error, goal_tolerance);
}

}  // namespace

TEST(Shield, HeadOnPairNeverOverlaps) {
  expect_shield_separates({{{-1.2, 0.0}, {1.2, 0.0}}, {{1.2, 0.0}, {-1.2, 0.0}}}, 0.15);
}

TEST(Shield, CrossingAtRightAnglesNeverOverlaps) {
  expect_shield_separates({{{-1.2, 0.0}, {0.0, -1.2}}, {{1.2, 0.0}, {0.0, 1.2}}}, 0.15);
}

TEST(Shield, ThreeConvergingOnOnePointNeverOverlap) {
  // On a circle at 120 degrees, each flying through the centre to the opposite side.
  std::vector<sw::Vec2> start, goal;
  for (int i = 0; i < 3; ++i) {
    const double a = 2.0 * M_PI * i / 3.0;
    start.push_back({1.2 * std::cos(a), 1.2 * std::sin(a)});
    goal.push_back({-1.2 * std::cos(a), -1.2 * std::sin(a)});
  }
  expect_shield_separates({start, goal}, 0.2);
}

TEST(Shield, ParkedOnLandmarkWithAnotherArrivingNeverOverlaps) {
  // UAV 0 holds its landmark at the origin; UAV 1's goal lies just behind it, so its
  // straight path runs through the parked UAV.
  const sw::MissionParams p = navigate(2);
  const Encounter e{{{0.0, 0.0}, {-1.4, 0.02}}, {{0.0, 0.0}, {0.6, 0.0}}};
  const Flight without = fly(p, e, false);
  const Flight with = fly(p, e, true);
  EXPECT_GT(without.overlaps, 0);
  EXPECT_EQ(with.overlaps, 0) << "closest gap " << with.min_gap << " m";
  EXPECT_GT(with.interventions, 0u);
}

TEST(Shield, SafeActionPassesUnchangedAndOffNeverActs) {
  const sw::MissionParams p = navigate(2);
  sw::State s;
  s.p = {{-0.8, 0.0}, {0.8, 0.5}};
  s.v = {{0.0, 0.0}, {0.0, 0.0}};
  s.fixed = {{0, 0}, {1, 1}};
  const sw::AgentsView view{s.p.data(), s.v.data(), s.fixed.data()};
  sh::Params on;
  on.enabled = true;
  sh::Shield shield(p, 0, on);
  const sw::Vec2 away{-0.123456789, 0.3};  // not float-exact: must come back bit for bit
  EXPECT_EQ(shield.filter(0, view, away), away);
  EXPECT_FALSE(shield.last_changed());
  // Full thrust at the other UAV from close by is changed, to a float-exact action.
  s.p = {{-0.2, 0.0}, {0.2, 0.0}};
  shield.reset();
  const sw::Vec2 toward{1.0, 0.0};
  const sw::Vec2 out = shield.filter(0, view, toward);
  EXPECT_TRUE(shield.last_changed());
  EXPECT_EQ(shield.interventions(), 1u);
  EXPECT_EQ(out.x, static_cast<double>(static_cast<float>(out.x)));
  EXPECT_LE(std::fabs(out.x), 1.0);
  EXPECT_LE(std::fabs(out.y), 1.0);
  sh::Params off;
  sh::Shield idle(p, 0, off);
  EXPECT_EQ(idle.filter(0, view, toward), toward);
  EXPECT_EQ(idle.interventions(), 0u);
}

TEST(Shield, PursuersIgnoreTheTargetButAvoidObstacles) {
  sw::MissionParams p = sw::default_params(sw::Mission::kRoundup);
  p.num_uavs = 1;
  p.num_obstacles = 1;
  sw::State s;
  s.p = {{-0.3, 0.0}, {0.0, 0.3}};  // pursuer, target
  s.v = {{0.9, 0.0}, {0.0, 0.0}};
  s.fixed = {{0.15, 0.0}};           // an obstacle straight ahead
  const sw::AgentsView view{s.p.data(), s.v.data(), s.fixed.data()};
  sh::Params on;
  on.enabled = true;
  sh::Shield pursuer(p, 0, on);
  pursuer.filter(0, view, {1.0, 0.0});
  EXPECT_TRUE(pursuer.last_changed());
  // Straight at the target, nothing else near: unchanged (it must be caught).
  s.p = {{-0.3, -0.6}, {0.0, -0.6}};
  sh::Shield chaser(p, 0, on);
  EXPECT_EQ(chaser.filter(0, view, {1.0, 0.0}), (sw::Vec2{1.0, 0.0}));
  // The target is not ours: never shielded.
  sh::Shield target(p, 1, on);
  s.p = {{0.0, 0.0}, {0.1, 0.0}};
  EXPECT_EQ(target.filter(0, view, {-1.0, 0.0}), (sw::Vec2{-1.0, 0.0}));
}

TEST(Shield, DeterministicAndAllocationFree) {
  const sw::MissionParams p = navigate(3);
  sh::Params on;
  on.enabled = true;
  sw::State s;
  s.p = {{-0.4, 0.0}, {0.4, 0.05}, {0.0, 0.5}};
  s.v = {{0.5, 0.0}, {-0.5, 0.0}, {0.0, -0.4}};
  s.fixed = {{0, 0}, {0, 0}, {0, 0}};
  const sw::AgentsView view{s.p.data(), s.v.data(), s.fixed.data()};
  sh::Shield a(p, 0, on), b(p, 0, on);
  const sw::Vec2 first = a.filter(0, view, {1.0, 0.0});
  swarm::test::start_counting_allocations();
  sw::Vec2 again{};
  for (int step = 1; step < 100; ++step) again = a.filter(step, view, {1.0, 0.0});
  const std::size_t allocations = swarm::test::stop_counting_allocations();
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(b.filter(0, view, {1.0, 0.0}), first);
  (void)again;
}

// A pair overlapping at reset bounces apart at full speed in the first step (the world's
// contact force), UAV 1 straight at UAV 2 hovering 0.45 m beyond it. Every actor asks for
// zero acceleration. Without `contacts` UAV 2's shield takes UAV 1 as still for a step
// (its displacement is 0 then) and UAV 1 runs into it; with it they never overlap.
TEST(Shield, ContactsPredictTheBounceOfASpawnOverlap) {
  const sw::MissionParams p = navigate(3);
  auto overlaps_1_2 = [&](bool contacts, double* min_gap) {
    sw::State s;
    s.p = {{0.0, 0.0}, {0.2, 0.0}, {0.65, 0.05}};
    s.v.assign(3, {});
    s.fixed = s.p;
    s.force.assign(3, {});
    sh::Params sp;
    sp.enabled = true;
    sp.margin = 0.15;
    sp.contacts = contacts;
    sh::TeamShield shield(p, sp);
    std::vector<sw::Vec2> u(3);
    int overlaps = 0;
    *min_gap = 1e9;
    for (int t = 0; t < 30; ++t) {
      for (sw::Vec2& x : u) x = {0.0, 0.0};
      shield.apply(s, u.data());
      sw::step(p, s, u.data());
      const double gap = sw::norm(s.p[1] - s.p[2]) - 2.0 * p.uav.size;
      *min_gap = std::min(*min_gap, gap);
      overlaps += gap < 0.0 ? 1 : 0;
    }
    return overlaps;
  };
  double gap_without = 0.0, gap_with = 0.0;
  EXPECT_GT(overlaps_1_2(false, &gap_without), 0) << "the case no longer needs contacts";
  EXPECT_EQ(overlaps_1_2(true, &gap_with), 0) << "min gap " << gap_with << " m";
  EXPECT_GT(gap_with, 0.1);  // most of the 0.15 m margin is kept
}

namespace {
std::string config_error(const std::string& text) {
  const std::string path = ::testing::TempDir() + "swarm_shield_" + std::to_string(::getpid()) + ".yaml";
  std::ofstream(path) << text;
  try {
    const sw::MissionFile m = sw::load_mission_file(path);
    sh::parse_params(m.shield, m.path);
  } catch (const sw::ConfigError& e) {
    return std::string(e.what()).substr(path.size());
  }
  return "";
}
}  // namespace

TEST(Shield, MissionFileSectionIsStrict) {
  EXPECT_EQ(config_error("mission: navigate\nshield:\n  enabled: true\n  margin: 0.1\n  horizon: 8\n"), "");
  EXPECT_EQ(config_error("mission: navigate\nshield:\n  contacts: true\n"), "");
  EXPECT_EQ(config_error("mission: navigate\nshield:\n  crowd: true\n"), "");
  EXPECT_EQ(config_error("mission: navigate\nshield:\n  crowd: yes please\n"),
            ":3: shield.crowd: expected true or false");
  EXPECT_EQ(config_error("mission: navigate\nshield:\n  contacts: 2\n"),
            ":3: shield.contacts: expected true or false");
  EXPECT_EQ(config_error("mission: navigate\nshield:\n  enabled: true\n  horizen: 8\n"),
            ":4: shield.horizen: unknown key (did you mean shield.horizon?)");
  EXPECT_EQ(config_error("mission: navigate\nshield:\n  margin: -1\n"),
            ":3: shield.margin: value -1 is out of range [0, 10]");
  EXPECT_EQ(config_error("mission: navigate\nshield:\n  enabled: maybe\n"),
            ":3: shield.enabled: expected true or false");
  EXPECT_EQ(config_error("mission: navigate\nsuccess:\n  max_collisions: -2\n"),
            ":3: success.max_collisions: value -2 is out of range [0, 1000000000]");
  EXPECT_EQ(config_error("mission: navigate\nsuccess:\n  max_colisions: 1\n"),
            ":3: success.max_colisions: unknown key (did you mean success.max_collisions?)");
}
