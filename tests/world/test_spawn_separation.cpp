// world.spawn_separation: agents redrawn at reset until every pair is that far apart. Off
// (0) it leaves the MPE reset stream alone; on, every reset keeps it, even at the densest
// value validate() allows; bad values are refused naming the key; model files carry it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "swarm/world/config.hpp"
#include "swarm/world/rng.hpp"
#include "swarm/world/world.hpp"

namespace sw = swarm::world;

namespace {

double min_pair_distance(const sw::State& s) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.p.size(); ++i) {
    for (std::size_t j = i + 1; j < s.p.size(); ++j) d = std::min(d, sw::norm(s.p[i] - s.p[j]));
  }
  return d;
}

sw::MissionParams navigate(int uavs, double separation) {
  sw::MissionParams p = sw::default_params(sw::Mission::kNavigate);
  p.num_uavs = uavs;
  p.num_landmarks = uavs;
  p.spawn_separation = separation;
  return p;
}

std::string parse_error(const std::string& world_lines) {
  try {
    sw::parse_mission(YAML::Load("mission: navigate\nworld:\n" + world_lines), "test.yaml");
  } catch (const sw::ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(unit_spawn_separation, zero_is_the_mpe_reset) {
  // Without it 6 UAVs overlap at reset often (the reason for the key); the stream with 0 is
  // the plain one: one draw per coordinate, agents first.
  const sw::MissionParams p = navigate(6, 0.0);
  int overlapping = 0;
  for (std::uint64_t e = 0; e < 500; ++e) {
    sw::Rng a(e), b(e);
    const sw::State s = sw::reset(p, a);
    for (const sw::Vec2& q : s.p) {
      EXPECT_EQ(q.x, b.uniform(-1.0, 1.0));
      EXPECT_EQ(q.y, b.uniform(-1.0, 1.0));
    }
    if (min_pair_distance(s) < 2 * p.uav.size) ++overlapping;
  }
  EXPECT_GT(overlapping, 100);  // about 2 in 3 resets of 6 UAVs in the 2 m square
}

TEST(unit_spawn_separation, every_reset_keeps_it) {
  const sw::MissionParams p = navigate(6, 0.45);
  ASSERT_NO_THROW(sw::validate(p));
  for (std::uint64_t e = 0; e < 3000; ++e) {
    sw::Rng rng(e), again(e);
    const sw::State s = sw::reset(p, rng);
    ASSERT_GE(min_pair_distance(s), 0.45) << "episode " << e;
    for (const sw::Vec2& q : s.p) {
      ASSERT_LE(std::abs(q.x), 1.0);
      ASSERT_LE(std::abs(q.y), 1.0);
    }
    const sw::State t = sw::reset(p, again);  // deterministic
    for (std::size_t i = 0; i < s.p.size(); ++i) ASSERT_EQ(s.p[i].x, t.p[i].x);
    for (std::size_t k = 0; k < s.fixed.size(); ++k) ASSERT_EQ(s.fixed[k].y, t.fixed[k].y);
  }
}

TEST(unit_spawn_separation, the_densest_allowed_value_still_places_everyone) {
  // The largest separation validate() takes for 20 agents in the 2 m square, and roundup's
  // targets kept apart too.
  for (const sw::Mission m : {sw::Mission::kNavigate, sw::Mission::kRoundup}) {
    sw::MissionParams p = m == sw::Mission::kNavigate ? navigate(20, 0.0) : sw::default_params(m);
    if (m == sw::Mission::kRoundup) p.num_uavs = 19;  // + 1 target
    double lo = 0.0, hi = 2.0;
    for (int i = 0; i < 60; ++i) {
      p.spawn_separation = 0.5 * (lo + hi);
      try {
        sw::validate(p);
        lo = p.spawn_separation;
      } catch (const std::invalid_argument&) {
        hi = p.spawn_separation;
      }
    }
    p.spawn_separation = lo;
    ASSERT_GT(lo, 0.3);
    p.spawn_separation = lo + 1e-3;
    EXPECT_THROW(sw::validate(p), std::invalid_argument);
    p.spawn_separation = lo;
    for (std::uint64_t e = 0; e < 300; ++e) {
      sw::Rng rng(e);
      ASSERT_GE(min_pair_distance(sw::reset(p, rng)), lo) << "episode " << e;
    }
  }
}

TEST(unit_spawn_separation, bad_values_are_refused_naming_the_key) {
  EXPECT_NE(parse_error("  uavs: 6\n  spawn_separation: -0.1\n").find("spawn_separation"), std::string::npos);
  EXPECT_NE(parse_error("  uavs: 6\n  spawn_separation: .nan\n").find("spawn_separation"), std::string::npos);
  EXPECT_NE(parse_error("  uavs: 6\n  spawn_separation: 2\n").find("spawn_separation"), std::string::npos);
  EXPECT_NE(parse_error("  uavs: 6\n  spawn_separation: far\n").find("spawn_separation"), std::string::npos);
  EXPECT_EQ(parse_error("  uavs: 6\n  spawn_separation: 0.45\n"), "");
}

TEST(unit_spawn_separation, model_files_carry_it_only_when_set) {
  EXPECT_EQ(sw::mission_yaml(navigate(3, 0.0), "").find("spawn_separation"), std::string::npos);
  const sw::MissionFile back = sw::parse_mission(YAML::Load(sw::mission_yaml(navigate(6, 0.45), "")), "text");
  EXPECT_EQ(back.params.spawn_separation, 0.45);
}
