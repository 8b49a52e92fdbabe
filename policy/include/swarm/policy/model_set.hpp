// A set of model files for one mission: one actor per agent (DIR/agent<i>.actor), each
// trained for a mission with that many agents, or one shared actor (DIR/shared.actor, issue
// 19) that every UAV of a navigate mission of any size flies. Used by `swarm-trainer eval`
// and by `swarm-groundstation --launch-onboard / --require-models`, so a mission flown with
// models made for another N (or, shared, another observation) is refused before anything
// runs. No DDS here.
#pragma once

#include <string>
#include <vector>

#include "swarm/policy/actor.hpp"
#include "swarm/world/world.hpp"

namespace swarm::policy {

// DIR/shared.actor when DIR holds a shared actor, "" when it does not. Throws ModelError
// when DIR holds both shared.actor and agent0.actor: which one flies would be a guess.
std::string shared_model_in(const std::string& dir);

// The observation a shared actor was trained with: the `observation:` section of its
// mission_config. Throws ModelError "WHAT: ..." unless the text is a navigate mission
// without groups on the local observation whose obs_dim and obs_layout are the model's
// (validate_actor applies it to every shared actor it reads).
world::Observation shared_observation(const ActorMeta& meta, const std::string& what);

// "" when a shared actor trained with `trained` flies mission `p`: navigate without groups,
// observing what it was trained to observe (any N). Else why, naming both observations
// (world::to_string), e.g. "trained observing local neighbours=5 ..., but MISSION observes
// full". `mission` names the mission.
std::string shared_refusal(const world::Observation& trained, const world::MissionParams& p,
                           const std::string& mission);

// Throws ModelError "FILE: <shared_refusal>: use ..." unless the shared actor `file` flies `p`.
void require_shared_fit(const std::string& file, const world::MissionParams& p, const std::string& mission);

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
