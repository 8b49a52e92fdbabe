// The ground station's mission loop, without DDS: it talks to the UAVs through GsLink,
// which the DDS adapter (gs_node.hpp) implements and a test may fake.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "swarm/groundstation/mission_run.hpp"
#include "swarm/groundstation/run_config.hpp"
#include "swarm/groundstation/sender_book.hpp"
#include "swarm/link/messages.hpp"

namespace swarm::groundstation {

// Everything that arrived since the last poll, in fixed room: reserve() (configure phase)
// sets it, and a flood cannot grow it: what does not fit is dropped and counted. Fill it
// only through add_action(), next_status(), add_command(), add_lost() and
// add_rejoined(). Nothing is freed between polls: vectors are cleared, and agent statuses
// (which carry strings) are overwritten in place, `status_count` of them valid.
struct Inbox {
  std::vector<link::ActionMsg> actions;
  std::vector<link::AgentStatusMsg> statuses;  // the first status_count are valid
  std::size_t status_count = 0;
  std::vector<int> lost;                   // UAV ids whose liveliness was lost
  std::vector<int> rejoined;  // lost UAV ids speaking again (a new bound writer, or liveliness back)
  std::vector<link::MissionInfo> commands; // operator commands (abort / replace); rare
  std::vector<Conflict> conflicts;  // two live participants claiming one UAV (sender_book.hpp)
  // Set by the link at each poll (sender_book.hpp): claims not settled yet (and status
  // writers matched but not heard yet), and whether a binding was made or a claim raised in
  // this poll. Before the start the loop decides
  // nothing while a claim is pending or a binding is recent.
  int claims_pending = 0;
  bool bindings_changed = false;
  std::uint64_t dropped = 0;               // messages that found no room, since reserve()
  // Another ground station's mission status on this domain (not this process's own writer):
  // its mission id, outcome and participant, the latest one heard in this poll.
  bool other_ground_station = false;
  std::uint32_t other_mission_id = 0;
  link::Outcome other_outcome = link::Outcome::kWaiting;
  WriterId other_writer;

  // A slot for one more action claiming `uav_id` (the caller fills it in); nullptr (and
  // counted) when that sender's room is full. Each of the mission's UAVs has its own room
  // (kActionsPerUav per poll) and every other uav_id shares kActionsOther, so a flood for
  // unknown ids can never push a known UAV's answer out (issue 21).
  link::ActionMsg* add_action(int uav_id) {
    std::uint8_t& used = uav_id >= 0 && uav_id < static_cast<int>(actions_of_.size())
                             ? actions_of_[static_cast<std::size_t>(uav_id)]
                             : actions_other_;
    const std::uint8_t room = &used == &actions_other_ ? kActionsOther : kActionsPerUav;
    if (used >= room || actions.size() == actions.capacity()) return drop<link::ActionMsg>();
    ++used;
    return &actions.emplace_back();
  }
  // A slot for one more status, reusing an earlier one's string capacity; nullptr (and
  // counted) when full.
  link::AgentStatusMsg* next_status() {
    if (status_count == statuses.size()) return drop<link::AgentStatusMsg>();
    return &statuses[status_count++];
  }
  link::MissionInfo* add_command() {
    if (commands.size() == commands.capacity()) return drop<link::MissionInfo>();
    return &commands.emplace_back();
  }
  void add_lost(int uav) {
    if (lost.size() == lost.capacity()) {
      ++dropped;
      return;
    }
    lost.push_back(uav);
  }
  void add_conflict(const Conflict& c) {
    if (conflicts.size() == conflicts.capacity()) {
      ++dropped;
      return;
    }
    conflicts.push_back(c);
  }
  void add_rejoined(int uav) {
    if (rejoined.size() == rejoined.capacity()) {
      ++dropped;
      return;
    }
    rejoined.push_back(uav);
  }
  // Per poll: a few answers per UAV (late and duplicate ones, a resent step), and a
  // little room for every other uav_id together (rejected by the mission, but counted).
  static constexpr std::uint8_t kActionsPerUav = 4;
  static constexpr std::uint8_t kActionsOther = 16;
  // Room for the statuses and actions of `uavs` UAVs (configure phase).
  void reserve(int uavs);
  void clear() {
    actions.clear();
    std::fill(actions_of_.begin(), actions_of_.end(), std::uint8_t{0});
    actions_other_ = 0;
    status_count = 0;
    lost.clear();
    rejoined.clear();
    commands.clear();
    conflicts.clear();
    claims_pending = 0;
    bindings_changed = false;
    other_ground_station = false;
  }

