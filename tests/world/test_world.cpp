// Unit tests of the world library: physics, observations, rewards, metrics, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "swarm/world/world.hpp"
#include "world_test_state.hpp"

namespace sw = swarm::world;

namespace {

using swarm::test::make_state;

sw::MissionParams navigate(int n) {
  sw::MissionParams p = sw::default_params(sw::Mission::kNavigate);
  p.num_uavs = p.num_landmarks = n;
  return p;
}

const std::vector<sw::Vec2> kZeroU(8, sw::Vec2{});

}  // namespace

TEST(unit_world, integration_uses_old_velocity_then_damping_then_force) {
  sw::MissionParams p = navigate(1);
  sw::State s = make_state({{0.0, 0.0}}, {{5.0, 5.0}});
  s.v[0] = {1.0, -2.0};
  const sw::Vec2 u[1] = {{1.0, 0.5}};
  sw::step(p, s, u);
  // p += v dt with the old v; v = 0.75 v + F dt with F = u * 5.
  EXPECT_DOUBLE_EQ(s.p[0].x, 0.1);
  EXPECT_DOUBLE_EQ(s.p[0].y, -0.2);
  EXPECT_DOUBLE_EQ(s.v[0].x, 0.75 + 0.5);
  EXPECT_DOUBLE_EQ(s.v[0].y, -1.5 + 0.25);
  EXPECT_EQ(s.t, 1);
}

TEST(unit_world, speed_cap_scales_velocity_to_max_speed) {
  sw::MissionParams p = sw::default_params(sw::Mission::kRoundup);
  p.num_obstacles = 0;
  sw::State s = make_state({{-0.5, 0}, {0.5, 0}, {0, 0.5}, {0, -0.5}}, {});
  s.v[0] = {3.0, 4.0};  // pursuer, cap 1.0
  s.v[3] = {0.1, 0.0};  // target, below its cap 1.3: untouched by the cap
  sw::step(p, s, kZeroU.data());
  EXPECT_NEAR(sw::norm(s.v[0]), 1.0, 1e-15);
  EXPECT_NEAR(s.v[0].x / s.v[0].y, 0.75, 1e-12);  // direction kept
  EXPECT_DOUBLE_EQ(s.v[3].x, 0.075);
}

TEST(unit_world, contact_force_is_softplus_of_penetration_and_symmetric) {
  sw::MissionParams p = navigate(2);
  // Overlapping by 0.1 m along x: dist 0.2, dmin 0.3.
  sw::State s = make_state({{0.0, 0.0}, {0.2, 0.0}}, {{5, 5}, {6, 6}});
  sw::step(p, s, kZeroU.data());
  const double k = 0.001;
  const double z = -(0.2 - 0.3) / k;
  const double pen = k * (z + std::log1p(std::exp(-z)));
  const double f = 100.0 * pen;  // along -x for agent 0
  EXPECT_NEAR(s.v[0].x, -f * 0.1, 1e-12);
  EXPECT_NEAR(s.v[1].x, f * 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(s.v[0].y, 0.0);
}

TEST(unit_world, far_apart_agents_feel_no_contact_force) {
  sw::MissionParams p = navigate(2);
  sw::State s = make_state({{-0.9, 0.0}, {0.9, 0.0}}, {{0, 0}, {1, 1}});
  sw::step(p, s, kZeroU.data());
  EXPECT_EQ(s.v[0].x, 0.0);
  EXPECT_EQ(s.v[1].x, 0.0);
}

TEST(unit_world, coincident_centres_give_zero_force_never_nan) {
  sw::MissionParams p = navigate(2);
  sw::State s = make_state({{0.3, 0.3}, {0.3, 0.3}}, {{0, 0}, {1, 1}});
  sw::step(p, s, kZeroU.data());
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(sw::finite(s.p[i]));
    EXPECT_TRUE(sw::finite(s.v[i]));
  }
  EXPECT_EQ(s.v[0].x, 0.0);
}

TEST(unit_world, obstacles_push_agents_but_never_move) {
  sw::MissionParams p = sw::default_params(sw::Mission::kRoundup);
  p.num_obstacles = 1;
  sw::State s = make_state({{0.25, 0.0}, {-0.8, 0.8}, {0.8, 0.8}, {0.8, -0.8}}, {{0.0, 0.0}});
  sw::step(p, s, kZeroU.data());
  EXPECT_GT(s.v[0].x, 0.0);  // pushed away from the obstacle (dist 0.25 < 0.275)
  EXPECT_EQ(s.fixed[0], (sw::Vec2{0.0, 0.0}));
}

TEST(unit_world, navigate_landmarks_do_not_collide) {
  sw::MissionParams p = navigate(1);
  sw::State s = make_state({{0.0, 0.0}}, {{0.01, 0.0}});
  sw::step(p, s, kZeroU.data());
  EXPECT_EQ(s.v[0].x, 0.0);
}

