// Unit tests of the `alloc` navigate reward (the paper's collaborative allocation,
// docs/world.md): who gets a landmark's bonus, who is sent to which landmark, what a
// collision costs, and the safety margin.
#include <gtest/gtest.h>

#include <cmath>

#include "swarm/world/config.hpp"
#include "swarm/world/world.hpp"
#include "world_test_state.hpp"

namespace sw = swarm::world;

namespace {

using swarm::test::make_state;

sw::MissionParams navigate() {
  sw::MissionParams p = sw::default_params(sw::Mission::kNavigate);
  p.reward = sw::RewardScheme::kAlloc;
  return p;
}

std::vector<double> alloc(const sw::MissionParams& p, const sw::State& s) {
  std::vector<double> r(s.p.size());
  sw::rewards(p, s, r.data());
  return r;
}

}  // namespace

TEST(unit_alloc_reward, the_nearest_uav_alone_gets_a_landmarks_bonus) {
  // UAVs 0 and 1 both within occupy_radius of landmark 0 would collide, so put UAV 1 just
  // outside the radius: the bonus goes to UAV 0, UAV 1 is sent to the uncovered landmark 1.
  const sw::MissionParams p = navigate();
  const sw::State s =
      make_state({{0, 0}, {0.5, 0}, {-0.9, -0.9}}, {{0.05, 0}, {0.5, 0.6}, {-0.9, -0.7}});
  const auto r = alloc(p, s);
  EXPECT_DOUBLE_EQ(r[0], 10.0);
  EXPECT_NEAR(r[1], -0.1 * 0.6, 1e-12);  // its own nearest landmark (0) is covered by UAV 0
  EXPECT_NEAR(r[2], -0.1 * 0.2, 1e-12);  // matched with landmark 2 (0.2 away)
  // The paper's reading gives UAV 1 the distance to its own nearest landmark instead.
  std::vector<double> paper(3);
  sw::rewards(p, s, sw::RewardScheme::kPaper, paper.data());
  EXPECT_NEAR(paper[1], -0.1 * 0.45, 1e-12);
}

TEST(unit_alloc_reward, free_uavs_are_matched_closest_pair_first) {
  // Nothing is covered. The closest free pair is (UAV 1, landmark 0) at 0.2, so UAV 0,
  // whose nearest landmark is also 0 (0.3), goes to the second nearest, landmark 1 (0.5).
  const sw::MissionParams p = navigate();
  const sw::State s =
      make_state({{-0.3, 0}, {0.2, 0}, {0.9, 0.9}}, {{0, 0}, {-0.3, 0.5}, {0.9, 0.5}});
  const auto r = alloc(p, s);
  EXPECT_NEAR(r[1], -0.1 * 0.2, 1e-12);
  EXPECT_NEAR(r[0], -0.1 * 0.5, 1e-12);
  EXPECT_NEAR(r[2], -0.1 * 0.4, 1e-12);
}

TEST(unit_alloc_reward, one_uav_covers_two_close_landmarks_and_the_spare_gets_nothing) {
  // Fig. 6(b): landmarks 0 and 1 lie 0.1 apart, UAV 0 between them covers both.
  const sw::MissionParams p = navigate();
  const sw::State s =
      make_state({{0, 0}, {0.6, 0.6}, {-0.8, 0.8}}, {{-0.05, 0}, {0.05, 0}, {-0.8, 0.85}});
  const auto r = alloc(p, s);
  EXPECT_DOUBLE_EQ(r[0], 20.0);
  EXPECT_DOUBLE_EQ(r[1], 0.0);  // every landmark is covered: no landmark, no distance term
  EXPECT_DOUBLE_EQ(r[2], 10.0);
}

TEST(unit_alloc_reward, a_collision_voids_the_bonus_so_leaving_a_contested_landmark_pays) {
  // Landmarks 0.2 apart; UAVs 0 and 1 sit on one each and overlap (0.2 < 0.3).
  const sw::MissionParams p = navigate();
  const sw::State on = make_state({{0, 0}, {0.2, 0}, {0.9, 0.9}}, {{0, 0}, {0.2, 0}, {0.9, 0.9}});
  const auto r = alloc(p, on);
  EXPECT_DOUBLE_EQ(r[0], -10.0);
  EXPECT_DOUBLE_EQ(r[1], -10.0);
  // UAV 1 backs off to 0.35 from UAV 0: no collision, UAV 0 keeps its bonus, UAV 1 pays
  // only its distance to landmark 1. Under `paper` staying would have paid 0 for both.
  const sw::State off = make_state({{0, 0}, {0.35, 0}, {0.9, 0.9}}, {{0, 0}, {0.2, 0}, {0.9, 0.9}});
  const auto q = alloc(p, off);
  EXPECT_DOUBLE_EQ(q[0], 10.0);
  EXPECT_NEAR(q[1], -0.1 * 0.15, 1e-12);
  EXPECT_GT(q[0] + q[1], r[0] + r[1] + 20.0);
  std::vector<double> paper(3);
  sw::rewards(p, on, sw::RewardScheme::kPaper, paper.data());
  EXPECT_DOUBLE_EQ(paper[0], 0.0);
  EXPECT_DOUBLE_EQ(paper[1], 0.0);
}

