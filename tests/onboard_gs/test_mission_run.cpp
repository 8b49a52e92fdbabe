// swarm::groundstation::MissionRun without DDS: validation of incoming actions (NaN, out of
// range, unknown id: rejected, counted, never applied), deadline-miss and failsafe
// accounting, the status message and summary.json.
#include <gtest/gtest.h>

#include <iterator>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <limits>

#include "alloc_counter.hpp"
#include "swarm/groundstation/live_map.hpp"
#include "swarm/groundstation/mission_run.hpp"
#include "swarm/groundstation/outputs.hpp"

namespace {

namespace gs = swarm::groundstation;
namespace world = swarm::world;
using swarm::link::ActionMsg;

constexpr std::uint32_t kMission = 42;

gs::MissionRun navigate_run(int steps = 5) {
  return gs::MissionRun(world::default_params(world::Mission::kNavigate), 9, kMission, steps);
}

ActionMsg action(int uav, int step, float ax, float ay) {
  ActionMsg a;
  a.uav_id = uav;
  a.mission_id = kMission;
  a.step = step;
  a.ax = ax;
  a.ay = ay;
  return a;
}

// The u applied to `uav` in the last step, from the recorded trajectory.
world::Vec2 applied(const gs::MissionRun& run, int uav) {
  const auto& rows = run.trajectory();
  return rows[rows.size() - run.num_agents() + uav].u;
}

TEST(MissionRun, AcceptsAndAppliesAValidAction) {
  gs::MissionRun run = navigate_run();
  EXPECT_EQ(run.submit(action(0, 0, 0.5f, -0.25f)), gs::Verdict::kAccepted);
  EXPECT_TRUE(run.answered(0));
  EXPECT_FALSE(run.all_answered());
  run.advance();
  EXPECT_EQ(applied(run, 0).x, 0.5);
  EXPECT_EQ(applied(run, 0).y, -0.25);
  EXPECT_EQ(run.uavs()[0].flags.failsafe_steps, 0u);
}

TEST(MissionRun, RejectsNanAndOutOfRangeAndNeverAppliesThem) {
  gs::MissionRun run = navigate_run();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(run.submit(action(0, 0, nan, 0.0f)), gs::Verdict::kInvalid);
  EXPECT_EQ(run.submit(action(1, 0, 1.5f, 0.0f)), gs::Verdict::kInvalid);
  EXPECT_EQ(run.submit(action(2, 0, 0.0f, -std::numeric_limits<float>::infinity())),
            gs::Verdict::kInvalid);
  EXPECT_TRUE(run.all_answered());  // rejected answers end the wait; failsafe is flown
  run.advance();
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(run.uavs()[i].flags.rejected_actions, 1u) << i;
    EXPECT_EQ(run.uavs()[i].flags.failsafe_steps, 1u) << i;
    EXPECT_EQ(run.uavs()[i].flags.missed_deadlines, 0u) << i;  // it did answer
    EXPECT_EQ(applied(run, i).x, 0.0) << i;
    EXPECT_EQ(applied(run, i).y, 0.0) << i;
  }
}

TEST(MissionRun, CountsUnknownIdsAndIgnoresOtherStepsAndMissions) {
  gs::MissionRun run = navigate_run();
  EXPECT_EQ(run.submit(action(3, 0, 0.0f, 0.0f)), gs::Verdict::kUnknownUav);
  EXPECT_EQ(run.submit(action(-1, 0, 0.0f, 0.0f)), gs::Verdict::kUnknownUav);
  EXPECT_EQ(run.rejected_unknown(), 2u);
  EXPECT_EQ(run.submit(action(0, 1, 0.1f, 0.1f)), gs::Verdict::kIgnored);  // future step
  ActionMsg other = action(0, 0, 0.1f, 0.1f);
  other.mission_id = kMission + 1;
  EXPECT_EQ(run.submit(other), gs::Verdict::kIgnored);
  EXPECT_FALSE(run.answered(0));
  EXPECT_EQ(run.submit(action(0, 0, 0.1f, 0.1f)), gs::Verdict::kAccepted);
  EXPECT_EQ(run.submit(action(0, 0, 0.9f, 0.9f)), gs::Verdict::kIgnored);  // duplicate
  run.advance();
  EXPECT_FLOAT_EQ(static_cast<float>(applied(run, 0).x), 0.1f);
}