TEST(unit_world, non_finite_and_out_of_range_actions_are_repaired_and_counted) {
  sw::MissionParams p = navigate(2);
  sw::State s = make_state({{-0.5, 0}, {0.5, 0}}, {{0, 0}, {1, 1}});
  const sw::Vec2 u[2] = {{std::numeric_limits<double>::quiet_NaN(), 3.0}, {0.5, -0.5}};
  EXPECT_EQ(sw::step(p, s, u), 2);
  EXPECT_NEAR(s.v[0].x, 0.0, 1e-12);  // plus a contact force of ~1e-305
  EXPECT_DOUBLE_EQ(s.v[0].y, 0.5);  // clamped to 1 * accel 5 * dt 0.1
  EXPECT_TRUE(sw::finite(s.v[0]));
}

TEST(unit_world, navigate_observation_layout) {
  sw::MissionParams p = navigate(3);
  sw::State s = make_state({{0.1, 0.2}, {0.3, 0.4}, {-0.5, -0.6}}, {{1, 1}, {2, 2}, {3, 3}});
  s.v[1] = {0.7, 0.8};
  ASSERT_EQ(sw::obs_dim(p, 1), 18);
  std::vector<float> o(18);
  sw::observe(p, 1, {s.p.data(), s.v.data(), s.fixed.data()}, o.data());
  EXPECT_FLOAT_EQ(o[0], 0.7f);
  EXPECT_FLOAT_EQ(o[3], 0.4f);
  EXPECT_FLOAT_EQ(o[4], 0.7f);   // landmark 0 relative x
  EXPECT_FLOAT_EQ(o[10], -0.2f); // other agent 0 relative x
  EXPECT_FLOAT_EQ(o[12], -0.8f); // other agent 2 relative x
  for (int i = 14; i < 18; ++i) EXPECT_EQ(o[i], 0.0f);
}

TEST(unit_world, roundup_observation_layout) {
  sw::MissionParams p = sw::default_params(sw::Mission::kRoundup);
  sw::State s = make_state({{0, 0}, {0.1, 0}, {0.2, 0}, {0.5, 0.5}}, {{-1, 0}, {1, 0}});
  s.v[3] = {0.3, -0.3};
  EXPECT_EQ(sw::obs_dim(p, 0), 16);
  EXPECT_EQ(sw::obs_dim(p, 3), 14);
  std::vector<float> o(16);
  sw::observe(p, 0, {s.p.data(), s.v.data(), s.fixed.data()}, o.data());
  EXPECT_FLOAT_EQ(o[14], 0.3f);  // the target's velocity comes last
  EXPECT_FLOAT_EQ(o[15], -0.3f);
  EXPECT_FLOAT_EQ(o[12], 0.5f);  // rel(target)
}

TEST(unit_world, observe_all_equals_per_agent_observe_from_a_view) {
  sw::MissionParams p = sw::default_params(sw::Mission::kRoundup);
  sw::Rng rng(5);
  sw::State s = sw::reset(p, rng);
  std::vector<float> all;
  sw::observe_all(p, s, all);
  std::size_t off = 0;
  for (int i = 0; i < sw::num_agents(p); ++i) {
    std::vector<float> one(sw::obs_dim(p, i));
    sw::observe(p, i, {s.p.data(), s.v.data(), s.fixed.data()}, one.data());
    for (std::size_t j = 0; j < one.size(); ++j) EXPECT_EQ(one[j], all[off + j]);
    off += one.size();
  }
  EXPECT_EQ(off, all.size());
}

TEST(unit_world, navigate_standard_reward_and_metrics) {
  sw::MissionParams p = navigate(3);
  // Agents 0 and 1 overlap (dist 0.2 < 0.3); agent 2 sits on landmark 2.
  sw::State s = make_state({{0, 0}, {0.2, 0}, {0.9, 0.9}}, {{0, 0.5}, {0.2, 0}, {0.9, 0.95}});
  double r[3];
  sw::rewards(p, s, sw::RewardScheme::kStandard, r);
  const double g = -(0.5 + 0.0 + 0.05);
  EXPECT_NEAR(r[0], 0.5 * g - 0.5, 1e-12);
  EXPECT_NEAR(r[1], 0.5 * g - 0.5, 1e-12);
  EXPECT_NEAR(r[2], 0.5 * g, 1e-12);
  const sw::StepMetrics m = sw::metrics(p, s);
  EXPECT_EQ(m.uav_collisions, 1);
  EXPECT_EQ(m.landmarks_occupied, 2);  // landmarks 1 (0.0 away) and 2 (0.05 away)
  EXPECT_NEAR(m.nearest_sum, 0.55, 1e-12);
  EXPECT_NEAR(m.literature_reward, -3 * 0.55 - 3 - 2, 1e-12);
}

TEST(unit_world, navigate_paper_reward_eq3_and_collision_penalty) {
  sw::MissionParams p = navigate(3);
  sw::State s = make_state({{0, 0}, {0.2, 0}, {0.9, 0.9}}, {{0, 0.5}, {0.2, 0.05}, {0.9, 0.95}});
  double r[3];
  sw::rewards(p, s, sw::RewardScheme::kPaper, r);
  EXPECT_NEAR(r[0], -0.1 * std::hypot(0.2, 0.05) - 10.0, 1e-12);  // nearest >= 0.1
  EXPECT_NEAR(r[1], 10.0 - 10.0, 1e-12);                          // on a landmark, collides
  EXPECT_NEAR(r[2], 10.0, 1e-12);
}