TEST(unit_alloc_reward, the_margin_penalises_near_misses_but_voids_nothing) {
  sw::MissionParams p = navigate();
  // UAVs 0.35 apart: no overlap (0.3), but inside 0.3 + a 0.1 margin.
  const sw::State s = make_state({{0, 0}, {0.35, 0}, {0.9, 0.9}}, {{0, 0}, {0.35, 0}, {0.9, 0.9}});
  auto r = alloc(p, s);
  EXPECT_DOUBLE_EQ(r[0], 10.0);
  EXPECT_DOUBLE_EQ(r[1], 10.0);
  p.reward_margin = 0.1;
  r = alloc(p, s);
  EXPECT_DOUBLE_EQ(r[0], 0.0);   // +10 kept (no overlap), -10 for the near miss
  EXPECT_DOUBLE_EQ(r[1], 0.0);
  EXPECT_DOUBLE_EQ(r[2], 10.0);
  EXPECT_EQ(sw::metrics(p, s).uav_collisions, 0);  // the metric stays strict overlap
}

TEST(unit_alloc_reward, the_ramped_margin_grows_linearly_to_the_overlap_penalty) {
  sw::MissionParams p = navigate();
  p.reward_margin = 0.2;
  p.reward_margin_ramp = true;
  // 0.35 apart: a quarter of the way into the 0.2 m margin (0.5 -> 0.3), so -2.5 each.
  const sw::State near =
      make_state({{0, 0}, {0.35, 0}, {0.9, 0.9}}, {{0, 0}, {0.35, 0}, {0.9, 0.9}});
  auto r = alloc(p, near);
  EXPECT_NEAR(r[0], 10.0 - 7.5, 1e-12);
  EXPECT_NEAR(r[1], 10.0 - 7.5, 1e-12);
  EXPECT_DOUBLE_EQ(r[2], 10.0);
  p.reward_margin_ramp = false;  // the step: the full -10 anywhere in the margin
  r = alloc(p, near);
  EXPECT_DOUBLE_EQ(r[0], 0.0);
  p.reward_margin_ramp = true;
  // Overlapping (0.2 < 0.3): -10 and the bonus voided, as without the ramp.
  const sw::State hit = make_state({{0, 0}, {0.2, 0}, {0.9, 0.9}}, {{0, 0}, {0.2, 0}, {0.9, 0.9}});
  r = alloc(p, hit);
  EXPECT_DOUBLE_EQ(r[0], -10.0);
  EXPECT_DOUBLE_EQ(r[1], -10.0);
  // The key reads back from a mission file's text.
  const sw::MissionFile mf = sw::parse_mission(YAML::Load(sw::mission_yaml(p, "ramp")), "ramp");
  EXPECT_TRUE(mf.params.reward_margin_ramp);
}

TEST(unit_alloc_reward, more_uavs_than_landmarks_and_more_landmarks_than_uavs) {
  sw::MissionParams p = navigate();
  p.num_uavs = 3;
  p.num_landmarks = 1;
  const sw::State few = make_state({{0, 0}, {0.5, 0}, {0.9, 0}}, {{0.3, 0}});
  auto r = alloc(p, few);
  EXPECT_NEAR(r[1], -0.1 * 0.2, 1e-12);  // the closest UAV is matched
  EXPECT_DOUBLE_EQ(r[0], 0.0);
  EXPECT_DOUBLE_EQ(r[2], 0.0);
  p.num_uavs = 1;
  p.num_landmarks = 3;
  const sw::State many = make_state({{0, 0}}, {{0.5, 0}, {0, 0.3}, {0.05, 0}});
  r = alloc(p, many);
  EXPECT_DOUBLE_EQ(r[0], 10.0);  // covers landmark 2; the others stay uncovered and unmatched
}

TEST(unit_alloc_reward, alloc_is_named_and_refused_in_roundup) {
  EXPECT_EQ(sw::reward_scheme_from_string("alloc"), sw::RewardScheme::kAlloc);
  EXPECT_STREQ(sw::to_string(sw::RewardScheme::kAlloc), "alloc");
  sw::MissionParams p = sw::default_params(sw::Mission::kRoundup);
  p.reward = sw::RewardScheme::kAlloc;
  EXPECT_THROW(sw::validate(p), std::invalid_argument);
  sw::MissionParams q = navigate();
  q.reward_margin = -0.1;
  EXPECT_THROW(sw::validate(q), std::invalid_argument);
}
