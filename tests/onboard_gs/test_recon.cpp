// swarm::groundstation::ReconTracker without DDS: the planned points become the mission's
// landmarks, the covered fraction counts live UAVs only, a lost UAV gives one new plan for
// the others (kept clear of it; its landmark on the nearest new point), and the record does not
// allocate.
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "alloc_counter.hpp"
#include "swarm/groundstation/live_map.hpp"
#include "swarm/groundstation/recon.hpp"

namespace {

namespace gs = swarm::groundstation;
namespace sp = swarm::plan;
namespace world = swarm::world;

sp::ReconSpec square_spec() {
  sp::ReconSpec s;
  s.area = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  s.radius = 0.6;
  s.options.min_separation = 0.45;
  return s;
}

}  // namespace

TEST(recon_tracker, plans_fly_as_landmarks_and_replan_after_a_loss) {
  gs::MissionRun run(world::default_params(world::Mission::kNavigate), 4, 7, 10);
  gs::ReconTracker t(square_spec(), 3, run.steps());
  ASSERT_EQ(t.initial_places().size(), 3u);
  run.set_initial_fixed(t.initial_places());
  EXPECT_EQ(run.state().fixed[1].x, t.initial_places()[1].x);
  EXPECT_EQ(run.revision(), 0u);
  t.record(run);
  const double all = t.course()[0];
  EXPECT_TRUE(std::isfinite(all));
  EXPECT_TRUE(std::isnan(t.course()[1]));

  std::vector<world::Vec2> places;
  EXPECT_FALSE(t.replan(run, places));  // everyone flies: the plan stands
  run.advance();
  run.mark_lost(1);
  swarm::test::start_counting_allocations();  // recording a step allocates nothing
  t.record(run);
  EXPECT_EQ(swarm::test::stop_counting_allocations(), 0u);
  ASSERT_TRUE(t.replan(run, places));
  ASSERT_EQ(places.size(), 3u);
  const gs::ReconTracker::PlanRecord& p = t.plans().back();
  EXPECT_EQ(p.uavs, (std::vector<int>{0, 2}));
  EXPECT_EQ(p.step, 1);
  EXPECT_EQ(p.revision, 1u);
  EXPECT_EQ(p.points.size(), 2u);
  // The first two are the 2-UAV plan kept clear of the lost UAV; the lost UAV's landmark
  // doubles the new point nearest to it.
  const sp::Plan two = sp::plan_for(square_spec(), 2, {run.state().p[1]});
  EXPECT_TRUE(two.separated);
  EXPECT_EQ(places[0].x, two.points[0].x);
  EXPECT_EQ(places[1].y, two.points[1].y);
  const world::Vec2 lost = run.state().p[1];
  const std::size_t near =
      std::hypot(two.points[0].x - lost.x, two.points[0].y - lost.y) <=
              std::hypot(two.points[1].x - lost.x, two.points[1].y - lost.y)
          ? 0
          : 1;
  EXPECT_EQ(places[2].x, two.points[near].x);
  EXPECT_EQ(places[2].y, two.points[near].y);
  EXPECT_DOUBLE_EQ(t.planned_fraction(), two.planned_fraction);
  run.replace_fixed(places);
  EXPECT_EQ(run.revision(), p.revision);
  EXPECT_FALSE(t.replan(run, places));  // the same live UAVs: no new plan
  EXPECT_EQ(t.plans().size(), 2u);
}

TEST(recon_tracker, goal_is_coverage_and_lost_uavs_cover_nothing) {
  auto params = world::default_params(world::Mission::kNavigate);
  gs::MissionRun run(params, 4, 7, 10);
  gs::ReconTracker t(square_spec(), 3, run.steps());
  run.set_initial_fixed(t.initial_places());
  run.set_goal([&t] { return t.goal_met(); });
  t.record(run);
  const double spawned = t.covered_fraction();
  EXPECT_EQ(run.goal_met(), spawned >= 0.95 * t.planned_fraction());
  run.mark_lost(0);
  run.mark_lost(1);
  run.mark_lost(2);
  t.record(run);
  EXPECT_EQ(t.covered_fraction(), 0.0);
  EXPECT_FALSE(run.goal_met());
  EXPECT_FALSE(run.succeeded());
  std::vector<world::Vec2> places;
  EXPECT_FALSE(t.replan(run, places));  // nobody left to plan for
}

// The live map (the operator's page) carries the area, the footprint radius, the plan and
// the fractions of a reconnaissance mission, and follows a re-plan; other missions have none.
TEST(recon_tracker, live_map_carries_area_footprints_and_plan) {
  gs::MissionRun run(world::default_params(world::Mission::kNavigate), 4, 7, 10);
  gs::ReconTracker t(square_spec(), 3, run.steps());
  run.set_initial_fixed(t.initial_places());
  t.record(run);
  gs::LiveMap map(run, "lockstep", 0.0);
  EXPECT_EQ(nlohmann::json::parse(gs::LiveMap::to_json(map.snapshot())).count("reconnaissance"), 0u);
  map.set_recon(&t, run);
  nlohmann::json j = nlohmann::json::parse(gs::LiveMap::to_json(map.snapshot()));
  ASSERT_EQ(j.count("reconnaissance"), 1u);
  const nlohmann::json& r = j["reconnaissance"];
  ASSERT_EQ(r["area"].size(), 4u);
  EXPECT_EQ(r["area"][2][0].get<double>(), 1.0);
  EXPECT_EQ(r["area"][2][1].get<double>(), 1.0);
  EXPECT_EQ(r["footprint_radius"].get<double>(), 0.6);
  ASSERT_EQ(r["points"].size(), 3u);
  EXPECT_EQ(r["points"][1][0].get<double>(), t.plans().back().points[1].x);
  EXPECT_EQ(r["planned_fraction"].get<double>(), t.planned_fraction());
  EXPECT_EQ(r["covered_fraction"].get<double>(), t.covered_fraction());
  EXPECT_GT(t.covered_fraction(), 0.0);

  run.advance();
  run.mark_lost(1);
  t.record(run);
  std::vector<world::Vec2> places;
  ASSERT_TRUE(t.replan(run, places));
  map.publish(run, swarm::link::Outcome::kRunning);
  j = nlohmann::json::parse(gs::LiveMap::to_json(map.snapshot()));
  EXPECT_EQ(j["reconnaissance"]["points"].size(), 2u);  // the 2-UAV re-plan
  EXPECT_EQ(j["reconnaissance"]["planned_fraction"].get<double>(), t.planned_fraction());
}
