// A trained actor (deterministic policy network) and its self-describing model file.
// Written by the trainer, read by the onboard process and by `swarm-trainer eval`.
// No DDS here. File format: docs/model-format.md.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace swarm::policy {

enum class Activation : std::uint8_t { kLinear = 0, kRelu = 1, kTanh = 2 };

// out = act(w * in + b); w is (out x in).
struct Layer {
  Eigen::MatrixXf w;
  Eigen::VectorXf b;
  Activation act = Activation::kLinear;
};

// What a model file says about itself.
struct ActorMeta {
  std::string mission;        // "navigate" | "roundup"
  std::string role;           // "uav" | "pursuer" | "target"
  int agent_index = 0;        // index in the world's agent order
  int num_agents = 0;         // agents in the mission it was trained for
  int obs_dim = 0;
  int act_dim = 2;
  std::string obs_layout;     // e.g. "v2,p2,rel_landmarks6,rel_others4,comm4"
  std::string algorithm;      // "maddpg" | "improved" | "ddpg" | ...
  std::string train_config;   // the training config, YAML text as used
  std::string mission_config; // the mission world parameters, YAML text as used
  std::string git_commit;
  std::vector<float> example_input;   // obs_dim floats
  std::vector<float> example_output;  // act_dim floats, = forward(example_input)
};

struct Actor {
  ActorMeta meta;
  std::vector<Layer> layers;
};

class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Preallocated forward pass: configure once (may allocate), then run() never allocates.
class ActorRunner {
 public:
  explicit ActorRunner(const Actor& actor);
  // obs has obs_dim floats; act receives act_dim floats in [-1,1] (tanh output).
  void run(const float* obs, float* act);
  int obs_dim() const;
  int act_dim() const;

 private:
  const Actor* actor_;
  std::vector<Eigen::VectorXf> buffers_;
};

// Throws ModelError naming the file and what is wrong (magic, version, truncation,
// checksum, dims, example output mismatch).
Actor load_actor(const std::string& path);
// Also verifies the example: forward(example_input) == example_output within 1e-5.
void save_actor(const std::string& path, const Actor& actor);
// Encode/decode to bytes (the same bytes as the file), for sending a model over DDS.
std::vector<std::uint8_t> encode_actor(const Actor& actor);
Actor decode_actor(const std::vector<std::uint8_t>& bytes, const std::string& what);
// Checksum stored in the file (FNV-1a 64 over the bytes before it), as hex.
std::string actor_checksum(const std::vector<std::uint8_t>& bytes);

}  // namespace swarm::policy
