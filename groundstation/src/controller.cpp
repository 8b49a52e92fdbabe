#include "swarm/groundstation/controller.hpp"

#include "swarm/link/validate.hpp"

#include <sys/resource.h>

#include <cstdio>
#include <thread>

namespace swarm::groundstation {

namespace {

using Clock = std::chrono::steady_clock;

std::uint64_t since_ns(Clock::time_point t0) {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - t0).count());
}

double cpu_seconds(int who) {
  rusage u{};
  getrusage(who, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double us_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
}

Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

// Lockstep: re-send the states of a step when its actions are this late, in case a UAV's
// reader matched after the first send (the state topic is volatile).
constexpr std::chrono::milliseconds kResendAfter{250};

// Before the start, decisions (start, or refuse on a UAV's error) wait until no binding was
// made and no claim raised for this long: two participants claiming one UAV are heard a few
// ms apart after discovery, and whichever came first must not decide alone (issue 21).
constexpr std::chrono::milliseconds kSettle{500};

std::string conflict_text(const Conflict& c) {
  return "uav " + std::to_string(c.uav) + " is claimed by two live participants: " +
         c.bound.participant_hex() + " (heard first) and " + c.claimant.participant_hex() +
         " (GUID prefixes as the ground station sees them)";
}

// While the UAVs are awaited, say so (Hooks::waiting) this often.
constexpr std::chrono::seconds kWaitingNoteEvery{3};

bool ready_state(const UavRecord& u, std::uint32_t mission_id) {
  if (!u.seen) return false;
  const link::AgentStatusMsg& s = u.last_status;
  // Active on this mission: it has the mission and will take the states of step 0.
  return s.state == link::Lifecycle::kActive && s.mission_id == mission_id;
}

class Loop {
 public:
  // Configure: every buffer the loop touches is allocated here, so go()'s steps do not
  // allocate (STYLE.md habit 3). Operator commands are the exception (see handle_inbox).
  Loop(MissionRun& run, GsLink& link, const RunConfig& config, const std::atomic<bool>& stop)
      : run_(run), link_(link), config_(config), stop_(stop) {
    const int n = run_.num_agents();
    inbox_.reserve(n);
    states_.uavs.reserve(n);
    run_.fill_states(0, states_);
    status_.uavs.reserve(n);
    status_.last_command_reply.reserve(200);
    run_.fill_status(link::Outcome::kWaiting, 0, status_);
    pending_fixed_.reserve(run_.state().fixed.size());
    returned_at_.assign(static_cast<std::size_t>(n), Clock::time_point{});
    conflicts_.reserve(8);
    awaiting_flight_.assign(static_cast<std::size_t>(n), 0);
  }

  RunResult go(const Hooks& hooks) {
    RunResult result = fly(hooks);
    result.dropped = inbox_.dropped;
    result.rejected = rejected_log_.total();
    result.refused_commands = run_.refused_commands();
    result.conflicts = conflicts_;
    return result;
  }

 private:
  RunResult fly(const Hooks& hooks) {
    RunResult result;
    hooks_ = &hooks;
    t0_ = Clock::now();
    // In realtime a UAV waits at most half a period for the other states of a step.
    state_timeout_ = config_.mode == Mode::kLockstep ? config_.action_timeout
                                                     : 0.5 / config_.rate_hz;
    mission_ = run_.mission_info(link::Command::kStart, state_timeout_);
    link_.publish_mission(mission_);
    publish_status(link::Outcome::kWaiting);
    if (!wait_ready(result, hooks)) {
      result.outcome = aborted_ ? link::Outcome::kAborted : link::Outcome::kFailed;
      publish_status(result.outcome);
      return result;
    }
    started_ = true;
    result.ready_s = std::chrono::duration<double>(Clock::now() - t0_).count();
    std::fprintf(stderr, "swarm-groundstation: every UAV ready after %.2f s; flying\n",
                 result.ready_s);
    result.step_us.reserve(run_.steps());
    RunResult::Phases& ph = result.phases;
    for (auto* v : {&ph.publish_us, &ph.advance_us, &ph.status_us, &ph.hooks_us, &ph.polls,
                    &result.start_us}) {
      v->reserve(run_.steps());
    }
    result.missed.reserve(run_.steps());
    result.gs_overrun.reserve(run_.steps());
    const Clock::time_point flight_start = Clock::now();
    // For lining steps.csv up with system traces (perf, bench/scripts/damon_bursts.py):
    // steady_clock is CLOCK_MONOTONIC in libstdc++.
    result.flight_start_monotonic_s =
        std::chrono::duration<double>(flight_start.time_since_epoch()).count();
    const double cpu0 = cpu_seconds(RUSAGE_SELF);
    const double loop_cpu0 = cpu_seconds(RUSAGE_THREAD);
    const Clock::duration period = seconds(1.0 / config_.rate_hz);
    Clock::time_point tick = Clock::now();
    bool aborted = false;
    while (!run_.finished() && !aborted) {
      if (hooks.replan && !replace_pending_ && hooks.replan(run_, pending_fixed_)) {
        replace_pending_ = true;
        replan_pending_ = true;
      }
      apply_replace();
      bool overrun = false;
      if (config_.mode == Mode::kRealtime) {
        // `tick` is this step's scheduled start (the last step's deadline). Late by more
        // than half a period, the ground station itself stalled (descheduled, a slow hook):
        // counted as its overrun, and the schedule starts again from now. Without this the
        // deadlines stayed in the past and the next steps flew every UAV with the failsafe
        // action, counted as the UAVs' misses (issue 21).
        const Clock::time_point now = Clock::now();
        if (now - tick > period / 2) {
          overrun = true;
          ++result.gs_overruns;
          tick = now;
        }
      }
      const Clock::time_point built = Clock::now();
      run_.fill_states(since_ns(t0_), states_);
      link_.expect_actions(run_.alive_count());
      const Clock::time_point sent = Clock::now();
      link_.publish_states(states_);
      ph.publish_us.push_back(us_since(built));
      int polls = 0;
      Clock::time_point deadline;
      if (config_.mode == Mode::kLockstep) {
        deadline = sent + seconds(config_.action_timeout);
      } else {
        tick += period;
        deadline = tick;
      }
      Clock::time_point resend = sent + kResendAfter;
      bool all_in = false;
      double step_us = -1.0;
      while (!stop_) {
        if (run_.all_answered()) {
          if (!all_in) {
            step_us = std::chrono::duration<double, std::micro>(Clock::now() - sent).count();
            all_in = true;
          }
          if (config_.mode == Mode::kLockstep) break;
        }
        const Clock::time_point now = Clock::now();
        if (now >= deadline) break;
        if (config_.mode == Mode::kLockstep && now >= resend) {
          link_.publish_states(states_);
          resend = now + kResendAfter;
        }
        inbox_.clear();
        link_.poll(std::min(deadline, config_.mode == Mode::kLockstep ? resend : deadline),
                   inbox_);
        ++polls;
        aborted = handle_inbox();
        if (aborted) break;
      }
      if (stop_) {
        std::fprintf(stderr, "swarm-groundstation: interrupted at step %d\n", run_.step());
        aborted = true;
      }
      if (aborted) break;
      result.step_us.push_back(all_in ? step_us : -1.0);
      run_.note_step_us(all_in ? step_us : -1.0);
      ph.polls.push_back(polls);
      result.start_us.push_back(
          std::chrono::duration<double, std::micro>(sent - flight_start).count());
      result.gs_overrun.push_back(overrun ? 1 : 0);
      const std::uint32_t missed_before = run_.total_missed();
      Clock::time_point t = Clock::now();
      run_.advance();
      result.missed.push_back(run_.total_missed() - missed_before);
      if (run_.take_reassignment()) publish_groups();
      ph.advance_us.push_back(us_since(t));
      t = Clock::now();
      publish_status(link::Outcome::kRunning);
      ph.status_us.push_back(us_since(t));
      t = Clock::now();
      if (hooks.progress) hooks.progress(run_);
      ph.hooks_us.push_back(us_since(t));
    }
    result.flight_s = std::chrono::duration<double>(Clock::now() - flight_start).count();
    result.flight_cpu_s = cpu_seconds(RUSAGE_SELF) - cpu0;
    result.loop_cpu_s = cpu_seconds(RUSAGE_THREAD) - loop_cpu0;
    if (aborted) {
      run_.mark_aborted();
      mission_.command = link::Command::kAbort;
      link_.publish_mission(mission_);
      result.outcome = link::Outcome::kAborted;
    } else {
      // Succeeded only when the goal is met within the mission's collision limits.
      result.outcome = run_.succeeded() ? link::Outcome::kSucceeded : link::Outcome::kFailed;
    }
    publish_status(result.outcome);
    return result;
  }

  // A replace takes effect at a step boundary: the states of the next step carry the new
  // revision, and the world step that follows uses its places (the step in flight keeps
  // the places its observations were built with).
  void apply_replace() {
    if (!replace_pending_) return;
    replace_pending_ = false;
    const bool replan = replan_pending_;
    replan_pending_ = false;
    try {
      run_.replace_fixed(pending_fixed_);
    } catch (const std::exception& e) {
      // Checked on receipt; the mission cannot change its count, so this is a bug guard.
      if (!replan) {
        run_.answer_command(false, e.what());
        run_.note_refused_replace(e.what());
      }
      std::fprintf(stderr, "swarm-groundstation: replace refused: %s\n", e.what());
      return;
    }
    mission_.command = link::Command::kReplace;
    mission_.revision = run_.revision();
    mission_.fixed = run_.state().fixed;  // same count: no allocation
    set_groups(mission_);
    link_.publish_mission(mission_);
    if (replan) {
      std::fprintf(stderr, "swarm-groundstation: re-planned for the UAVs still flying: places "
                           "from step %d (revision %u)\n", run_.step(), run_.revision());
      return;
    }
    char reply[96];
    std::snprintf(reply, sizeof reply, "places replaced from step %d (revision %u)", run_.step(),
                  run_.revision());
    run_.answer_command(true, reply);
    std::fprintf(stderr, "swarm-groundstation: %s\n", reply);
  }

  // Groups (world/groups.hpp): the targets of the current groups into `m`'s assignments.
  void set_groups(link::MissionInfo& m) const {
    const world::Groups& g = run_.groups();
    if (g.size == 0) return;
    const bool navigate = world::navigate_groups(run_.params());  // target: the matched landmark
    for (int i = 0; i < run_.params().num_uavs; ++i) {
      m.uavs[static_cast<std::size_t>(i)].target =
          navigate ? g.landmark_of[static_cast<std::size_t>(i)] : world::target_of_pursuer(g, i);
    }
  }

  // A strike moved a group to another target: the next step's states carry the new
  // revision, and every UAV observes its group's new target from that step on.
  void publish_groups() {
    mission_.command = link::Command::kReplace;
    mission_.revision = run_.revision();
    set_groups(mission_);
    link_.publish_mission(mission_);
    const ReassignRecord& r = run_.reassignments().back();
    std::string targets;
    for (std::size_t g = 0; g < r.target_of.size(); ++g) {
      targets += (g ? ", " : "") + std::to_string(g) + "->" + std::to_string(r.target_of[g]);
    }
    std::fprintf(stderr, "swarm-groundstation: target struck at step %d; groups reassigned (group->target %s), revision %u\n",
                 r.step, targets.c_str(), r.revision);
  }

  void publish_status(link::Outcome outcome) {
    run_.fill_status(outcome, since_ns(t0_), status_);
    link_.publish_status(status_);
  }

  bool wait_ready(RunResult& result, const Hooks& hooks) {
    const Clock::time_point start = Clock::now();
    const Clock::time_point until = start + seconds(config_.ready_timeout);
    Clock::time_point next_note = start + kWaitingNoteEvery;
    while (!stop_ && !aborted_) {
      if (hooks.health) {
        result.error = hooks.health();
        if (!result.error.empty()) return false;
      }
      if (!start_conflict_.empty()) {
        // In every mode: without DDS Security nothing tells the UAV from the other one.
        result.error = start_conflict_ +
                       "; refusing to start: without DDS Security the ground station cannot "
                       "tell which one is the UAV (docs/security.md); stop the other process";
        return false;
      }
      if (!other_mission_.empty()) {
        // Its UAVs answer its mission: waiting for them here only ends in a timeout.
        result.error = other_mission_ +
                       "; refusing to start a second mission on this domain: "
                       "stop the other ground station, or use another --domain";
        return false;
      }
      const bool settled =
          claims_pending_ == 0 && Clock::now() - last_binding_change_ >= kSettle;
      int ready = 0;
      for (const UavRecord& u : run_.uavs()) {
        if (!settled) break;
        if (u.seen && !u.required_checksum.empty() &&
            u.last_status.model_checksum != u.required_checksum &&
            u.last_status.state != link::Lifecycle::kConfiguring) {
          result.error = "uav " + std::to_string(u.flags.uav_id) + " flies model " +
                         u.last_status.model_checksum + ", the mission requires " +
                         u.required_checksum + " (deploy it with swarm-ctl deploy)";
          return false;
        }
        // An error about this mission, or a UAV that cannot fly at all (mission id 0): an
        // error about another mission (one it refused, maybe forged) does not stop this one.
        if (u.seen && u.last_status.state == link::Lifecycle::kError &&
            (u.last_status.mission_id == run_.mission_id() || u.last_status.mission_id == 0)) {
          result.error = "uav " + std::to_string(u.flags.uav_id) +
                         " cannot fly: " + u.last_status.detail;
          return false;
        }
        ready += !u.scripted && ready_state(u, run_.mission_id()) ? 1 : 0;
      }
      if (settled && ready == run_.flown_count() && link_.matched_uavs() >= run_.flown_count()) {
        return true;
      }
      const Clock::time_point now = Clock::now();
      if (now >= until) break;
      if (now >= next_note && hooks.waiting) {
        next_note = now + kWaitingNoteEvery;
        std::vector<int> missing;
        for (const UavRecord& u : run_.uavs()) {
          if (!u.scripted && !ready_state(u, run_.mission_id())) missing.push_back(u.flags.uav_id);
        }
        hooks.waiting(missing, std::chrono::duration<double>(now - start).count());
      }
      inbox_.clear();
      link_.poll(std::min(until, Clock::now() + std::chrono::milliseconds(100)), inbox_);
      if (handle_inbox()) aborted_ = true;
    }
    if (aborted_) return false;
    std::string missing;
    for (const UavRecord& u : run_.uavs()) {
      if (u.scripted || ready_state(u, run_.mission_id())) continue;
      missing += (missing.empty() ? "" : ", ") + std::to_string(u.flags.uav_id) + " (" +
                 (u.seen ? link::to_string(u.last_status.state) : "never seen") + ")";
    }
    char waited_buf[32];
    std::snprintf(waited_buf, sizeof waited_buf, "%g", config_.ready_timeout);
    const std::string waited = waited_buf;
    if (stop_) {
      result.error = "stopped while waiting for the UAVs";
    } else if (missing.empty()) {
      result.error = "UAVs ready but not matched on the state/action topics after " +
                     waited + " s";
    } else {
      result.error = "UAVs not ready after " + waited +
                     " s: " + missing;
    }
    return false;
  }

  // Returns true when the mission must end now (operator abort).
  bool handle_inbox() {
    if (inbox_.bindings_changed) last_binding_change_ = Clock::now();
    claims_pending_ = inbox_.claims_pending;
    if (inbox_.other_ground_station && other_mission_.empty() &&
        inbox_.other_mission_id != run_.mission_id()) {
      char what[200];
      std::snprintf(what, sizeof what,
                    "another ground station (participant %s) %s mission %u on this domain",
                    inbox_.other_writer.participant_hex().c_str(),
                    inbox_.other_outcome == link::Outcome::kRunning   ? "flies"
                    : inbox_.other_outcome == link::Outcome::kWaiting ? "waits to fly"
                                                                      : "has ended",
                    inbox_.other_mission_id);
      if (!started_ && inbox_.other_outcome == link::Outcome::kRunning) {
        other_mission_ = what;  // wait_ready refuses to start
      } else if (!other_noted_) {
        // Flying already, or the other one is not flying: said once, this mission goes on.
        other_noted_ = true;
        std::fprintf(stderr, "swarm-groundstation: warning: %s\n", what);
      }
    }
    for (const Conflict& c : inbox_.conflicts) {
      if (!started_) {
        if (start_conflict_.empty()) start_conflict_ = conflict_text(c);
        continue;
      }
      // Flying: the UAV stays with the writer bound first; rare, so its text may allocate.
      std::fprintf(stderr, "swarm-groundstation: conflict at step %d: %s; uav %d stays with "
                           "the first, the other's samples are refused\n",
                   run_.step(), conflict_text(c).c_str(), c.uav);
      if (conflicts_.size() < conflicts_.capacity()) conflicts_.push_back(c);
    }
    // Losses first, then returns, then statuses (which may complete a return): a status
    // taken after its writer's loss was noted never counts as a rejoin by itself.
    for (int uav : inbox_.lost) {
      if (uav >= 0 && uav < run_.num_agents() && run_.alive(uav)) {
        run_.mark_lost(uav);
        std::fprintf(stderr,
                     "swarm-groundstation: uav %d lost (liveliness) at step %d; this step "
                     "still waits for it, later ones fly it with the failsafe action until it "
                     "is back\n",
                     uav, run_.step());
      }
    }
    for (int uav : inbox_.rejoined) {
      if (uav < 0 || uav >= run_.num_agents() || run_.alive(uav)) continue;
      run_.note_return(uav);
      returned_at_[static_cast<std::size_t>(uav)] = Clock::now();
      std::fprintf(stderr, "swarm-groundstation: uav %d is back (lost at step %d); waiting for "
                           "it to fly mission %u again\n",
                   uav, run_.uavs()[static_cast<std::size_t>(uav)].lost_at_step,
                   run_.mission_id());
    }
    bool rejoined = false;
    for (std::size_t i = 0; i < inbox_.status_count; ++i) {
      const link::AgentStatusMsg& s = inbox_.statuses[i];
      const bool had_report = s.uav_id >= 0 && s.uav_id < run_.num_agents() &&
                              !run_.uavs()[static_cast<std::size_t>(s.uav_id)].report.empty();
      if (run_.on_status(s)) {
        const UavRecord& u = run_.uavs()[static_cast<std::size_t>(s.uav_id)];
        std::fprintf(stderr,
                     "swarm-groundstation: uav %d rejoined at step %d (lost at step %d, missed "
                     "%d steps); awaited again\n",
                     s.uav_id, run_.step(), u.lost_at_step, run_.step() - u.lost_at_step);
        awaiting_flight_[static_cast<std::size_t>(s.uav_id)] = 1;
        rejoined = true;
      }
      if (!had_report && s.uav_id >= 0 && s.uav_id < run_.num_agents() &&
          !run_.uavs()[static_cast<std::size_t>(s.uav_id)].report.empty()) {
        std::fprintf(stderr, "swarm-groundstation: uav %d reports: %s\n", s.uav_id,
                     s.detail.c_str());
      }
    }
    // The step in flight again, for the UAV that just rejoined (its reader is new).
    if (rejoined && started_) link_.publish_states(states_);
    for (const link::ActionMsg& a : inbox_.actions) {
      const Verdict v = run_.submit(a);
      if (v == Verdict::kAccepted && run_.answer_rejoins(a.uav_id)) {
        const UavRecord& u = run_.uavs()[static_cast<std::size_t>(a.uav_id)];
        std::fprintf(stderr,
                     "swarm-groundstation: uav %d answered step %d after it was lost at step "
                     "%d: rejoined (missed %d steps); awaited again\n",
                     a.uav_id, a.step, u.lost_at_step, a.step - u.lost_at_step);
      }
      if (v == Verdict::kAccepted && !a.failsafe && a.uav_id < run_.num_agents() &&
          awaiting_flight_[static_cast<std::size_t>(a.uav_id)]) {
        awaiting_flight_[static_cast<std::size_t>(a.uav_id)] = 0;
        const double s = std::chrono::duration<double>(
                             Clock::now() - returned_at_[static_cast<std::size_t>(a.uav_id)])
                             .count();
        run_.note_flying_again(a.uav_id, s);
        std::fprintf(stderr, "swarm-groundstation: uav %d flying again at step %d, %.3f s after "
                             "it came back\n",
                     a.uav_id, a.step, s);
      }
      // Counted by submit(); a flood of them is printed a few times, not once each.
      if ((v == Verdict::kUnknownUav || v == Verdict::kInvalid) && rejected_log_.admit()) {
        std::fprintf(stderr,
                     "swarm-groundstation: rejected action from uav %d for step %d (%s); %llu "
                     "rejected in all\n",
                     a.uav_id, a.step, v == Verdict::kUnknownUav ? "unknown uav" : "invalid value",
                     static_cast<unsigned long long>(rejected_log_.total()));
      }
    }
    if (hooks_ && hooks_->commands) hooks_->commands(inbox_.commands);
    bool abort = false;
    bool answered = false;
    for (const link::MissionInfo& c : inbox_.commands) {
      if (c.mission_id != run_.mission_id()) {
        // A command must name the mission it is meant for (swarm-ctl and the live map read
        // it from the mission status): a stale or blind one is refused, never carried out.
        char why[120];
        std::snprintf(why, sizeof why, "%s refused: it is for mission %u, this is mission %u",
                      link::to_string(c.command), c.mission_id, run_.mission_id());
        run_.count_refused_command();
        if (refused_command_log_.admit()) {
          std::fprintf(stderr, "swarm-groundstation: %s (%u refused)\n", why,
                       run_.refused_commands());
        }
        run_.answer_command(false, why);
        answered = true;
        continue;
      }
      if (c.command == link::Command::kAbort) {
        std::fprintf(stderr, "swarm-groundstation: abort by the operator at step %d\n",
                     run_.step());
        run_.answer_command(true, "aborted at step " + std::to_string(run_.step()));
        abort = true;
      } else if (c.command == link::Command::kReplace) {
        const std::string why = replace_pending_ ? std::string("a replace is already pending")
                                                 : run_.check_places(c.fixed);
        if (!why.empty()) {
          std::fprintf(stderr, "swarm-groundstation: replace refused: %s\n", why.c_str());
          run_.answer_command(false, "replace refused: " + why);
          run_.note_refused_replace(why);  // summary.json: refused_replaces
          answered = true;
          continue;
        }
        pending_fixed_ = c.fixed;  // applied (and answered) before the next step's states
        replace_pending_ = true;
      } else {
        run_.count_refused_command();
        run_.answer_command(false, std::string("command ") + link::to_string(c.command) +
                                       " is not an operator command");
        answered = true;
      }
    }
    // A refusal goes out at once (swarm-ctl waits for it), not only after the next step.
    if (answered && !abort) {
      publish_status(started_ ? link::Outcome::kRunning : link::Outcome::kWaiting);
      if (hooks_ && hooks_->progress) hooks_->progress(run_);
    }
    return abort;
  }

  MissionRun& run_;
  GsLink& link_;
  const RunConfig& config_;
  const std::atomic<bool>& stop_;
  Clock::time_point t0_;
  double state_timeout_ = 1.0;
  Inbox inbox_;
  link::StepStatesMsg states_;
  link::MissionStatusMsg status_;
  link::MissionInfo mission_;  // as last published
  std::vector<world::Vec2> pending_fixed_;  // places of a replace not applied yet
  bool replace_pending_ = false;
  bool replan_pending_ = false;  // the pending places come from Hooks::replan
  link::LogLimit rejected_log_;  // counts every rejected action, prints a few
  link::LogLimit refused_command_log_;
  // Per UAV: when it came back after a loss, and whether its first actor action since is
  // still awaited (for the "flying again after" figure).
  std::vector<Clock::time_point> returned_at_;
  std::vector<char> awaiting_flight_;
  // Claims (sender_book.hpp), from the link's last poll: the start waits while one is
  // pending or a binding is recent; a conflict before the start is an error.
  int claims_pending_ = 0;
  Clock::time_point last_binding_change_{};
  std::string start_conflict_;
  std::string other_mission_;        // before the start: another ground station flies here
  bool other_noted_ = false;         // another ground station's status was reported once
  std::vector<Conflict> conflicts_;  // declared while flying
  bool aborted_ = false;   // an operator aborted while the UAVs were awaited
  bool started_ = false;   // every UAV was ready; the steps run
  const Hooks* hooks_ = nullptr;
};

}  // namespace

void Inbox::reserve(int uavs) {
  // Per poll: the actions' rooms (add_action), two statuses per UAV, a few operator
  // commands, every UAV lost (or back) at once.
  actions.reserve(kActionsPerUav * static_cast<std::size_t>(uavs) + kActionsOther);
  actions_of_.assign(static_cast<std::size_t>(uavs), 0);
  actions_other_ = 0;
  lost.reserve(static_cast<std::size_t>(uavs) + 8);
  rejoined.reserve(static_cast<std::size_t>(uavs) + 8);
  commands.reserve(4);
  conflicts.reserve(8);
  dropped = 0;
  // Status slots with room for their strings (bounds from AgentStatus.idl).
  statuses.resize(2 * static_cast<std::size_t>(uavs) + 8);
  for (link::AgentStatusMsg& s : statuses) {
    s.model_checksum.reserve(32);
    s.role.reserve(16);
    s.detail.reserve(200);
  }
  status_count = 0;
}

RunResult run_mission(MissionRun& run, GsLink& link, const RunConfig& config,
                      const std::atomic<bool>& stop, const Hooks& hooks) {
  Loop loop(run, link, config, stop);
  return loop.go(hooks);
}

}  // namespace swarm::groundstation
