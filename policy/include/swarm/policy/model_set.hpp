// A set of model files for one mission: one actor per agent (DIR/agent<i>.actor), each
// trained for a mission with that many agents. Used by `swarm-trainer eval` and by
// `swarm-groundstation --launch-onboard / --require-models`, so a mission with N UAVs flown
// with models made for another N is refused before anything runs. No DDS here.
#pragma once

#include <string>
#include <vector>

namespace swarm::policy {

// DIR/agent0.actor, DIR/agent1.actor, ... up to the first missing index.
std::vector<std::string> model_files(const std::string& dir);

// Navigate (one actor per UAV): throws ModelError unless `files` hold exactly `agents` models
// and each was trained for a mission of `agents` UAVs. The message names both counts, e.g.
// "models/navigate: 3 model files (trained for 3 UAVs) but config/missions/navigate6.yaml has
// 6 UAVs: use models trained for 6 UAVs"; a file that cannot be read is named "uav I: ...".
// `models` names the set (its folder), `mission` the mission file.
void require_agent_count(const std::string& models, const std::vector<std::string>& files, int agents,
                         const std::string& mission);

}  // namespace swarm::policy
