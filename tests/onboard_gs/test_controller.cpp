// The ground station's loop (run_mission) against a fake GsLink: lockstep flies every
// step with the UAVs' actions, and the execution phase does not allocate (STYLE.md
// habit 3), statuses and actions included.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "alloc_counter.hpp"
#include "swarm/groundstation/controller.hpp"
#include "swarm/groundstation/outputs.hpp"

namespace {

namespace gs = swarm::groundstation;
namespace link = swarm::link;
namespace world = swarm::world;
using Clock = std::chrono::steady_clock;

// Plays every UAV: reports it active once the mission is out, answers each published
// step sample with a fixed action, and sends a status with full-length strings every step.
class FakeLink : public gs::GsLink {
 public:
  explicit FakeLink(int n) : n_(n) { state_revisions_.reserve(1024); }
  void publish_mission(const link::MissionInfo& m) override {
    mission_id_ = m.mission_id;
    ++missions_;
    if (m.command == link::Command::kReplace) replaced_before_step_ = step_ + 1;
  }
  void publish_states(const link::StepStatesMsg& states) override {
    step_ = states.step;
    revision_ = states.revision;
    state_revisions_.push_back(states.revision);
    bool every_uav = static_cast<int>(states.uavs.size()) == n_;
    for (int i = 0; every_uav && i < n_; ++i) every_uav = states.uavs[i].uav_id == i;
    if (!every_uav) ++incomplete_samples_;
    pending_ = true;
    ++state_batches_;
    if (step_ == 1) swarm::test::start_counting_allocations();  // step 0 may warm up
  }
  void publish_status(const link::MissionStatusMsg& s) override {
    last_status_step_ = s.step;
    last_commands_handled_ = s.commands_handled;
    last_command_ok_ = s.last_command_ok;
    if (s.commands_handled > 0 && replies_.size() < 8) replies_.push_back(s.last_command_reply);
    last_outcome_ = s.outcome;
    if (s.outcome != link::Outcome::kRunning && s.outcome != link::Outcome::kWaiting) {
      allocations_ = swarm::test::stop_counting_allocations();
    }
  }
  int matched_uavs() const override { return n_; }
  void poll(Clock::time_point, gs::Inbox& inbox) override {
    for (int i = 0; i < n_; ++i) {
      link::AgentStatusMsg* slot = inbox.next_status();
      ASSERT_NE(slot, nullptr);
      link::AgentStatusMsg& s = *slot;
      s.uav_id = i;
      s.mission_id = mission_id_;
      s.state = link::Lifecycle::kActive;
      s.model_checksum.assign("0123456789abcdef");  // longer than the small-string buffer
      s.role.assign("uav");
      s.detail.assign("flying with a long enough detail string to need the heap");
    }
    if (pending_) {
      for (int i = 0; i < n_; ++i) answer(inbox, i);
      pending_ = false;
    }
  }
  // UAV `i`'s answer to the step awaited: the action (0.5, -0.5).
  void answer(gs::Inbox& inbox, int i) {
    link::ActionMsg* slot = inbox.add_action(i);
    ASSERT_NE(slot, nullptr);
    link::ActionMsg& a = *slot;
    a.uav_id = i;
    a.mission_id = mission_id_;
    a.step = step_;
    a.revision = revision_;
    a.ax = 0.5f;
    a.ay = -0.5f;
  }
  void wake() override {}

