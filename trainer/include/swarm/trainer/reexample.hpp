// New examples for existing model files (issue 21, item 14): the examples of a model file
// (docs/model-format.md, "Examples") chosen again by policy::choose_examples from real
// observations of the model's own mission, every weight and every other field unchanged.
// Used by `swarm-trainer reexample`. No DDS.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "swarm/policy/actor.hpp"
#include "swarm/world/world.hpp"

namespace swarm::trainer {

// Every agent's observation at every state of episodes 0..episodes-1 of `p` (seed rule of
// world/episode.hpp), the actors flying deterministically: result[i] holds agent i's
// observations, obs_dim(p, i) floats each, the reset state's first. Navigate or roundup
// without groups, one actor per agent in agent order.
std::vector<std::vector<float>> observe_episodes(const world::MissionParams& p,
                                                 const std::vector<policy::Actor>& actors,
                                                 std::uint64_t seed, int episodes);

// The meta of a version-1 file made into a version-2 one: mission_config becomes the
// effective world (world::mission_yaml of trainer::params_from_meta, the training config's
// overrides applied, as a version-2 reader expects) followed by the stored text's other
// sections (e.g. `run:`). Throws world::ConfigError naming `what` unless the new text reads
// back as the same world. A version-2 meta is returned unchanged.
policy::ActorMeta as_version2(const policy::ActorMeta& meta, const std::string& what);

// The actors of one model folder with new examples: policy::kDefaultExamples chosen by
// policy::choose_examples (seed `seed` * 1000003 + agent, as the trainer does) from the
// observations of observe_episodes on the world stored in agent 0's file. Weights and the
// other fields are kept (a version-1 file becomes version 2, as_version2). `dir` names the
// folder in errors, which are std::runtime_error naming the file and what is wrong.
std::vector<policy::Actor> reexample(const std::vector<policy::Actor>& actors,
                                     const std::string& dir, std::uint64_t seed, int episodes);

// Outputs of an actor's examples with |y| < 0.9 (tanh slope above 0.19): how many of all.
struct Saturation {
  std::size_t unsaturated = 0;
  std::size_t outputs = 0;
};
Saturation example_saturation(const policy::ActorMeta& meta);

}  // namespace swarm::trainer