 private:
  std::vector<std::uint8_t> actions_of_;  // actions taken this poll, per UAV of the mission
  std::uint8_t actions_other_ = 0;        // ... for every other uav_id together
  template <typename T>
  T* drop() {
    ++dropped;
    return nullptr;
  }
};

class GsLink {
 public:
  virtual ~GsLink() = default;
  virtual void publish_mission(const link::MissionInfo& m) = 0;
  // One sample per step with every UAV's state.
  virtual void publish_states(const link::StepStatesMsg& states) = 0;
  virtual void publish_status(const link::MissionStatusMsg& s) = 0;
  // How many UAV processes are matched both ways (state readers and action writers).
  virtual int matched_uavs() const = 0;
  // Waits until something arrives, `until` passes or wake() is called, then adds what
  // was received to `inbox`, as much as fits (a bounded amount of work per call).
  virtual void poll(std::chrono::steady_clock::time_point until, Inbox& inbox) = 0;
  virtual void wake() = 0;
  // The next step's states are about to go out and `count` actions are awaited: a link may
  // hold back poll()'s wake-up until that many arrived (one wake-up per step, not one per
  // action). Other news (statuses, commands, lost UAVs) still wakes it at once.
  virtual void expect_actions(int count) { (void)count; }
};

struct RunResult {
  link::Outcome outcome = link::Outcome::kFailed;
  std::string error;  // set when the mission could not be flown (e.g. UAVs not ready)
  std::vector<double> step_us;  // per step: states out -> all actions in, us
  // Where the rest of a step's time goes (docs/scale.md, "Where the time goes"), per step in
  // us: building and writing the states sample; the world step with its records and metrics;
  // the mission status; the hooks (progress line, live map); and how often the loop woke
  // (polls) in the step. The process's and the loop thread's CPU seconds during the flight
  // tell a CPU-bound ground station from one that waits.
  struct Phases {
    std::vector<double> publish_us, advance_us, status_us, hooks_us, polls;
  } phases;
  // Per step, for steps.csv: when its states went out (us since the first step's), and how
  // many UAVs missed its deadline (flown with the failsafe action while alive).
  std::vector<double> start_us;
  std::vector<std::uint32_t> missed;
  // Realtime: steps whose states went out more than half a period after their scheduled
  // start, the ground station's own overrun (it stalled), not a UAV's miss; the schedule
  // starts again from such a step (a whole period for its answers). Per step 0/1, and all.
  std::vector<std::uint8_t> gs_overrun;
  std::uint32_t gs_overruns = 0;
  double flight_s = 0.0;      // from the first step's states to the end of the last step
  double flight_start_monotonic_s = 0.0;  // when the flight began (CLOCK_MONOTONIC, s)
  double flight_cpu_s = 0.0;  // CPU of the whole process (every thread) meanwhile
  double loop_cpu_s = 0.0;    // CPU of the mission loop's thread meanwhile
  double ready_s = -1.0;        // s from the mission's start to every UAV ready (-1: never)
  std::uint64_t dropped = 0;    // received messages that found no room in the inbox
  std::uint64_t rejected = 0;   // actions rejected (unknown uav or invalid), all UAVs
  std::uint32_t refused_commands = 0;  // operator commands refused (wrong mission id, ...)
  // Set by the caller from its link (GsNode::senders()), for the summary: samples refused
  // because another writer is bound to their uav_id.
  std::uint64_t foreign_statuses = 0;
  std::uint64_t foreign_actions = 0;
  std::vector<SenderBook::Source> foreign_sources;
  // Conflicts declared while flying (before the start one is an error): the UAV stayed
  // with its bound writer, the claimant's samples were refused.
  std::vector<Conflict> conflicts;
};

// Optional hooks: `progress` is called after each step and after each answered operator
// command; `health` while waiting for the UAVs, returning a non-empty error when waiting
// is pointless (a child process died); `waiting` every few seconds while UAVs are awaited,
// with the ids not ready yet and the seconds waited; `commands` appends operator commands
// that came another way (the live map) to those from DDS, before they are handled.
// `replan` is asked at every step boundary (before the states go out) and may return true
// with new places: they are flown from that step on as a new revision, like a replace but
// answering no operator command (reconnaissance after a UAV is lost; recon.hpp).
struct Hooks {
  std::function<void(const MissionRun&)> progress;
  std::function<bool(const MissionRun&, std::vector<world::Vec2>& places)> replan;
  std::function<std::string()> health;
  std::function<void(const std::vector<int>& missing, double waited_s)> waiting;
  std::function<void(std::vector<link::MissionInfo>& commands)> commands;
};

// Runs one mission to its end: publish, wait for ready, fly, report. `stop` (set by a
// signal) ends it as aborted.
RunResult run_mission(MissionRun& run, GsLink& link, const RunConfig& config,
                      const std::atomic<bool>& stop, const Hooks& hooks = {});

}  // namespace swarm::groundstation