  int n_;
  std::uint32_t mission_id_ = 0;
  int step_ = -1;
  std::uint32_t revision_ = 0;
  bool pending_ = false;
  int missions_ = 0;
  int state_batches_ = 0;
  int last_status_step_ = -1;
  std::size_t allocations_ = 12345;
  std::vector<std::uint32_t> state_revisions_;  // of every step sample sent, in order
  int incomplete_samples_ = 0;                  // samples without every UAV's state once
  int replaced_before_step_ = -1;
  std::uint32_t last_commands_handled_ = 0;
  bool last_command_ok_ = true;
  std::vector<std::string> replies_;  // last_command_reply of statuses after a command
  link::Outcome last_outcome_ = link::Outcome::kWaiting;
};

// Sends `command` once, while step `at`'s actions are awaited, for the mission flown (an
// operator names the mission, as swarm-ctl does) or, `id_offset` on, another mission id.
class Commanding : public FakeLink {
 public:
  Commanding(int n, int at, link::MissionInfo command, std::uint32_t id_offset = 0)
      : FakeLink(n), at_(at), command_(std::move(command)), id_offset_(id_offset) {
    replies_.reserve(8);
  }
  void poll(Clock::time_point until, gs::Inbox& inbox) override {
    if (step_ == at_ && pending_ && !sent_) {
      command_.mission_id = mission_id_ + id_offset_;
      *inbox.add_command() = command_;
      sent_ = true;
    }
    FakeLink::poll(until, inbox);
  }
  int at_;
  link::MissionInfo command_;
  std::uint32_t id_offset_;
  bool sent_ = false;
};

TEST(Controller, ARefusedReplaceIsAnsweredAtOnceWithTheReason) {
  gs::MissionRun run(world::default_params(world::Mission::kNavigate), 3, 14, 6);
  link::MissionInfo c;
  c.command = link::Command::kReplace;
  c.fixed = {{0.4, 0.4}, {-0.4, 0.4}};  // the mission has 3 landmarks
  Commanding fake(run.num_agents(), 2, c);
  gs::RunConfig config;
  std::atomic<bool> stop{false};
  gs::run_mission(run, fake, config, stop);
  EXPECT_EQ(run.revision(), 0u);
  EXPECT_EQ(run.commands_handled(), 1u);
  ASSERT_FALSE(fake.replies_.empty());
  EXPECT_EQ(fake.replies_.front(), "replace refused: 2 places given, the mission has 3 landmarks");
  EXPECT_EQ(fake.last_commands_handled_, 1u);
  EXPECT_FALSE(fake.last_command_ok_);
  EXPECT_EQ(run.step(), 6);  // the mission goes on
}

// Issue 23: a refused replace left no trace in summary.json; it is recorded with its step
// and reason, and the operator summary counts it.
TEST(Controller, ARefusedReplaceIsInTheSummaryWithItsReason) {
  gs::MissionRun run(world::default_params(world::Mission::kNavigate), 3, 14, 6);
  link::MissionInfo c;
  c.command = link::Command::kReplace;
  c.fixed = {{0.4, 0.4}, {-0.4, 0.4}};  // the mission has 3 landmarks
  Commanding fake(run.num_agents(), 2, c);
  gs::RunConfig config;
  std::atomic<bool> stop{false};
  const gs::RunResult r = gs::run_mission(run, fake, config, stop);
  ASSERT_EQ(run.refused_replaces().size(), 1u);
  EXPECT_EQ(run.refused_replaces()[0].step, 2);
  const std::string path = ::testing::TempDir() + "unit_refused_replace.json";
  gs::write_summary_json(path, run, config, r);
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j.at("refused_replaces").size(), 1u);
  EXPECT_EQ(j.at("refused_replaces")[0].at("step"), 2);
  EXPECT_EQ(j.at("refused_replaces")[0].at("reason"),
            "2 places given, the mission has 3 landmarks");
  EXPECT_EQ(j.at("replaces").size(), 0u);
  const std::string text = gs::operator_summary(run, r);
  EXPECT_NE(text.find("replaces: 0 done, 1 refused (last: 2 places given"), std::string::npos)
      << text;
}

// Another ground station's mission status on the domain, in every poll (issue 23).
class WithAnotherGroundStation : public FakeLink {
 public:
  WithAnotherGroundStation(int n, link::Outcome outcome) : FakeLink(n), outcome_(outcome) {}
  void poll(Clock::time_point until, gs::Inbox& inbox) override {
    inbox.other_ground_station = true;
    inbox.other_mission_id = 77;
    inbox.other_outcome = outcome_;
    inbox.other_writer.guid[0] = 0xab;
    FakeLink::poll(until, inbox);
  }
  link::Outcome outcome_;
};

// A second ground station where a mission flies waited 20 s for UAVs that answer the other
// mission; it refuses at once, naming the other mission.
TEST(Controller, AnotherGroundStationFlyingHereRefusesTheStartNamingItsMission) {
  gs::MissionRun run(world::default_params(world::Mission::kNavigate), 3, 20, 6);
  WithAnotherGroundStation fake(run.num_agents(), link::Outcome::kRunning);
  gs::RunConfig config;
  config.ready_timeout = 20.0;
  std::atomic<bool> stop{false};
  const auto t0 = Clock::now();
  const gs::RunResult r = gs::run_mission(run, fake, config, stop);
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - t0).count(), 3.0);
  EXPECT_EQ(run.step(), 0);
  EXPECT_EQ(r.error.rfind("another ground station (participant ab", 0), 0u) << r.error;
  EXPECT_NE(r.error.find("flies mission 77 on this domain; refusing to start"), std::string::npos)
      << r.error;
}

// One that only waits (it has not started) does not stop this mission: both would refuse.
TEST(Controller, AnotherGroundStationOnlyWaitingLetsTheMissionFly) {
  gs::MissionRun run(world::default_params(world::Mission::kNavigate), 3, 21, 6);
  WithAnotherGroundStation fake(run.num_agents(), link::Outcome::kWaiting);
  gs::RunConfig config;
  std::atomic<bool> stop{false};
  const gs::RunResult r = gs::run_mission(run, fake, config, stop);
  EXPECT_EQ(r.error, "");
  EXPECT_EQ(run.step(), 6);
}