TEST(MissionRun, CountsMissedDeadlinesOfLiveUavsOnly) {
  gs::MissionRun run = navigate_run();
  run.mark_lost(2);
  EXPECT_FALSE(run.alive(2));
  run.submit(action(0, 0, 0.2f, 0.2f));
  EXPECT_FALSE(run.all_answered());  // uav 1 is alive and silent
  run.advance();
  EXPECT_EQ(run.uavs()[0].flags.missed_deadlines, 0u);
  EXPECT_EQ(run.uavs()[1].flags.missed_deadlines, 1u);
  EXPECT_EQ(run.uavs()[1].flags.failsafe_steps, 1u);
  EXPECT_EQ(run.uavs()[2].flags.missed_deadlines, 0u);  // lost: failsafe, not a miss
  EXPECT_EQ(run.uavs()[2].flags.failsafe_steps, 1u);
  EXPECT_EQ(run.uavs()[2].lost_at_step, 0);
  EXPECT_EQ(run.total_missed(), 1u);
  EXPECT_EQ(applied(run, 1).x, 0.0);
}

TEST(MissionRun, FailsafeFlaggedActionIsAppliedAndCounted) {
  gs::MissionRun run = navigate_run();
  ActionMsg a = action(0, 0, 0.0f, 0.0f);
  a.failsafe = true;
  EXPECT_EQ(run.submit(a), gs::Verdict::kAccepted);
  run.advance();
  EXPECT_EQ(run.uavs()[0].flags.failsafe_steps, 1u);
}

TEST(MissionRun, FillStatusCarriesTheAccountingWithoutAllocating) {
  gs::MissionRun run = navigate_run();
  run.submit(action(7, 0, 0.0f, 0.0f));
  run.advance();
  swarm::link::MissionStatusMsg s;
  s.uavs.reserve(run.num_agents());
  swarm::test::start_counting_allocations();
  run.fill_status(swarm::link::Outcome::kRunning, 123, s);
  EXPECT_EQ(swarm::test::stop_counting_allocations(), 0u);
  EXPECT_EQ(s.step, 1);
  EXPECT_EQ(s.mission_id, kMission);
  EXPECT_EQ(s.stamp_ns, 123u);
  EXPECT_EQ(s.rejected_unknown, 1u);
  ASSERT_EQ(s.uavs.size(), 3u);
  EXPECT_EQ(s.uavs[1].missed_deadlines, 1u);
  EXPECT_EQ(s.literature_return, run.metrics().R);
}

TEST(MissionRun, ReplaceChecksTheCountAndBumpsTheRevision) {
  gs::MissionRun run = navigate_run();
  EXPECT_THROW(run.replace_fixed({{0.0, 0.0}}), std::invalid_argument);
  EXPECT_THROW(run.replace_fixed({{0.0, 0.0}, {NAN, 0.0}, {0.0, 0.0}}), std::invalid_argument);
  EXPECT_EQ(run.revision(), 0u);
  run.replace_fixed({{0.1, 0.1}, {0.2, 0.2}, {0.3, 0.3}});
  EXPECT_EQ(run.revision(), 1u);
  EXPECT_EQ(run.state().fixed[2].x, 0.3);
}

TEST(MissionRun, StatesCarryTheRevisionAndStaleRevisionActionsAreRejected) {
  gs::MissionRun run = navigate_run();
  swarm::link::StepStatesMsg states;
  run.fill_states(0, states);
  EXPECT_EQ(states.revision, 0u);
  run.replace_fixed({{0.1, 0.1}, {0.2, 0.2}, {0.3, 0.3}});
  run.fill_states(0, states);
  EXPECT_EQ(states.revision, 1u);
  ASSERT_EQ(states.uavs.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(states.uavs[i].uav_id, i);
    EXPECT_EQ(states.uavs[i].p, run.state().p[i]);
    EXPECT_EQ(states.uavs[i].v, run.state().v[i]);
  }
  ActionMsg old = action(0, 0, 0.3f, 0.3f);  // computed with revision 0's places
  EXPECT_EQ(run.submit(old), gs::Verdict::kInvalid);
  ActionMsg failsafe = action(1, 0, 0.0f, 0.0f);
  failsafe.failsafe = true;  // zero under any revision
  EXPECT_EQ(run.submit(failsafe), gs::Verdict::kAccepted);
  ActionMsg fresh = action(2, 0, 0.3f, 0.3f);
  fresh.revision = 1;
  EXPECT_EQ(run.submit(fresh), gs::Verdict::kAccepted);
  run.advance();
  EXPECT_EQ(run.uavs()[0].flags.rejected_actions, 1u);
  EXPECT_EQ(applied(run, 0).x, 0.0);
  EXPECT_FLOAT_EQ(static_cast<float>(applied(run, 2).x), 0.3f);
}

