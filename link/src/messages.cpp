#include "swarm/link/messages.hpp"

namespace swarm::link {

const char* to_string(Command c) {
  switch (c) {
    case Command::kStart: return "start";
    case Command::kAbort: return "abort";
    case Command::kReplace: return "replace";
  }
  return "?";
}

const char* to_string(Lifecycle l) {
  switch (l) {
    case Lifecycle::kConfiguring: return "configuring";
    case Lifecycle::kReady: return "ready";
    case Lifecycle::kActive: return "active";
    case Lifecycle::kFailsafe: return "failsafe";
    case Lifecycle::kError: return "error";
  }
  return "?";
}

const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::kWaiting: return "waiting";
    case Outcome::kRunning: return "running";
    case Outcome::kSucceeded: return "succeeded";
    case Outcome::kFailed: return "failed";
    case Outcome::kAborted: return "aborted";
  }
  return "?";
}

world::MissionParams params_of(const MissionInfo& m) {
  world::MissionParams p = world::default_params(m.kind);
  p.num_uavs = m.num_uavs;
  if (m.kind == world::Mission::kNavigate) {
    p.num_landmarks = static_cast<int>(m.fixed.size());
  } else {
    p.num_targets = m.num_targets;
    p.num_obstacles = static_cast<int>(m.fixed.size());
  }
  p.dt = m.dt;
  p.episode_length = m.step_limit;
  return p;
}

}  // namespace swarm::link