TEST(Controller, AnAcceptedReplaceIsAnsweredWithItsStepAndRevision) {
  gs::MissionRun run(world::default_params(world::Mission::kNavigate), 3, 15, 6);
  link::MissionInfo c;
  c.command = link::Command::kReplace;
  c.fixed = {{0.4, 0.4}, {-0.4, 0.4}, {0.0, -0.4}};
  Commanding fake(run.num_agents(), 2, c);
  gs::RunConfig config;
  std::atomic<bool> stop{false};
  gs::run_mission(run, fake, config, stop);
  ASSERT_EQ(run.replaces().size(), 1u);
  EXPECT_EQ(run.replaces()[0].step, 3);
  EXPECT_EQ(run.replaces()[0].revision, 1u);
  EXPECT_TRUE(fake.last_command_ok_);
  ASSERT_FALSE(fake.replies_.empty());
  EXPECT_EQ(fake.replies_.front(), "places replaced from step 3 (revision 1)");
}

TEST(Controller, AbortEndsTheMissionAndIsRecorded) {
  gs::MissionRun run(world::default_params(world::Mission::kNavigate), 3, 16, 10);
  link::MissionInfo c;
  c.command = link::Command::kAbort;
  Commanding fake(run.num_agents(), 4, c);
  gs::RunConfig config;
  std::atomic<bool> stop{false};
  const gs::RunResult r = gs::run_mission(run, fake, config, stop);
  EXPECT_EQ(r.outcome, link::Outcome::kAborted);
  EXPECT_EQ(run.aborted_at(), 4);
  EXPECT_EQ(fake.last_outcome_, link::Outcome::kAborted);
  EXPECT_EQ(fake.last_commands_handled_, 1u);
  EXPECT_EQ(fake.replies_.back(), "aborted at step 4");
}

// Commands name their mission: an abort for another mission id (stale, or blind) is
// refused with the reason and counted; the mission goes on.
TEST(Controller, ACommandForAnotherMissionIsRefusedAndCounted) {
  gs::MissionRun run(world::default_params(world::Mission::kNavigate), 3, 18, 8);
  link::MissionInfo c;
  c.command = link::Command::kAbort;
  Commanding fake(run.num_agents(), 3, c, 1);  // blind: for the next mission id
  gs::RunConfig config;
  std::atomic<bool> stop{false};
  const gs::RunResult r = gs::run_mission(run, fake, config, stop);
  EXPECT_NE(r.outcome, link::Outcome::kAborted);
  EXPECT_EQ(run.step(), 8);
  EXPECT_EQ(r.refused_commands, 1u);
  EXPECT_FALSE(fake.last_command_ok_);
  ASSERT_FALSE(fake.replies_.empty());
  EXPECT_EQ(fake.replies_.front(), "abort refused: it is for mission 19, this is mission 18");
}

// Lockstep rejoin: uav 1 is lost at step 2 (liveliness), comes back at step 5 (a new
// writer, then an active status of this mission), and from then on the loop waits for it
// again: every later step flies its action, not the failsafe zero.
TEST(Controller, ARestartedUavRejoinsAndIsAwaitedAgainInLockstep) {
  constexpr int kSteps = 12;
  gs::MissionRun run(world::default_params(world::Mission::kNavigate), 3, 21, kSteps);
  class Restarting : public FakeLink {
   public:
    using FakeLink::FakeLink;
    void poll(Clock::time_point, gs::Inbox& inbox) override {
      const bool down = step_ >= 2 && step_ < 5;
      if (step_ == 2 && !lost_sent_) {
        inbox.add_lost(1);
        lost_sent_ = true;
      }
      if (step_ == 5 && !back_sent_) {
        inbox.add_rejoined(1);
        back_sent_ = true;
      }
      for (int i = 0; i < n_; ++i) {
        if (i == 1 && down) continue;
        link::AgentStatusMsg* s = inbox.next_status();
        s->uav_id = i;
        s->mission_id = mission_id_;
        s->state = link::Lifecycle::kActive;
      }
      if (!pending_) return;
      for (int i = 0; i < n_; ++i) {
        if (i == 1 && (down || (step_ == 5 && !answered_once_))) continue;
        answer(inbox, i);
      }
      // At step 5 uav 1 answers only in the next poll (after its status came back), as a
      // real restarted process does once the re-sent states reach it.
      if (step_ == 5 && !answered_once_) {
        answered_once_ = true;
        return;
      }
      pending_ = false;
    }
    bool lost_sent_ = false, back_sent_ = false, answered_once_ = false;
  } fake(run.num_agents());
  gs::RunConfig config;
  // Lockstep waits for alive UAVs (a missing wait shows as zero u); the step in which uav 1
  // is lost waits this long for it, then flies it with the failsafe.
  config.action_timeout = 0.5;
  std::atomic<bool> stop{false};
  gs::run_mission(run, fake, config, stop);
  ASSERT_EQ(run.step(), kSteps);
  const gs::UavRecord& u = run.uavs()[1];
  EXPECT_TRUE(u.flags.alive);
  EXPECT_EQ(u.rejoins, 1);
  EXPECT_EQ(u.lost_at_step, 2);
  EXPECT_EQ(u.rejoined_at_step, 5);
  EXPECT_EQ(u.lost_steps, 3u);
  EXPECT_GE(u.back_flying_s, 0.0);
  for (const gs::TrajectoryRow& r : run.trajectory()) {
    if (r.uav != 1 || r.step == 0) continue;
    // Row `step` holds the action of step-1: lost for steps 2..4 (rows 3..5), flown after.
    const bool flown = r.step <= 2 || r.step >= 6;
    EXPECT_EQ(r.u.x, flown ? 0.5 : 0.0) << "step " << r.step;
  }
}

