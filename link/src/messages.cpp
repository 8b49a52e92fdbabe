#include "swarm/link/messages.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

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
    p.group_size = m.group_size;
  } else {
    p.num_targets = m.num_targets;
    p.num_obstacles = static_cast<int>(m.fixed.size());
    p.group_size = m.group_size;
  }
  p.dt = m.dt;
  p.episode_length = m.step_limit;
  p.observation = m.observation;
  return p;
}

world::Groups groups_of(const MissionInfo& m) {
  const world::MissionParams p = params_of(m);
  if (world::navigate_groups(p)) {
    // Navigate: `group` and `target` (the matched landmark) of each UAV.
    std::vector<int> group(static_cast<std::size_t>(std::max(0, p.num_uavs)), -1);
    std::vector<int> landmark(group.size(), -1);
    for (const Assignment& a : m.uavs) {
      if (a.uav_id < 0 || a.uav_id >= p.num_uavs) continue;
      group[static_cast<std::size_t>(a.uav_id)] = a.group;
      landmark[static_cast<std::size_t>(a.uav_id)] = a.target;
    }
    world::Groups g = world::navigate_groups_from_map(p, group, landmark);
    g.revision = static_cast<int>(m.revision);
    return g;
  }
  std::vector<int> group(static_cast<std::size_t>(std::max(0, p.num_uavs)), -1);
  for (const Assignment& a : m.uavs) {
    if (a.uav_id >= 0 && a.uav_id < p.num_uavs) group[static_cast<std::size_t>(a.uav_id)] = a.group;
  }
  world::Groups g = world::groups_from_map(p, group);
  for (const Assignment& a : m.uavs) {
    if (a.uav_id < 0 || a.uav_id >= p.num_uavs) continue;
    const int t = a.target;
    if (t < p.num_uavs || t >= world::num_agents(p)) {
      throw std::invalid_argument("uav " + std::to_string(a.uav_id) + ": target " + std::to_string(t) +
                                  " is not a target agent");
    }
    g.target_of[static_cast<std::size_t>(a.group)] = t;
  }
  for (const Assignment& a : m.uavs) {  // every member of a group chases the same target
    if (a.uav_id >= 0 && a.uav_id < p.num_uavs && g.target_of[static_cast<std::size_t>(a.group)] != a.target) {
      throw std::invalid_argument("group " + std::to_string(a.group) + ": its pursuers name different targets");
    }
  }
  g.revision = static_cast<int>(m.revision);
  return g;
}

}  // namespace swarm::link