TEST(Outputs, SummaryJsonHasTheEpisodeAndPerUavFields) {
  gs::MissionRun run = navigate_run(2);
  run.submit(action(0, 0, 2.0f, 0.0f));  // rejected
  run.submit(action(9, 0, 0.0f, 0.0f));  // unknown id
  run.advance();
  run.mark_lost(2);
  run.submit(action(0, 1, 0.1f, 0.0f));
  run.submit(action(1, 1, 0.1f, 0.0f));
  run.advance();
  gs::RunConfig config;
  config.mode = gs::Mode::kRealtime;
  config.rate_hz = 50.0;
  gs::RunResult result;
  result.outcome = swarm::link::Outcome::kFailed;
  result.step_us = {100.0, -1.0};
  const std::string path = ::testing::TempDir() + "unit_summary.json";
  gs::write_summary_json(path, run, config, result);
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("mission"), "navigate");
  EXPECT_EQ(j.at("mode"), "realtime");
  EXPECT_EQ(j.at("rate_hz"), 50.0);
  EXPECT_EQ(j.at("seed"), 9);
  EXPECT_EQ(j.at("mission_id"), kMission);
  EXPECT_EQ(j.at("steps"), 2);
  EXPECT_EQ(j.at("outcome"), "failed");
  EXPECT_EQ(j.at("success"), false);
  EXPECT_EQ(j.at("missed_deadlines"), 2);  // uav 1 at step 0, uav 2 at step 0
  EXPECT_EQ(j.at("rejected_unknown"), 1);
  EXPECT_EQ(j.at("metrics").at("R"), run.metrics().R);
  EXPECT_EQ(j.at("metrics").at("returns").size(), 3u);
  EXPECT_EQ(j.at("step_time_us").at("steps"), 1);  // the -1 step is not counted
  EXPECT_EQ(j.at("step_time_us").at("median"), 100.0);
  ASSERT_EQ(j.at("uavs").size(), 3u);
  EXPECT_EQ(j.at("uavs")[0].at("rejected_actions"), 1);
  EXPECT_EQ(j.at("uavs")[0].at("failsafe_steps"), 1);
  EXPECT_EQ(j.at("uavs")[2].at("alive"), false);
  EXPECT_EQ(j.at("uavs")[2].at("lost_at_step"), 1);
  EXPECT_EQ(j.at("uavs")[2].at("state"), "lost");  // not its last report
  EXPECT_EQ(j.at("metrics").count("captures"), 0u);  // navigate: no roundup metrics
  EXPECT_EQ(j.at("replaces").size(), 0u);
  EXPECT_EQ(j.at("aborted_at_step"), -1);
}

TEST(MissionRun, CheckPlacesGivesTheReason) {
  gs::MissionRun run = navigate_run();
  EXPECT_NE(run.check_places({{0.0, 0.0}}).find("1 places given, the mission has 3 landmarks"),
            std::string::npos);
  EXPECT_NE(run.check_places({{0.0, 0.0}, {NAN, 0.0}, {0.0, 0.0}}).find("place 2 is not finite"),
            std::string::npos);
  EXPECT_NE(run.check_places({{0.0, 0.0}, {0.0, 0.0}, {0.0, 1.6}}).find("outside the arena"),
            std::string::npos);
  EXPECT_EQ(run.check_places({{0.0, 0.0}, {1.5, -1.5}, {0.0, 0.0}}), "");
}