// A restart inside the old writer's lease (issue 21, item 13): the new process of uav 1
// answered step 3 while the old writer still lived, so the link held its status and action;
// at the old writer's loss it hands over, in one poll, the loss, the return, the held
// status and the held answer. Step 3 flies that answer: no failsafe step, one rejoin.
TEST(Controller, ARestartHeldDuringTheOldLeaseFliesTheStepInFlight) {
  constexpr int kSteps = 8;
  gs::MissionRun run(world::default_params(world::Mission::kNavigate), 3, 24, kSteps);
  class Promoting : public FakeLink {
   public:
    using FakeLink::FakeLink;
    void poll(Clock::time_point until, gs::Inbox& inbox) override {
      if (step_ != 3 || !pending_) return FakeLink::poll(until, inbox);
      if (++polls_at_3_ < 3) {  // the old process is dead: only uavs 0 and 2 answer
        if (polls_at_3_ == 1) {
          answer(inbox, 0);
          answer(inbox, 2);
        }
        return;
      }
      inbox.add_lost(1);
      inbox.add_rejoined(1);
      link::AgentStatusMsg* st = inbox.next_status();
      st->uav_id = 1;
      st->mission_id = mission_id_;
      st->state = link::Lifecycle::kActive;
      answer(inbox, 1);
      pending_ = false;
    }
    int polls_at_3_ = 0;
  } fake(run.num_agents());
  gs::RunConfig config;
  config.action_timeout = 5.0;  // a refused answer would stall the step this long
  std::atomic<bool> stop{false};
  testing::internal::CaptureStderr();
  const auto t0 = Clock::now();
  const gs::RunResult r = gs::run_mission(run, fake, config, stop);
  testing::internal::GetCapturedStderr();
  EXPECT_LT(Clock::now() - t0, std::chrono::seconds(2)) << "a step waited for its timeout";
  ASSERT_EQ(run.step(), kSteps);
  const gs::UavRecord& u = run.uavs()[1];
  EXPECT_TRUE(u.flags.alive);
  EXPECT_EQ(u.rejoins, 1);
  EXPECT_EQ(u.flags.failsafe_steps, 0u);
  EXPECT_EQ(run.total_missed(), 0u);
  for (const gs::TrajectoryRow& row : run.trajectory()) {
    if (row.uav == 1 && row.step > 0) {
      EXPECT_EQ(row.u.x, 0.5) << "step " << row.step;
    }
  }
  EXPECT_TRUE(r.error.empty()) << r.error;
}

// Two live participants claiming one UAV before the start (the link reports the conflict,
// sender_book.hpp): the ground station refuses to start, naming the UAV and both
// participants, in lockstep and in realtime; no step is flown.
TEST(Controller, AConflictBeforeTheStartRefusesToStartNamingBoth) {
  for (const gs::Mode mode : {gs::Mode::kLockstep, gs::Mode::kRealtime}) {
    gs::MissionRun run(world::default_params(world::Mission::kNavigate), 3, 25, 6);
    class Conflicting : public FakeLink {
     public:
      using FakeLink::FakeLink;
      void poll(Clock::time_point until, gs::Inbox& inbox) override {
        FakeLink::poll(until, inbox);
        if (++polls_ == 1) {  // with the first statuses, as discovery brings both
          gs::Conflict c;
          c.uav = 0;
          c.bound.guid[0] = 0x01;
          c.claimant.guid[0] = 0xf0;
          c.claimant.guid[11] = 0x0d;
          inbox.add_conflict(c);
        }
      }
      int polls_ = 0;
    } fake(run.num_agents());
    gs::RunConfig config;
    config.mode = mode;
    std::atomic<bool> stop{false};
    const gs::RunResult r = gs::run_mission(run, fake, config, stop);
    EXPECT_NE(r.error.find("uav 0 is claimed by two live participants: "
                           "010000000000000000000000 (heard first) and "
                           "f000000000000000000000" "0d"),
              std::string::npos)
        << gs::to_string(mode) << ": " << r.error;
    EXPECT_NE(r.error.find("refusing to start"), std::string::npos) << r.error;
    EXPECT_EQ(fake.state_batches_, 0) << gs::to_string(mode) << ": a step was flown";
    EXPECT_EQ(run.step(), 0);
  }
}

