// The UAVs one swarm-onboard process hosts: `--uav 3`, `--uav 0-9`, `--uav 0,3,5-7`.
// One process per UAV is the deployment; several per process is the simulation of a
// large swarm on one host (docs/runtime.md, "Scale"). No DDS here.
#pragma once

#include <string>
#include <vector>

namespace swarm::onboard {

// The ids in `text` (comma-separated ids and inclusive ranges A-B), ascending, each in
// [0, world::kMaxAgents). Throws std::invalid_argument naming the bad part: an empty or
// non-numeric part, a reversed range, an id out of range, an id given twice.
std::vector<int> parse_uav_list(const std::string& text);

// The ids back as the shortest list of ranges ("0-9", "0,3,5-7"), for --uav arguments.
std::string format_uav_list(const std::vector<int>& ids);

}  // namespace swarm::onboard