// A larger world (navigate12.yaml: spawn half-width 2 m) has an arena 1.5 times its spawn
// square: the planned points of reconnaissance12_shared.yaml and a replace out to 3 m fit.
TEST(MissionRun, TheArenaGrowsWithTheSpawnSquare) {
  world::MissionParams p = world::default_params(world::Mission::kNavigate);
  p.num_uavs = p.num_landmarks = 2;
  p.agent_spawn = p.landmark_spawn = 2.0;
  EXPECT_DOUBLE_EQ(gs::place_limit(p), 3.0);
  EXPECT_DOUBLE_EQ(gs::place_limit(world::default_params(world::Mission::kNavigate)), 1.5);
  gs::MissionRun run(p, 9, kMission, 5);
  EXPECT_EQ(run.check_places({{2.9, -2.9}, {-1.6, 0.0}}), "");
  EXPECT_NE(run.check_places({{3.1, 0.0}, {0.0, 0.0}}).find("outside the arena [-3, 3] m"), std::string::npos);
}

TEST(Outputs, SummaryAndSvgRecordEveryReplaceAndTheAbort) {
  gs::MissionRun run = navigate_run(3);
  run.advance();
  run.replace_fixed({{0.1, 0.1}, {0.2, 0.2}, {0.3, 0.3}});
  run.advance();
  run.replace_fixed({{-0.1, 0.1}, {-0.2, 0.2}, {-0.3, 0.3}});
  run.mark_aborted();
  gs::RunConfig config;
  gs::RunResult result;
  result.outcome = swarm::link::Outcome::kAborted;
  const std::string path = ::testing::TempDir() + "unit_replaces.json";
  gs::write_summary_json(path, run, config, result);
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j.at("replaces").size(), 2u);
  EXPECT_EQ(j.at("replaces")[0].at("step"), 1);
  EXPECT_EQ(j.at("replaces")[0].at("revision"), 1);
  EXPECT_EQ(j.at("replaces")[1].at("step"), 2);
  EXPECT_EQ(j.at("replaces")[1].at("places")[2][0], -0.3);
  EXPECT_EQ(j.at("aborted_at_step"), 2);
  EXPECT_EQ(j.at("outcome"), "aborted");
  const std::string svg_path = ::testing::TempDir() + "unit_replaces.svg";
  gs::write_trajectory_svg(svg_path, run);
  std::ifstream svg_in(svg_path);
  const std::string svg((std::istreambuf_iterator<char>(svg_in)), std::istreambuf_iterator<char>());
  EXPECT_NE(svg.find("rev 1 @1"), std::string::npos);
  EXPECT_NE(svg.find("rev 2 @2"), std::string::npos);
  EXPECT_NE(svg.find("abort @2"), std::string::npos);
  EXPECT_NE(svg.find("aborted at step 2"), std::string::npos);
  EXPECT_NE(svg.find("replaced place"), std::string::npos);  // legend
}

// Issue 23: an aborted mission printed `verdict=goal met` (the goal test of a mission cut
// short); it says where it was aborted and summary.json has goal_met false.
TEST(Outputs, AnAbortedMissionHasNoGoalMetVerdict) {
  gs::MissionRun run = navigate_run(5);
  run.set_goal([] { return true; });  // the goal would read as met
  run.advance();
  run.advance();
  ASSERT_TRUE(run.goal_met());
  run.mark_aborted();
  EXPECT_EQ(run.verdict().rfind("aborted at step 2, ", 0), 0u) << run.verdict();
  EXPECT_EQ(run.verdict().find("goal met"), std::string::npos) << run.verdict();
  gs::RunResult result;
  result.outcome = swarm::link::Outcome::kAborted;
  const std::string path = ::testing::TempDir() + "unit_aborted_verdict.json";
  gs::write_summary_json(path, run, gs::RunConfig{}, result);
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("goal_met"), false);
  EXPECT_EQ(j.at("success"), false);
  EXPECT_EQ(j.at("verdict").get<std::string>().rfind("aborted at step 2", 0), 0u);
  const std::string text = gs::operator_summary(run, result);
  EXPECT_NE(text.find("mission 42 (navigate, seed 9): aborted, 2 of 5 steps"), std::string::npos)
      << text;
}