// A claim not settled yet holds the start back (the link says a claim is pending).
TEST(Controller, APendingClaimHoldsTheStartBack) {
  gs::MissionRun run(world::default_params(world::Mission::kNavigate), 3, 26, 4);
  class Claimed : public FakeLink {
   public:
    using FakeLink::FakeLink;
    void poll(Clock::time_point until, gs::Inbox& inbox) override {
      FakeLink::poll(until, inbox);
      if (first_ == Clock::time_point{}) first_ = Clock::now();
      if (Clock::now() - first_ < std::chrono::milliseconds(300)) inbox.claims_pending = 1;
      if (state_batches_ == 0) last_unstarted_ = Clock::now();
    }
    Clock::time_point first_{}, last_unstarted_{};
  } fake(run.num_agents());
  gs::RunConfig config;
  std::atomic<bool> stop{false};
  const gs::RunResult r = gs::run_mission(run, fake, config, stop);
  EXPECT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(run.step(), 4);
  EXPECT_GE(fake.last_unstarted_ - fake.first_, std::chrono::milliseconds(300));
}

// A liveliness lapse in lockstep (a lossy or cut link): uav 1 is reported lost while step 3
// is awaited, and its answer to step 3 comes a few polls later. The step waits for it (it
// was alive when the step started), applies its action, and it is alive again: the
// trajectory is the one without the lapse.
TEST(Controller, ALivelinessLapseInLockstepChangesNoStep) {
  constexpr int kSteps = 8;
  gs::MissionRun run(world::default_params(world::Mission::kNavigate), 3, 23, kSteps);
  class Lapsing : public FakeLink {
   public:
    using FakeLink::FakeLink;
    void poll(Clock::time_point until, gs::Inbox& inbox) override {
      if (step_ == 3 && pending_ && polls_ < 3) {
        if (polls_ == 0) inbox.add_lost(1);
        ++polls_;
        for (int i = 0; i < n_; i += 2) answer(inbox, i);  // uavs 0 and 2 at once, 1 later
        return;
      }
      FakeLink::poll(until, inbox);
    }
    int polls_ = 0;
  } fake(run.num_agents());
  gs::RunConfig config;
  config.action_timeout = 5.0;  // a wait that ends by the timeout would take seconds
  std::atomic<bool> stop{false};
  const auto t0 = Clock::now();
  gs::run_mission(run, fake, config, stop);
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - t0).count(), 2.0);
  ASSERT_EQ(run.step(), kSteps);
  const gs::UavRecord& u = run.uavs()[1];
  EXPECT_TRUE(u.flags.alive);
  EXPECT_EQ(u.rejoins, 1);
  EXPECT_EQ(u.lost_at_step, 3);
  EXPECT_EQ(u.lost_steps, 0u);
  EXPECT_EQ(u.flags.failsafe_steps, 0u);
  for (const gs::TrajectoryRow& r : run.trajectory()) {
    if (r.step == 0) continue;
    EXPECT_EQ(r.u.x, 0.5) << "uav " << r.uav << " step " << r.step;
  }
}

TEST(Controller, SaysWhichUavsItWaitsFor) {
  gs::MissionRun run(world::default_params(world::Mission::kNavigate), 3, 17, 5);
  class Silent : public FakeLink {
   public:
    using FakeLink::FakeLink;
    void poll(Clock::time_point until, gs::Inbox&) override { std::this_thread::sleep_until(until); }
  } fake(run.num_agents());
  gs::RunConfig config;
  config.ready_timeout = 3.3;  // one note (every 3 s), then the error
  std::atomic<bool> stop{false};
  std::vector<int> missing;
  int notes = 0;
  gs::Hooks hooks;
  hooks.waiting = [&](const std::vector<int>& m, double waited) {
    missing = m;
    ++notes;
    EXPECT_GE(waited, 2.9);
  };
  const gs::RunResult r = gs::run_mission(run, fake, config, stop, hooks);
  EXPECT_EQ(notes, 1);
  EXPECT_EQ(missing, (std::vector<int>{0, 1, 2}));
  EXPECT_NE(r.error.find("UAVs not ready"), std::string::npos) << r.error;
}

