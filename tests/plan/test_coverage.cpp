// The coverage planner: fractions with a known answer, polygon checks and containment,
// determinism, and plans that beat the obvious ones.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "swarm/plan/coverage.hpp"

namespace sp = swarm::plan;
using sp::Vec2;

namespace {

constexpr double kPi = 3.14159265358979323846;
const std::vector<Vec2> kSquare{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};  // 2 m x 2 m

}  // namespace

TEST(plan_coverage, fraction_of_a_square_has_the_known_answer) {
  const sp::AreaGrid g(kSquare, 400);
  EXPECT_EQ(g.samples().size(), 400u * 400u);
  const Vec2 centre{0, 0};
  // A disc of 0.5 m inside the square: pi 0.25 / 4.
  EXPECT_NEAR(g.covered(&centre, 1, 0.5), kPi * 0.25 / 4.0, 2e-3);
  // A disc of 1 m at a corner: a quarter disc, pi / 4 / 4.
  const Vec2 corner{1, 1};
  EXPECT_NEAR(g.covered(&corner, 1, 1.0), kPi / 16.0, 2e-3);
  // Big enough to hold the whole square (half-diagonal sqrt 2), and one that misses it.
  EXPECT_DOUBLE_EQ(g.covered(&centre, 1, 1.5), 1.0);
  const Vec2 far{5, 5};
  EXPECT_DOUBLE_EQ(g.covered(&far, 1, 1.0), 0.0);
  // Two discs that do not overlap add up; a point not in use counts nothing.
  const Vec2 two[2] = {{-0.5, 0}, {0.5, 0}};
  EXPECT_NEAR(g.covered(two, 2, 0.4), 2 * kPi * 0.16 / 4.0, 2e-3);
  const unsigned char use[2] = {1, 0};
  EXPECT_NEAR(g.covered(two, 2, 0.4, use), kPi * 0.16 / 4.0, 2e-3);
}

TEST(plan_coverage, triangle_area_and_containment) {
  const std::vector<Vec2> tri{{0, 0}, {1, 0}, {0, 1}};
  EXPECT_DOUBLE_EQ(sp::polygon_area(tri), 0.5);
  EXPECT_TRUE(sp::inside(tri, {0.2, 0.2}));
  EXPECT_FALSE(sp::inside(tri, {0.6, 0.6}));
  EXPECT_FALSE(sp::inside(tri, {-0.1, 0.5}));
  // An L shape (non-convex): the notch is outside.
  const std::vector<Vec2> ell{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  EXPECT_DOUBLE_EQ(sp::polygon_area(ell), 3.0);
  EXPECT_TRUE(sp::inside(ell, {0.5, 1.5}));
  EXPECT_FALSE(sp::inside(ell, {1.5, 1.5}));
  const sp::AreaGrid g(ell, 100);
  EXPECT_NEAR(static_cast<double>(g.samples().size()) / (100.0 * 100.0), 0.75, 1e-9);
  for (const Vec2& s : g.samples()) EXPECT_TRUE(sp::inside(ell, s));
}

TEST(plan_coverage, bad_polygons_are_refused_with_the_reason) {
  EXPECT_NE(sp::polygon_problem({{0, 0}, {1, 0}}).find("at least 3 vertices"), std::string::npos);
  EXPECT_NE(sp::polygon_problem({{0, 0}, {1, 0}, {2, 0}}).find("no area"), std::string::npos);
  // A bow tie: edges 1 and 3 cross.
  const std::string bow = sp::polygon_problem({{0, 0}, {1, 1}, {1, 0}, {0, 1}});
  EXPECT_NE(bow.find("intersects itself: edge 1"), std::string::npos) << bow;
  EXPECT_NE(bow.find("meets edge 3"), std::string::npos) << bow;
  EXPECT_NE(sp::polygon_problem({{0, 0}, {1, 0}, {1, 0}, {0, 1}}).find("same point"),
            std::string::npos);
  EXPECT_NE(sp::polygon_problem({{0, 0}, {NAN, 0}, {0, 1}}).find("not finite"), std::string::npos);
  // A spike folding back along its own edge.
  EXPECT_NE(sp::polygon_problem({{0, 0}, {2, 0}, {1, 0}, {1, 1}}).find("intersects itself"),
            std::string::npos);
  EXPECT_EQ(sp::polygon_problem(kSquare), "");
  EXPECT_THROW(sp::AreaGrid({{0, 0}, {1, 1}, {1, 0}, {0, 1}}, 10), std::invalid_argument);
  EXPECT_THROW(sp::plan_coverage(kSquare, 3, 0.0, {}), std::invalid_argument);
  EXPECT_THROW(sp::plan_coverage(kSquare, 3, NAN, {}), std::invalid_argument);
  EXPECT_THROW(sp::plan_coverage(kSquare, 0, 0.5, {}), std::invalid_argument);
}

TEST(plan_coverage, one_point_goes_to_the_centre_of_a_square) {
  const sp::Plan p = sp::plan_coverage(kSquare, 1, 0.5, {});
  ASSERT_EQ(p.points.size(), 1u);
  // Lloyd puts it at the centroid; any position with the disc inside covers the same.
  EXPECT_NEAR(p.planned_fraction, kPi * 0.25 / 4.0, 3e-3);
  EXPECT_LE(std::fabs(p.points[0].x), 0.5 + 1e-9);
  EXPECT_LE(std::fabs(p.points[0].y), 0.5 + 1e-9);
}

TEST(plan_coverage, four_points_tile_a_square_as_its_quarters) {
  // Footprints of sqrt(2)/2 m centred on the four quarters cover the square exactly.
  const sp::Plan p = sp::plan_coverage(kSquare, 4, std::sqrt(0.5) + 1e-3, {});
  EXPECT_GE(p.planned_fraction, 0.999);
  for (const Vec2& q : p.points) {
    EXPECT_NEAR(std::fabs(q.x), 0.5, 0.02);
    EXPECT_NEAR(std::fabs(q.y), 0.5, 0.02);
  }
  EXPECT_TRUE(p.separated);
}

TEST(plan_coverage, three_points_cover_more_than_lloyd_alone_and_stay_inside) {
  sp::PlanOptions o;
  o.min_separation = 0.4;
  const sp::Plan p = sp::plan_coverage(kSquare, 3, 0.6, o);
  ASSERT_EQ(p.points.size(), 3u);
  // Three discs of 0.6 m have 3.39 m^2 of the square's 4: at most 0.848.
  EXPECT_LE(p.planned_fraction, 3 * kPi * 0.36 / 4.0 + 1e-9);
  EXPECT_GE(p.planned_fraction, 0.75);
  EXPECT_GE(p.planned_fraction, p.lloyd_fraction - 0.005);
  EXPECT_TRUE(p.separated);
  for (const Vec2& q : p.points) EXPECT_TRUE(sp::inside(kSquare, q));
}

TEST(plan_coverage, the_same_inputs_give_the_same_plan) {
  const sp::Plan a = sp::plan_coverage(kSquare, 5, 0.45, {});
  const sp::Plan b = sp::plan_coverage(kSquare, 5, 0.45, {});
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    EXPECT_EQ(a.points[i].x, b.points[i].x);
    EXPECT_EQ(a.points[i].y, b.points[i].y);
  }
  EXPECT_EQ(a.planned_fraction, b.planned_fraction);
  // Another seed starts elsewhere, yet both plans cover about as much.
  sp::PlanOptions o;
  o.seed = 7;
  const sp::Plan c = sp::plan_coverage(kSquare, 5, 0.45, o);
  EXPECT_NEAR(c.planned_fraction, a.planned_fraction, 0.05);
}