// Issue 23: a UAV lost for good showed lost_steps=0 (only a rejoin added its loss); the
// steps since its loss count, in summary.json and the operator summary.
TEST(Outputs, AUavLostToTheEndCountsItsLostSteps) {
  gs::MissionRun run = navigate_run(5);
  run.advance();
  run.mark_lost(2);  // at step 1
  for (int k = 0; k < 4; ++k) run.advance();
  ASSERT_EQ(run.step(), 5);
  EXPECT_EQ(run.lost_steps(2), 4u);
  EXPECT_EQ(run.lost_steps(0), 0u);
  gs::RunResult result;
  result.outcome = swarm::link::Outcome::kFailed;
  const std::string path = ::testing::TempDir() + "unit_lost_steps.json";
  gs::write_summary_json(path, run, gs::RunConfig{}, result);
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("uavs")[2].at("lost_steps"), 4);
  EXPECT_EQ(j.at("uavs")[0].at("lost_steps"), 0);
  const std::string text = gs::operator_summary(run, result);
  EXPECT_NE(text.find("UAVs lost at the end: 1 of 3: uav 2 lost (4 steps lost)"), std::string::npos)
      << text;
}

TEST(Outputs, AnErrorHasNoMetrics) {
  gs::MissionRun run = navigate_run();
  gs::RunConfig config;
  gs::RunResult result;
  result.error = "UAVs not ready after 1 s: 0 (never seen)";
  const std::string path = ::testing::TempDir() + "unit_error.json";
  gs::write_summary_json(path, run, config, result);
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("outcome"), "error");
  EXPECT_EQ(j.at("success"), false);
  EXPECT_EQ(j.count("metrics"), 0u);
  EXPECT_EQ(j.at("error"), result.error);
}

TEST(MissionRun, CollisionsMakeAMetGoalFailUnderTheSuccessRule) {
  // Two UAVs so big that they spawn overlapping (the contact then throws them apart),
  // landmarks always occupied: the goal is met, with one collision.
  world::MissionParams p = world::default_params(world::Mission::kNavigate);
  p.num_uavs = 2;
  p.num_landmarks = 2;
  p.uav.size = 3.0;
  p.occupy_radius = 10.0;
  gs::MissionRun run(p, 1, kMission, 2);
  swarm::shield::Params shield;
  shield.enabled = true;
  shield.margin = 0.2;
  shield.contacts = true;
  shield.crowd = true;
  run.set_rules(world::SuccessRule{}, shield);
  const swarm::link::MissionInfo info = run.mission_info(swarm::link::Command::kStart, 1.0);
  EXPECT_TRUE(info.shield_enabled);
  EXPECT_EQ(info.shield_margin, 0.2);
  EXPECT_TRUE(info.shield_contacts);
  EXPECT_TRUE(info.shield_crowd);
  ActionMsg a = action(0, 0, 0.1f, 0.0f);
  a.shielded = true;
  run.submit(a);
  run.advance();
  run.advance();
  EXPECT_TRUE(run.goal_met());
  EXPECT_EQ(run.metrics().collisions, 1);
  EXPECT_FALSE(run.succeeded());
  // The spawn overlap is named as unavoidable, and still counts under the default count: all.
  EXPECT_EQ(run.spawn_floor().uav_pairs, 1);
  EXPECT_EQ(run.verdict(), "goal met, 1 collision (1 unavoidable: overlapping at spawn; at most 0)");
  EXPECT_EQ(run.uavs()[0].shield_interventions, 1u);
  EXPECT_EQ(run.total_shield_interventions(), 1u);
  world::SuccessRule avoidable;  // count: avoidable leaves the spawn floor out
  avoidable.avoidable_only = true;
  run.set_rules(avoidable, shield);
  EXPECT_TRUE(run.succeeded());
  EXPECT_EQ(run.verdict(), "goal met, 1 collision (1 unavoidable: overlapping at spawn; at most 0 avoidable)");
  world::SuccessRule lenient;
  lenient.max_collisions = 1;
  run.set_rules(lenient, shield);
  EXPECT_TRUE(run.succeeded());
  gs::RunResult result;
  result.outcome = swarm::link::Outcome::kSucceeded;
  const std::string path = ::testing::TempDir() + "unit_summary_rule.json";
  gs::write_summary_json(path, run, gs::RunConfig{}, result);
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("collisions"), 1);
  EXPECT_EQ(j.at("goal_met"), true);
  EXPECT_EQ(j.at("success_rule").at("max_collisions"), 1);
  EXPECT_EQ(j.at("success_rule").at("count"), "all");
  EXPECT_EQ(j.at("spawn_overlaps"), 1);
  EXPECT_EQ(j.at("avoidable_collisions"), 1 - j.at("spawn_floor_steps").get<int>());
  EXPECT_EQ(j.at("shield").at("enabled"), true);
  EXPECT_EQ(j.at("shield_interventions"), 1);
  EXPECT_EQ(j.at("uavs")[0].at("shield_interventions"), 1);
  swarm::shield::Params bad;
  bad.horizon = 0;
  EXPECT_THROW(run.set_rules(lenient, bad), std::invalid_argument);
}