TEST(unit_world, roundup_rewards_both_schemes) {
  sw::MissionParams p = sw::default_params(sw::Mission::kRoundup);
  // Pursuer 0 touches the target (dist 0.1 < 0.125); pursuers 1, 2 overlap each other;
  // pursuer 2 touches obstacle 0; the target sits at x = 0.95 (boundary penalty 0.5).
  sw::State s = make_state({{0.85, 0.0}, {-0.5, 0.0}, {-0.4, 0.0}, {0.95, 0.0}},
                           {{-0.3, 0.25}, {0.0, -0.8}});
  double r[4];
  sw::rewards(p, s, sw::RewardScheme::kStandard, r);
  for (int a = 0; a < 3; ++a) EXPECT_DOUBLE_EQ(r[a], 10.0);
  EXPECT_NEAR(r[3], -10.0 - 0.5, 1e-12);
  sw::rewards(p, s, sw::RewardScheme::kPaper, r);
  EXPECT_NEAR(r[0], 10.0, 1e-12);
  EXPECT_NEAR(r[1], 1.0 / 1.45 - 10.0, 1e-12);
  EXPECT_NEAR(r[2], 1.0 / 1.35 - 10.0 - 10.0, 1e-12);
  EXPECT_NEAR(r[3], -10.0 + 0.1 * (0.1 + 1.45 + 1.35) - 0.5, 1e-12);
  const sw::StepMetrics m = sw::metrics(p, s);
  EXPECT_EQ(m.captures, 1);
  EXPECT_EQ(m.uav_collisions, 1);
  EXPECT_EQ(m.obstacle_contacts, 1);
  EXPECT_NEAR(m.nearest_sum, 0.1, 1e-12);
}

TEST(unit_world, boundary_penalty_branches) {
  sw::MissionParams p = sw::default_params(sw::Mission::kRoundup);
  p.num_obstacles = 0;
  double r[4];
  sw::State s = make_state({{-0.5, 0.5}, {-0.5, -0.5}, {0.5, -0.5}, {1.2, 0.0}}, {});
  sw::rewards(p, s, sw::RewardScheme::kStandard, r);
  EXPECT_NEAR(r[3], -std::exp(2 * 1.2 - 2), 1e-12);
  s.p[3] = {3.0, 0.0};
  sw::rewards(p, s, sw::RewardScheme::kStandard, r);
  EXPECT_DOUBLE_EQ(r[3], -10.0);
}

TEST(unit_world, same_seed_same_episode_and_rng_output_is_fixed) {
  // The generator's output is part of the project's contract: pin its first values.
  sw::Rng a(7);
  sw::Rng b(7);
  EXPECT_EQ(a.next_u64(), b.next_u64());
  sw::Rng pinned(0);
  EXPECT_EQ(pinned.next_u64(), 0x99ec5f36cb75f2b4ULL);
  sw::MissionParams p = sw::default_params(sw::Mission::kRoundup);
  sw::Rng r1(123);
  sw::Rng r2(123);
  sw::State s1 = sw::reset(p, r1);
  sw::State s2 = sw::reset(p, r2);
  for (int k = 0; k < 25; ++k) {
    std::vector<sw::Vec2> u(4);
    for (auto& x : u) x = {r1.uniform(-1, 1), r1.uniform(-1, 1)};
    for (auto& x : u) x = {r2.uniform(-1, 1), r2.uniform(-1, 1)};
    sw::step(p, s1, u.data());
    sw::step(p, s2, u.data());
  }
  for (int i = 0; i < 4; ++i) EXPECT_EQ(s1.p[i], s2.p[i]);
  sw::Rng r3(124);
  EXPECT_FALSE(sw::reset(p, r3).p[0] == sw::reset(p, r1).p[0]);
}

TEST(unit_world, reset_respects_spawn_ranges) {
  sw::MissionParams p = sw::default_params(sw::Mission::kRoundup);
  sw::Rng rng(1);
  for (int e = 0; e < 200; ++e) {
    sw::State s = sw::reset(p, rng);
    for (const auto& x : s.p) EXPECT_LE(std::max(std::abs(x.x), std::abs(x.y)), 1.0);
    for (const auto& x : s.fixed) EXPECT_LE(std::max(std::abs(x.x), std::abs(x.y)), 0.9);
    for (const auto& x : s.v) EXPECT_EQ(x, (sw::Vec2{0, 0}));
  }
}

TEST(unit_world, normal_has_unit_variance) {
  sw::Rng rng(9);
  double sum = 0, sq = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal();
    sum += x;
    sq += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sq / n, 1.0, 0.01);
}

TEST(unit_world, mpe_action_mapping_clamps_then_differences) {
  const double a[5] = {0.3, 0.2, 1.7, -0.5, 0.4};
  const sw::Vec2 u = sw::mpe_action_to_u(a);
  EXPECT_DOUBLE_EQ(u.x, 1.0 - 0.2);
  EXPECT_DOUBLE_EQ(u.y, 0.4 - 0.0);
}
