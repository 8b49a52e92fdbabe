// Every message field that arrives over DDS is checked like a config file: each test
// breaks one field of a valid message and expects a refusal that names it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "swarm/link/validate.hpp"

namespace {

namespace link = swarm::link;
namespace world = swarm::world;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// As the ground station publishes a navigate mission of 3 UAVs and 3 landmarks.
link::MissionInfo navigate() {
  link::MissionInfo m;
  m.mission_id = 7;
  m.kind = world::Mission::kNavigate;
  m.num_uavs = 3;
  m.fixed = {{0.1, 0.2}, {-0.3, 0.4}, {0.5, -0.6}};
  for (int i = 0; i < 3; ++i) m.uavs.push_back({i, world::Role::kUav, ""});
  m.dt = 0.1;
  m.step_limit = 25;
  m.state_timeout = 1.0;
  return m;
}

// Roundup: 3 pursuers, 1 target, 2 obstacles.
link::MissionInfo roundup() {
  link::MissionInfo m = navigate();
  m.kind = world::Mission::kRoundup;
  m.num_targets = 1;
  m.fixed = {{0.2, 0.2}, {-0.2, -0.2}};
  m.uavs.clear();
  for (int i = 0; i < 3; ++i) m.uavs.push_back({i, world::Role::kPursuer, ""});
  m.uavs.push_back({3, world::Role::kTarget, "00ff00ff00ff00ff"});
  return m;
}

link::StepStatesMsg states() {
  link::StepStatesMsg s;
  s.mission_id = 7;
  s.step = 4;
  for (int i = 0; i < 3; ++i) s.uavs.push_back({i, {0.1 * i, -0.1 * i}, {0.01, 0.02}});
  return s;
}

link::AgentStatusMsg status() {
  link::AgentStatusMsg s;
  s.uav_id = 2;
  s.mission_id = 7;
  s.state = link::Lifecycle::kActive;
  s.model_checksum = "0123456789abcdef";
  s.role = "uav";
  s.last_step = 3;
  s.inference_us = 12.5;
  s.detail = "landmarks replaced";
  return s;
}

link::MissionStatusMsg mission_status() {
  link::MissionStatusMsg s;
  s.mission_id = 7;
  s.step = 5;
  s.outcome = link::Outcome::kRunning;
  s.return_sum = -3.5;
  s.literature_return = -1.2;
  s.landmarks_occupied = 1;
  for (int i = 0; i < 3; ++i) s.uavs.push_back({i, true, 0, 0, 0});
  return s;
}

// The refusal's reason names `field`.
template <typename M>
void expect_refused(const M& m, const std::string& field) {
  const link::Refusal r = link::check(m);
  ASSERT_FALSE(r.ok()) << "accepted, expected a refusal naming " << field;
  EXPECT_NE(std::string(r.what()).find(field), std::string::npos) << r.what();
}

TEST(Validate, ValidMessagesPass) {
  EXPECT_TRUE(link::check(navigate()).ok()) << link::check(navigate()).what();
  EXPECT_TRUE(link::check(roundup()).ok()) << link::check(roundup()).what();
  EXPECT_TRUE(link::check(states()).ok()) << link::check(states()).what();
  EXPECT_TRUE(link::check(status()).ok()) << link::check(status()).what();
  EXPECT_TRUE(link::check(mission_status()).ok()) << link::check(mission_status()).what();
  link::MissionInfo abort = navigate();
  abort.command = link::Command::kAbort;
  abort.revision = 2;  // an abort after two replaces
  EXPECT_TRUE(link::check(abort).ok()) << link::check(abort).what();
}

TEST(Validate, MissionStateTimeoutMustBeFinitePositiveAndBounded) {
  for (double t : {kInf, -kInf, kNaN, 0.0, -1.0, 601.0, 1e300}) {
    link::MissionInfo m = navigate();
    m.state_timeout = t;
    expect_refused(m, "state_timeout");
  }
}

TEST(Validate, MissionDtAndStepLimitInRange) {
  for (double dt : {kNaN, kInf, 0.0, -0.1, 1.5}) {
    link::MissionInfo m = navigate();
    m.dt = dt;
    expect_refused(m, "dt");
  }
  for (int steps : {0, -1, 1000001}) {
    link::MissionInfo m = navigate();
    m.step_limit = steps;
    expect_refused(m, "step_limit");
  }
}

TEST(Validate, MissionEnumsMustBeKnown) {
  link::MissionInfo m = navigate();
  m.kind = static_cast<world::Mission>(2);
  expect_refused(m, "kind");
  m = navigate();
  m.command = static_cast<link::Command>(3);
  expect_refused(m, "command");
  m = navigate();
  m.command = static_cast<link::Command>(-1);
  expect_refused(m, "command");
  m = navigate();
  m.uavs[1].role = static_cast<world::Role>(7);
  expect_refused(m, "role");
}

TEST(Validate, MissionIdAndRevisionSane) {
  link::MissionInfo m = navigate();
  m.mission_id = 0;
  expect_refused(m, "mission_id");
  m = navigate();
  m.revision = 1;  // a start is revision 0
  expect_refused(m, "revision");
  m = navigate();
  m.command = link::Command::kReplace;
  m.revision = 0;
  expect_refused(m, "revision");
  m.revision = 27;  // 25 steps: at most 26 revisions
  expect_refused(m, "revision");
}

TEST(Validate, MissionCountsMustAgree) {
  link::MissionInfo m = navigate();
  m.num_uavs = 4;  // 3 assignments
  expect_refused(m, "uavs");
  m = navigate();
  m.num_uavs = 0;
  expect_refused(m, "num_uavs");
  m = navigate();
  m.num_uavs = 129;
  expect_refused(m, "num_uavs");
  m = navigate();
  m.num_targets = 1;  // navigate has no targets
  expect_refused(m, "num_targets");
  m = roundup();
  m.num_targets = 0;
  expect_refused(m, "num_targets");
  m = roundup();
  m.num_uavs = 127;  // 127 pursuers + 1 target fit; the assignments do not
  expect_refused(m, "uavs");
  m = roundup();
  m.num_targets = 200;
  expect_refused(m, "num_targets");
}

TEST(Validate, MissionAssignmentsInRangeUniqueAndOfTheRightRole) {
  link::MissionInfo m = navigate();
  m.uavs[2].uav_id = 3;
  expect_refused(m, "uav_id 3");
  m = navigate();
  m.uavs[2].uav_id = -1;
  expect_refused(m, "uav_id -1");
  m = navigate();
  m.uavs[2].uav_id = 0;
  expect_refused(m, "twice");
  m = navigate();
  m.uavs[0].role = world::Role::kPursuer;
  expect_refused(m, "role");
  m = roundup();
  m.uavs[3].role = world::Role::kPursuer;  // agent 3 is the target
  expect_refused(m, "role");
  m = navigate();
  m.uavs[0].model_checksum = "not hex!";
  expect_refused(m, "model_checksum");
}

TEST(Validate, MissionPlacesCountedAndFinite) {
  link::MissionInfo m = navigate();
  m.fixed.clear();  // navigate needs a landmark
  expect_refused(m, "places");
  m.fixed.assign(link::kMaxPlaces + 1, {0.0, 0.0});
  expect_refused(m, "places");
  for (double x : {kNaN, kInf, -kInf, 2e6}) {
    m = navigate();
    m.fixed[1].y = x;
    expect_refused(m, "places[1]");
  }
  m = roundup();
  m.fixed.clear();  // roundup may fly without obstacles
  EXPECT_TRUE(link::check(m).ok()) << link::check(m).what();
}

TEST(Validate, OperatorCommands) {
  link::MissionInfo c;  // as swarm-ctl sends it: only command and places are set
  c.command = link::Command::kAbort;
  EXPECT_TRUE(link::check_command(c).ok());
  c.command = link::Command::kReplace;
  c.fixed = {{0.5, 0.5}};
  EXPECT_TRUE(link::check_command(c).ok());
  c.fixed[0].x = kNaN;
  EXPECT_FALSE(link::check_command(c).ok());
  c.fixed.clear();
  EXPECT_FALSE(link::check_command(c).ok());
  c.fixed.assign(link::kMaxPlaces + 1, {0.0, 0.0});
  EXPECT_FALSE(link::check_command(c).ok());
  c.command = link::Command::kStart;  // only the ground station starts missions
  c.fixed = {{0.5, 0.5}};
  EXPECT_FALSE(link::check_command(c).ok());
  c.command = static_cast<link::Command>(9);
  EXPECT_FALSE(link::check_command(c).ok());
}

TEST(Validate, StepStatesFiniteInRangeAndConsistent) {
  for (double x : {kNaN, kInf, -2e6}) {
    link::StepStatesMsg s = states();
    s.uavs[1].p.x = x;
    expect_refused(s, "position");
    s = states();
    s.uavs[1].v.y = x;
    expect_refused(s, "velocity");
  }
  link::StepStatesMsg s = states();
  s.step = -1;
  expect_refused(s, "step");
  s = states();
  s.step = 1000001;
  expect_refused(s, "step");
  s = states();
  s.mission_id = 0;
  expect_refused(s, "mission_id");
  s = states();
  s.revision = 6;  // step 4: at most revision 5
  expect_refused(s, "revision");
  s = states();
  s.uavs[2].uav_id = 3;  // 3 entries: ids 0..2
  expect_refused(s, "uav_id 3");
  s = states();
  s.uavs[2].uav_id = 0;
  expect_refused(s, "twice");
  s = states();
  s.uavs.clear();
  expect_refused(s, "uavs");
  s.uavs.resize(129);
  expect_refused(s, "uavs");
}

TEST(Validate, AgentStatusFields) {
  link::AgentStatusMsg s = status();
  s.uav_id = 128;
  expect_refused(s, "uav_id");
  s = status();
  s.state = static_cast<link::Lifecycle>(5);
  expect_refused(s, "state");
  s = status();
  s.last_step = -2;
  expect_refused(s, "last_step");
  for (double us : {kNaN, kInf, -1.0}) {
    s = status();
    s.inference_us = us;
    expect_refused(s, "inference_us");
  }
  s = status();
  s.model_checksum = "zz";
  expect_refused(s, "model_checksum");
  s = status();
  s.role = "admiral";
  expect_refused(s, "role");
  s = status();
  s.role = "shared";  // a shared actor (issue 19) flies this UAV
  EXPECT_TRUE(link::check(s).ok()) << link::check(s).what();
  s = status();
  s.detail = "line\x1b[2J";
  expect_refused(s, "detail");
}

TEST(Validate, MissionStatusFields) {
  link::MissionStatusMsg s = mission_status();
  s.outcome = static_cast<link::Outcome>(5);
  expect_refused(s, "outcome");
  s = mission_status();
  s.literature_return = kNaN;
  expect_refused(s, "literature_return");
  s = mission_status();
  s.step = -3;
  expect_refused(s, "step");
  s = mission_status();
  s.captures = -1;
  expect_refused(s, "captures");
  s = mission_status();
  s.uavs[0].uav_id = 5;
  expect_refused(s, "uav_id 5");
}

TEST(Validate, RefusalKeepsTheFirstReasonAndNeverOverflows) {
  link::Refusal r;
  EXPECT_TRUE(r.ok());
  r.set("first %d", 1);
  r.set("second");
  EXPECT_STREQ(r.what(), "first 1");
  link::Refusal long_one;
  long_one.set("%s", std::string(1000, 'x').c_str());
  EXPECT_EQ(std::string(long_one.what()).size(), 159u);
}

}  // namespace