TEST(Outputs, StepTimesSkipUnansweredSteps) {
  const gs::StepTimes t = gs::step_times({-1.0, 30.0, 10.0, 20.0, -1.0});
  EXPECT_EQ(t.counted, 3);
  EXPECT_EQ(t.median_us, 20.0);
  EXPECT_EQ(t.max_us, 30.0);
}

}  // namespace

TEST(MissionRun, LiveMapShowsShieldActiveWhileTheShieldActedRecently) {
  gs::MissionRun run = navigate_run(gs::kShieldRecentSteps + 5);
  gs::LiveMap map(run, "realtime", 10.0);
  ActionMsg a = action(1, 0, 0.2f, 0.0f);
  a.shielded = true;
  ASSERT_EQ(run.submit(a), gs::Verdict::kAccepted);
  run.advance();
  map.publish(run, swarm::link::Outcome::kRunning);
  gs::MapSnapshot s = map.snapshot();
  EXPECT_TRUE(s.uavs[1].shield_active);
  EXPECT_EQ(s.uavs[1].shield_interventions, 1u);
  EXPECT_EQ(s.uavs[1].shield_last_step, 0);
  EXPECT_FALSE(s.uavs[0].shield_active) << "the shield never changed uav 0's action";
  const nlohmann::json j = nlohmann::json::parse(gs::LiveMap::to_json(s));
  EXPECT_EQ(j.at("uavs").at(1).at("shield_active"), true);
  EXPECT_EQ(j.at("uavs").at(1).at("shield_interventions"), 1);
  EXPECT_EQ(j.at("uavs").at(0).at("shield_active"), false);
  // Unshielded steps after it: active until kShieldRecentSteps steps have passed since.
  for (int k = 2; k < gs::kShieldRecentSteps; ++k) run.advance();
  map.publish(run, swarm::link::Outcome::kRunning);
  EXPECT_TRUE(map.snapshot().uavs[1].shield_active) << "step " << run.step();
  run.advance();
  map.publish(run, swarm::link::Outcome::kRunning);
  s = map.snapshot();
  EXPECT_FALSE(s.uavs[1].shield_active) << "step " << run.step();
  EXPECT_EQ(s.uavs[1].shield_interventions, 1u);
  // A lost UAV is never shown shield active.
  a = action(2, run.step(), 0.0f, 0.2f);
  a.shielded = true;
  ASSERT_EQ(run.submit(a), gs::Verdict::kAccepted);
  run.mark_lost(2);
  map.publish(run, swarm::link::Outcome::kRunning);
  EXPECT_FALSE(map.snapshot().uavs[2].shield_active);
  EXPECT_EQ(map.snapshot().uavs[2].state, "lost");
}

TEST(MissionRun, LiveMapShowsLiveUavsAbortedAfterAnAbortAndLostOnesLost) {
  gs::MissionRun run = navigate_run(5);
  gs::LiveMap map(run, "realtime", 10.0);
  run.advance();
  run.mark_lost(2);
  map.publish(run, swarm::link::Outcome::kRunning);
  EXPECT_NE(map.snapshot().uavs[0].state, "aborted") << "no abort yet";
  run.mark_aborted();
  map.publish(run, swarm::link::Outcome::kAborted);
  const gs::MapSnapshot s = map.snapshot();
  EXPECT_EQ(s.uavs[0].state, "aborted");
  EXPECT_EQ(s.uavs[1].state, "aborted");
  EXPECT_EQ(s.uavs[2].state, "lost");
  const nlohmann::json j = nlohmann::json::parse(gs::LiveMap::to_json(s));
  EXPECT_EQ(j.at("uavs").at(0).at("state"), "aborted");
  EXPECT_EQ(j.at("aborted_at"), 1);
}