TEST(Controller, LockstepFliesEveryStepWithoutAllocating) {
  constexpr int kSteps = 20;
  gs::MissionRun run(world::default_params(world::Mission::kNavigate), 3, 11, kSteps);
  FakeLink fake(run.num_agents());
  gs::RunConfig config;
  config.mode = gs::Mode::kLockstep;
  config.ready_timeout = 2.0;
  std::atomic<bool> stop{false};
  const gs::RunResult r = gs::run_mission(run, fake, config, stop);
  EXPECT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(run.step(), kSteps);
  EXPECT_EQ(fake.state_batches_, kSteps);  // one sample per step
  EXPECT_EQ(fake.incomplete_samples_, 0);
  EXPECT_EQ(fake.last_status_step_, kSteps);
  EXPECT_EQ(r.step_us.size(), static_cast<std::size_t>(kSteps));
  EXPECT_EQ(run.total_missed(), 0u);
  for (const gs::UavRecord& u : run.uavs()) EXPECT_EQ(u.flags.failsafe_steps, 0u);
  EXPECT_EQ(run.trajectory().back().u.x, 0.5);
  EXPECT_EQ(fake.allocations_, 0u) << "the execution phase allocated";
}

TEST(Controller, ReplaceTakesEffectAtTheNextStepBoundary) {
  constexpr int kSteps = 6;
  gs::MissionRun run(world::default_params(world::Mission::kNavigate), 3, 13, kSteps);
  // An operator replace arrives while step 2's actions are awaited.
  link::MissionInfo c;
  c.command = link::Command::kReplace;
  c.fixed = {{0.4, 0.4}, {-0.4, 0.4}, {0.0, -0.4}};
  Commanding fake(run.num_agents(), 2, c);
  gs::RunConfig config;
  std::atomic<bool> stop{false};
  gs::run_mission(run, fake, config, stop);
  EXPECT_EQ(run.revision(), 1u);
  EXPECT_EQ(fake.replaced_before_step_, 3);
  ASSERT_EQ(fake.state_revisions_.size(), static_cast<std::size_t>(kSteps));
  for (int k = 0; k < kSteps; ++k) {
    EXPECT_EQ(fake.state_revisions_[k], k <= 2 ? 0u : 1u) << "step " << k;
  }
  EXPECT_EQ(run.state().fixed[0].x, 0.4);
  for (const gs::UavRecord& u : run.uavs()) EXPECT_EQ(u.flags.rejected_actions, 0u);
}

TEST(Controller, RealtimeCountsMissesOfASilentUav) {
  constexpr int kSteps = 5;
  gs::MissionRun run(world::default_params(world::Mission::kNavigate), 3, 12, kSteps);
  // Answers for 2 of the 3 UAVs only: the third is always late.
  class Partial : public FakeLink {
   public:
    using FakeLink::FakeLink;
    void poll(Clock::time_point until, gs::Inbox& inbox) override {
      FakeLink::poll(until, inbox);
      if (!inbox.actions.empty() && inbox.actions.back().uav_id == 2) inbox.actions.pop_back();
    }
  } fake(run.num_agents());
  gs::RunConfig config;
  config.mode = gs::Mode::kRealtime;
  // 50 ms a step: a loaded test machine can hold the loop's thread for several ms, which
  // at 200 Hz made the answering UAVs miss deadlines too.
  config.rate_hz = 20.0;
  std::atomic<bool> stop{false};
  const gs::RunResult r = gs::run_mission(run, fake, config, stop);
  EXPECT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(run.step(), kSteps);
  EXPECT_EQ(run.uavs()[2].flags.missed_deadlines, static_cast<std::uint32_t>(kSteps));
  EXPECT_EQ(run.uavs()[0].flags.missed_deadlines, 0u);
  EXPECT_EQ(run.total_missed(), static_cast<std::uint32_t>(kSteps));
  // The per-step record (steps.csv): every step has its start, 1 UAV missed, and no step
  // time (not every action came in).
  ASSERT_EQ(r.start_us.size(), static_cast<std::size_t>(kSteps));
  ASSERT_EQ(r.missed.size(), static_cast<std::size_t>(kSteps));
  for (int k = 0; k < kSteps; ++k) {
    EXPECT_EQ(r.missed[k], 1u) << "step " << k;
    if (k > 0) {
      EXPECT_GT(r.start_us[k], r.start_us[k - 1]) << "step " << k;
    }
  }
  EXPECT_GT(r.start_us[kSteps - 1], 0.04e6 * (kSteps - 1)) << "steps 50 ms apart";
  const std::string csv = gs::steps_csv(r);
  EXPECT_EQ(csv.rfind("step,start_us,publish_us,step_us,missed,polls,gs_overrun\n0,", 0), 0u)
      << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), kSteps + 1) << csv;
  EXPECT_NE(csv.find(",,1,"), std::string::npos) << "empty step_us, 1 missed: " << csv;
}