namespace {

TEST(LogLimit, FirstFewThenOnePerPeriodWithTheCountOfTheRest) {
  using Clock = swarm::link::LogLimit::Clock;
  swarm::link::LogLimit limit(3, std::chrono::seconds(1));
  const Clock::time_point t0{};
  int printed = 0;
  for (int i = 0; i < 1000; ++i) printed += limit.admit(t0 + std::chrono::microseconds(i)) ? 1 : 0;
  EXPECT_EQ(printed, 3);  // the burst, all within the first second
  EXPECT_EQ(limit.total(), 1000u);
  EXPECT_TRUE(limit.admit(t0 + std::chrono::milliseconds(1001)));
  EXPECT_EQ(limit.suppressed(), 997u);  // the summary line says how many were not shown
  EXPECT_FALSE(limit.admit(t0 + std::chrono::milliseconds(1500)));
  EXPECT_TRUE(limit.admit(t0 + std::chrono::milliseconds(2002)));
  EXPECT_EQ(limit.suppressed(), 1u);
}

}  // namespace

// Roundup in groups (world/groups.hpp): 6 pursuers in 2 groups of three, 2 targets.
TEST(Validate, MissionGroupsAreConsistent) {
  link::MissionInfo m = roundup();
  m.num_uavs = 6;
  m.num_targets = 2;
  m.group_size = 3;
  m.uavs.clear();
  const int group[6] = {1, 0, 1, 0, 1, 0};
  for (int i = 0; i < 6; ++i) m.uavs.push_back({i, world::Role::kPursuer, "", group[i], 6 + group[i]});
  m.uavs.push_back({6, world::Role::kTarget, ""});
  m.uavs.push_back({7, world::Role::kTarget, ""});
  ASSERT_TRUE(link::check(m).ok()) << link::check(m).what();
  const world::Groups g = link::groups_of(m);
  EXPECT_EQ(g.members, (std::vector<int>{1, 3, 5, 0, 2, 4}));
  EXPECT_EQ(g.target_of, (std::vector<int>{6, 7}));
  link::MissionInfo moved = m;  // after a strike both groups chase target 7: still valid
  for (auto& a : moved.uavs) {
    if (a.group >= 0) a.target = 7;
  }
  EXPECT_TRUE(link::check(moved).ok()) << link::check(moved).what();
  link::MissionInfo split = m;  // one group naming two targets
  split.uavs[1].target = 7;
  EXPECT_FALSE(link::check(split).ok());
  link::MissionInfo four = m;  // a group of four
  four.uavs[0].group = 0;
  four.uavs[0].target = 6;
  EXPECT_FALSE(link::check(four).ok());
  link::MissionInfo none = m;  // a group in a mission without groups
  none.group_size = 0;
  EXPECT_FALSE(link::check(none).ok());
  link::MissionInfo wrong_size = m;
  wrong_size.group_size = 2;
  EXPECT_FALSE(link::check(wrong_size).ok());
  link::MissionInfo target_grouped = m;  // a target in a group
  target_grouped.uavs[6].group = 0;
  EXPECT_FALSE(link::check(target_grouped).ok());
}

