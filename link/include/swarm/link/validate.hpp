// Checks of every message that arrives over DDS, on the plain structs (no Fast DDS here,
// so the checks are unit-tested alone). A received message is input like a config file:
// every field finite, in range and consistent with the others, or the message is refused
// with a reason that the adapter logs (rate-limited) and counts. The limits are the IDL's
// bounds (idl/swarm/msg/*.idl) and the world's ranges (world::validate).
//
// Actions are judged by the ground station's MissionRun::submit instead: a bad action
// (non-finite, outside [-1, 1], unknown uav id, stale revision) counts against its UAV
// and that UAV is flown with the failsafe action, so it is not refused here.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>

#include "swarm/link/messages.hpp"
#include "swarm/world/limits.hpp"

namespace swarm::link {

// The world's limits (swarm/world/limits.hpp), which the IDL bounds equal
// (tests/world/test_limits.cpp reads the IDL files).
inline constexpr int kMaxUavs = world::kMaxAgents;  // sequence<.., 128> of Mission, StepStates, MissionStatus
inline constexpr int kMaxPlaces = world::kMaxPlaces;  // Mission.places: sequence<Point2, 128>
inline constexpr int kMaxSteps = world::kMaxEpisodeLength;  // world::validate's episode_length bound
inline constexpr double kMaxPosition = 1.0e6;    // m; far beyond any arena, keeps floats finite
inline constexpr double kMaxSpeed = 1.0e4;       // m/s
inline constexpr double kMaxStateTimeout = 600.0;  // s; run.action_timeout's upper bound

// Why a message was refused. Fixed storage: refusing a flood never allocates.
class Refusal {
 public:
  // True when the message was accepted.
  bool ok() const { return text_[0] == '\0'; }
  explicit operator bool() const { return !ok(); }
  const char* what() const { return text_; }
  // printf-style; keeps the first reason only.
  [[gnu::format(printf, 2, 3)]] void set(const char* format, ...);

 private:
  char text_[160] = "";
};

// Rate limit of a log line that input can trigger (a refused message, a rejected action),
// so a flood cannot make the loop write without end: the first `burst` lines, then at most
// one per `period`. Counting and deciding never allocate.
class LogLimit {
 public:
  using Clock = std::chrono::steady_clock;
  explicit LogLimit(int burst = 5, Clock::duration period = std::chrono::seconds(1))
      : burst_(static_cast<std::uint64_t>(burst)), period_(period) {}
  // Counts one event; true when this one is to be printed.
  bool admit(Clock::time_point now = Clock::now());
  std::uint64_t total() const { return total_; }
  // Events not printed between the last printed one and this one (set by admit()).
  std::uint64_t suppressed() const { return suppressed_; }

 private:
  std::uint64_t burst_;
  Clock::duration period_;
  std::uint64_t total_ = 0;
  std::uint64_t pending_ = 0;
  std::uint64_t suppressed_ = 0;
  Clock::time_point next_{};
};

// A mission from the ground station (start, replace or abort of one mission).
Refusal check(const MissionInfo& m);
// An operator command to the ground station (swarm-ctl): abort, or replace with 1..kMaxPlaces
// finite places. The mission fields an operator does not set are not read.
Refusal check_command(const MissionInfo& c);
// One step's states from the ground station.
Refusal check(const StepStatesMsg& s);
// A UAV's status report.
Refusal check(const AgentStatusMsg& s);
// The ground station's mission status (read by swarm-ctl).
Refusal check(const MissionStatusMsg& s);

}  // namespace swarm::link