TEST(plan_coverage, points_in_a_non_convex_area_stay_inside) {
  const std::vector<Vec2> ell{{-1, -1}, {1, -1}, {1, 0}, {0, 0}, {0, 1}, {-1, 1}};
  const sp::Plan p = sp::plan_coverage(ell, 3, 0.5, {});
  for (const Vec2& q : p.points) EXPECT_TRUE(sp::inside(ell, q)) << q.x << ", " << q.y;
  // The discs (3 x pi 0.25 m^2) fit in the L's 3 m^2: nearly all of their area counts.
  EXPECT_GE(p.planned_fraction, 0.95 * 3 * kPi * 0.25 / 3.0);
}

TEST(plan_coverage, points_keep_clear_of_positions_to_avoid) {
  sp::PlanOptions o;
  o.min_separation = 0.45;
  const sp::Plan free = sp::plan_coverage(kSquare, 2, 0.6, o);
  // A lost UAV parked on one of the free plan's points: the new plan keeps clear of it.
  o.avoid = {free.points[1]};
  const sp::Plan p = sp::plan_coverage(kSquare, 2, 0.6, o);
  EXPECT_TRUE(p.separated);
  for (const Vec2& q : p.points) {
    EXPECT_GE(std::hypot(q.x - o.avoid[0].x, q.y - o.avoid[0].y), 0.45 - 1e-12);
    EXPECT_TRUE(sp::inside(kSquare, q));
  }
  EXPECT_GE(std::hypot(p.points[0].x - p.points[1].x, p.points[0].y - p.points[1].y), 0.45);
  // Keeping clear costs little coverage here.
  EXPECT_GE(p.planned_fraction, 0.9 * free.planned_fraction);
  // No room at all: reported, not hidden.
  o.avoid = {{0, 0}};
  o.min_separation = 3.0;
  EXPECT_FALSE(sp::plan_coverage(kSquare, 1, 0.6, o).separated);
}