// Navigate in groups (world/groups.hpp): 6 UAVs in 2 groups of three, `target` the index of
// each UAV's matched landmark.
TEST(Validate, NavigateGroupsAreConsistent) {
  link::MissionInfo m = navigate();
  m.num_uavs = 6;
  m.group_size = 3;
  m.fixed = {{0.5, 0.0}, {-0.5, 0.0}, {0.5, 0.5}, {-0.5, 0.5}, {0.5, -0.5}, {-0.5, -0.5}};
  m.uavs.clear();
  const int group[6] = {1, 0, 1, 0, 1, 0};
  for (int i = 0; i < 6; ++i) m.uavs.push_back({i, world::Role::kUav, "", group[i], 5 - i});
  ASSERT_TRUE(link::check(m).ok()) << link::check(m).what();
  const world::Groups g = link::groups_of(m);
  EXPECT_EQ(g.members, (std::vector<int>{1, 3, 5, 0, 2, 4}));
  EXPECT_EQ(g.landmarks, (std::vector<int>{0, 2, 4, 1, 3, 5}));
  EXPECT_EQ(g.landmark_of, (std::vector<int>{5, 4, 3, 2, 1, 0}));
  EXPECT_EQ(link::params_of(m).group_size, 3);
  link::MissionInfo twice = m;  // a landmark matched to two UAVs
  twice.uavs[0].target = 4;
  EXPECT_FALSE(link::check(twice).ok());
  link::MissionInfo four = m;  // a group of four
  four.uavs[0].group = 0;
  EXPECT_FALSE(link::check(four).ok());
  link::MissionInfo outside = m;  // a landmark beyond the places
  outside.uavs[0].target = 6;
  EXPECT_FALSE(link::check(outside).ok());
  link::MissionInfo ungrouped = m;  // group_size 0 with groups sent
  ungrouped.group_size = 0;
  EXPECT_FALSE(link::check(ungrouped).ok());
  link::MissionInfo few = m;  // groups need one landmark per UAV
  few.fixed.pop_back();
  for (auto& a : few.uavs) a.target = std::min(a.target, 4);
  EXPECT_FALSE(link::check(few).ok());
  link::MissionInfo missing = m;  // a UAV without a group
  missing.uavs[2].group = -1;
  missing.uavs[2].target = -1;
  EXPECT_FALSE(link::check(missing).ok());
}

