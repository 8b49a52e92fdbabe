// How the ground station runs a mission: the `run:` section of a mission file, overridden
// by the command line. Parsed once; unknown keys and out-of-range values are errors that
// name the file, the key and the line (swarm::world::MapReader).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "swarm/world/config.hpp"

namespace swarm::groundstation {

enum class Mode { kLockstep, kRealtime };
const char* to_string(Mode m);

struct RunConfig {
  std::uint64_t seed = 1;        // episode 0 of the seed rule (world::episode_seed)
  Mode mode = Mode::kLockstep;
  double rate_hz = 10.0;         // realtime: steps per second
  double ready_timeout = 20.0;   // s, wait for every UAV to be ready
  double action_timeout = 2.0;   // s, lockstep: wait for a step's actions, then failsafe
  int steps = 0;                 // steps to fly; 0 = the mission's episode_length
  // Model file of each UAV relative to --models DIR (default: agent<i>.actor, policy::model_path).
  std::vector<std::string> models;
  // Model checksum each UAV must fly, by UAV index (16 hex digits as swarm-model info and
  // AgentStatus print it; "" = any model that fits). docs/deploy.md.
  std::vector<std::string> model_checksums;
};

// Reads `run:` (may be a null node: all defaults). With `agents` > 0, `steps` whose record
// would pass the 1 GiB episode limit (swarm/world/limits.hpp) for that many agents is
// refused naming the key.
RunConfig parse_run(const YAML::Node& run, const std::string& file, int agents = 0);

}  // namespace swarm::groundstation
