// The ground station's mission loop, without DDS: it talks to the UAVs through GsLink,
// which the DDS adapter (gs_node.hpp) implements and a test may fake.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "swarm/groundstation/mission_run.hpp"
#include "swarm/groundstation/run_config.hpp"
#include "swarm/link/messages.hpp"

namespace swarm::groundstation {

// Everything that arrived since the last poll. Vectors are cleared, not freed, so the
// loop reuses their memory.
struct Inbox {
  std::vector<link::ActionMsg> actions;
  std::vector<link::AgentStatusMsg> statuses;
  std::vector<int> lost;                   // UAV ids whose liveliness was lost
  std::vector<link::MissionInfo> commands; // operator commands (abort / replace)
  void clear() {
    actions.clear();
    statuses.clear();
    lost.clear();
    commands.clear();
  }
};

class GsLink {
 public:
  virtual ~GsLink() = default;
  virtual void publish_mission(const link::MissionInfo& m) = 0;
  virtual void publish_states(const std::vector<link::StateMsg>& states) = 0;
  virtual void publish_status(const link::MissionStatusMsg& s) = 0;
  // How many UAV processes are matched both ways (state readers and action writers).
  virtual int matched_uavs() const = 0;
  // Waits until something arrives, `until` passes or wake() is called, then appends
  // everything received to `inbox`.
  virtual void poll(std::chrono::steady_clock::time_point until, Inbox& inbox) = 0;
  virtual void wake() = 0;
};

struct RunResult {
  link::Outcome outcome = link::Outcome::kFailed;
  std::string error;  // set when the mission could not be flown (e.g. UAVs not ready)
  std::vector<double> step_us;  // per step: states out -> all actions in, us
};

// Optional hooks: `progress` is called after each step; `health` while waiting for the
// UAVs, returning a non-empty error when waiting is pointless (a child process died).
struct Hooks {
  std::function<void(const MissionRun&)> progress;
  std::function<std::string()> health;
};

// Runs one mission to its end: publish, wait for ready, fly, report. `stop` (set by a
// signal) ends it as aborted.
RunResult run_mission(MissionRun& run, GsLink& link, const RunConfig& config,
                      const std::atomic<bool>& stop, const Hooks& hooks = {});

}  // namespace swarm::groundstation