// What each UAV observes (issue 19): full (all zeros) or local within world::validate's ranges.
TEST(Validate, MissionObservationInRange) {
  link::MissionInfo m = navigate();
  m.observation.kind = world::ObservationKind::kLocal;
  m.observation.neighbours = 5;
  m.observation.landmarks = 6;
  m.observation.range = 3.0;
  EXPECT_TRUE(link::check(m).ok()) << link::check(m).what();
  EXPECT_EQ(link::params_of(m).observation, m.observation);
  EXPECT_EQ(link::params_of(navigate()).observation, world::Observation{});
  const link::MissionInfo local = m;

  for (int kind : {2, 255, -1}) {
    m = local;
    m.observation.kind = static_cast<world::ObservationKind>(kind);
    expect_refused(m, "observation_kind");
  }
  m = navigate();
  m.observation.neighbours = 1;
  expect_refused(m, "observation full");
  m = navigate();
  m.observation.range = kNaN;
  expect_refused(m, "observation full");
  for (int k : {-1, 17, 65535}) {
    m = local;
    m.observation.neighbours = k;
    expect_refused(m, "observation_neighbours");
  }
  for (int l : {0, -1, 17}) {
    m = local;
    m.observation.landmarks = l;
    expect_refused(m, "observation_landmarks");
  }
  for (double r : {0.0, -1.0, kNaN, kInf, 1000.5}) {
    m = local;
    m.observation.range = r;
    expect_refused(m, "observation_range");
  }
  // Navigate without groups only.
  link::MissionInfo r = roundup();
  r.observation = local.observation;
  expect_refused(r, "observation local: only for navigate without groups");
}