// Every answer in time: steps.csv has each step's time and no miss.
TEST(Controller, StepsCsvHasTheTimeOfEveryAnsweredStep) {
  constexpr int kSteps = 4;
  gs::MissionRun run(world::default_params(world::Mission::kNavigate), 3, 13, kSteps);
  FakeLink fake(run.num_agents());
  gs::RunConfig config;
  config.mode = gs::Mode::kRealtime;
  config.rate_hz = 20.0;
  std::atomic<bool> stop{false};
  const gs::RunResult r = gs::run_mission(run, fake, config, stop);
  ASSERT_EQ(r.missed.size(), static_cast<std::size_t>(kSteps));
  for (std::uint32_t m : r.missed) EXPECT_EQ(m, 0u);
  const std::string csv = gs::steps_csv(r);
  EXPECT_EQ(csv.find(",,"), std::string::npos) << "a step without its time: " << csv;
  EXPECT_NE(csv.find("\n3,"), std::string::npos) << csv;
}

// --out is checked before the flight (issue 21): a path that cannot be a directory is an
// error naming it; a writable one is created and left without the probe file.
TEST(Outputs, AnOutDirThatCannotBeWrittenIsRefusedNamingIt) {
  namespace fs = std::filesystem;
  const fs::path tmp = fs::path(testing::TempDir()) / ("gs_out_" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  const fs::path file = tmp / "a_file";
  { std::FILE* f = std::fopen(file.c_str(), "w"); ASSERT_NE(f, nullptr); std::fclose(f); }
  const std::string bad = (file / "out").string();
  try {
    gs::prepare_out_dir(bad);
    ADD_FAILURE() << "no error for " << bad;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  EXPECT_THROW(gs::prepare_out_dir(file.string()), std::runtime_error);  // a file, not a dir
  const fs::path good = tmp / "new" / "out";
  EXPECT_NO_THROW(gs::prepare_out_dir(good.string()));
  EXPECT_TRUE(fs::is_directory(good));
  EXPECT_TRUE(fs::is_empty(good)) << "the probe file was left behind";
  fs::remove_all(tmp);
}

// Realtime: the ground station itself stalls for four periods (a slow hook after step 3).
// That is its overrun, counted apart, and the schedule starts again from the next step:
// the UAVs, which answer every step at once, miss no deadline (issue 21: the deadlines
// stayed in the past and the next steps flew every UAV with its failsafe action).
TEST(Controller, AGroundStationStallIsItsOverrunAndTheScheduleResyncs) {
  constexpr int kSteps = 10;
  gs::MissionRun run(world::default_params(world::Mission::kNavigate), 3, 23, kSteps);
  FakeLink fake(run.num_agents());
  gs::RunConfig config;
  config.mode = gs::Mode::kRealtime;
  config.rate_hz = 20.0;  // 50 ms a step
  gs::Hooks hooks;
  hooks.progress = [](const gs::MissionRun& r) {
    if (r.step() == 4) std::this_thread::sleep_for(std::chrono::milliseconds(200));
  };
  std::atomic<bool> stop{false};
  const gs::RunResult r = gs::run_mission(run, fake, config, stop, hooks);
  EXPECT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(run.step(), kSteps);
  EXPECT_EQ(run.total_missed(), 0u) << "the ground station's stall was counted as UAV misses";
  for (const gs::UavRecord& u : run.uavs()) {
    EXPECT_EQ(u.flags.failsafe_steps, 0u) << "uav " << u.flags.uav_id;
  }
  ASSERT_EQ(r.gs_overrun.size(), static_cast<std::size_t>(kSteps));
  EXPECT_EQ(r.gs_overrun[4], 1u) << "the step after the stall is the overrun";
  EXPECT_GE(r.gs_overruns, 1u);
  EXPECT_LE(r.gs_overruns, 3u) << "the schedule did not re-sync";
  const std::string csv = gs::steps_csv(r);
  EXPECT_NE(csv.find("\n4,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",1\n5,"), std::string::npos) << "step 4's gs_overrun: " << csv;
}

// A flood: every poll brings// A flood: every poll brings// A flood: every poll brings far more actions (from an id no mission has) than the inbox
// holds. The loop's work and memory per poll stay bounded, the excess is counted, every
// rejection is counted, and the log says so a few times, not once per action.
TEST(Controller, FloodIsBoundedCountedAndLoggedAtALimitedRate) {
  constexpr int kSteps = 10;
  constexpr int kFlood = 5000;
  gs::MissionRun run(world::default_params(world::Mission::kNavigate), 3, 14, kSteps);
  class Flooding : public FakeLink {
   public:
    using FakeLink::FakeLink;
    void poll(Clock::time_point until, gs::Inbox& inbox) override {
      if (capacity_ == 0) capacity_ = inbox.actions.capacity();
      FakeLink::poll(until, inbox);  // the real UAVs' answers first
      for (int k = 0; k < kFlood; ++k) {
        ++offered_;
        link::ActionMsg* a = inbox.add_action(99);
        if (!a) continue;  // full: dropped and counted by the inbox
        a->uav_id = 99;
        a->mission_id = mission_id_;
        a->step = step_;
      }
      max_size_ = std::max(max_size_, inbox.actions.size());
      max_capacity_ = std::max(max_capacity_, inbox.actions.capacity());
    }
    std::size_t capacity_ = 0, max_size_ = 0, max_capacity_ = 0;
    std::uint64_t offered_ = 0;
  } fake(run.num_agents());
  gs::RunConfig config;
  std::atomic<bool> stop{false};
  testing::internal::CaptureStderr();
  const gs::RunResult r = gs::run_mission(run, fake, config, stop);
  const std::string log = testing::internal::GetCapturedStderr();
  EXPECT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(run.step(), kSteps);
  ASSERT_GT(fake.capacity_, 0u);
  EXPECT_LE(fake.max_size_, fake.capacity_) << "the inbox grew past its reserved room";
  EXPECT_EQ(fake.max_capacity_, fake.capacity_) << "the inbox reallocated";
  // The real UAVs' actions got in and were flown.
  EXPECT_EQ(run.total_missed(), 0u);
  for (const gs::UavRecord& u : run.uavs()) EXPECT_EQ(u.flags.rejected_actions, 0u);
  // Every flood action is either rejected (unknown uav, counted) or dropped (no room).
  EXPECT_GT(run.rejected_unknown(), 0u);
  EXPECT_GT(r.dropped, 0u);
  EXPECT_EQ(r.rejected, run.rejected_unknown());
  EXPECT_EQ(run.rejected_unknown() + r.dropped, fake.offered_);
  std::size_t lines = 0;
  for (std::size_t at = log.find("rejected action"); at != std::string::npos;
       at = log.find("rejected action", at + 1)) {
    ++lines;
  }
  EXPECT_GE(lines, 1u);
  EXPECT_LE(lines, 10u) << "one log line per rejected action";
  EXPECT_EQ(fake.allocations_, 0u) << "the flooded execution phase allocated";
}

// A flood for 125 unknown uav ids (8 actions each) handed over before the real answers
// in every poll (DDS gives no order between writers): each UAV of the mission has its own
// room in the inbox, so every step flies the three real actions, never the failsafe after
// the timeout (issue 21: 1 of 5 lockstep runs lost a whole step's answers).
TEST(Controller, AFloodForUnknownIdsNeverPushesAKnownUavsAnswerOut) {
  constexpr int kSteps = 6;
  gs::MissionRun run(world::default_params(world::Mission::kNavigate), 3, 22, kSteps);
  class FloodFirst : public FakeLink {
   public:
    using FakeLink::FakeLink;
    void poll(Clock::time_point until, gs::Inbox& inbox) override {
      for (int id = 3; id < 128; ++id) {
        for (int k = 0; k < 8; ++k) {
          link::ActionMsg* a = inbox.add_action(id);
          if (!a) continue;  // no room for it: dropped and counted
          a->uav_id = id;
          a->mission_id = mission_id_;
          a->step = step_;
        }
      }
      FakeLink::poll(until, inbox);
    }
  } fake(run.num_agents());
  gs::RunConfig config;
  config.action_timeout = 0.3;  // a lost answer shows as a failsafe step, quickly
  std::atomic<bool> stop{false};
  testing::internal::CaptureStderr();
  const gs::RunResult r = gs::run_mission(run, fake, config, stop);
  testing::internal::GetCapturedStderr();
  EXPECT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(run.step(), kSteps);
  EXPECT_EQ(run.total_missed(), 0u);
  for (const gs::UavRecord& u : run.uavs()) {
    EXPECT_EQ(u.flags.failsafe_steps, 0u) << "uav " << u.flags.uav_id;
  }
  EXPECT_GT(r.dropped, 0u) << "the flood found room for all of it";
}

}  // namespace

namespace {

// The counter itself: a zero above means nothing was allocated, not that nothing counts.
TEST(AllocCounter, CountsAHeapAllocation) {
  swarm::test::start_counting_allocations();
  int* volatile p = new int(3);
  const std::size_t n = swarm::test::stop_counting_allocations();
  delete p;
  EXPECT_EQ(n, 1u);
}

}  // namespace
