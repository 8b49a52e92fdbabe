// A trained actor (deterministic policy network) and its self-describing model file.
// Written by the trainer, read by the onboard process and by `swarm-trainer eval`.
// No DDS here. File format: docs/model-format.md.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace swarm::policy {

enum class Activation : std::uint8_t { kLinear = 0, kRelu = 1, kTanh = 2 };
const char* to_string(Activation a);

// out = act(w * in + b); w is (out x in).
struct Layer {
  Eigen::MatrixXf w;
  Eigen::VectorXf b;
  Activation act = Activation::kLinear;

  int in_dim() const { return static_cast<int>(w.cols()); }
  int out_dim() const { return static_cast<int>(w.rows()); }
};

// What a model file says about itself.
struct ActorMeta {
  std::string mission;  // "navigate" | "roundup"
  std::string role;     // "uav" | "pursuer" | "target"
  int agent_index = 0;  // index in the world's agent order, in [0, num_agents)
  int num_agents = 0;   // agents in the mission it was trained for
  int obs_dim = 0;
  int act_dim = 2;
  std::string obs_layout;      // e.g. "v2,p2,rel_landmarks6,rel_others4,comm4"
  std::string algorithm;       // "maddpg" | "improved" | "ddpg" | ...
  std::string train_config;    // the training config, YAML text as used
  // The world it was trained in. Format version 2: a mission file text generated from the
  // effective parameters (the training config's overrides applied). Version 1: the mission
  // file as read, before the training config's overrides (see trainer params_from_meta).
  std::string mission_config;
  std::string git_commit;
  // K examples (K in [1, kMaxExamples]; version 1 files hold one): example k's input is
  // floats [k*obs_dim, (k+1)*obs_dim) of example_input, its output floats
  // [k*act_dim, (k+1)*act_dim) of example_output = forward(that input).
  std::vector<float> example_input;   // K x obs_dim floats
  std::vector<float> example_output;  // K x act_dim floats
  // The format version of the file this was read from (a writer always writes the latest).
  std::uint32_t format_version = 2;

  std::size_t num_examples() const {
    return obs_dim > 0 ? example_input.size() / static_cast<std::size_t>(obs_dim) : 0;
  }
};

struct Actor {
  ActorMeta meta;
  std::vector<Layer> layers;
};

// Message form: "WHAT: problem", WHAT being the file path (or a name for in-memory bytes).
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Limits the reader enforces before it allocates anything, so a corrupt length field can
// never make it allocate gigabytes. Generous for actors (the paper's is 128 x 128).
constexpr std::size_t kMaxStringBytes = 1u << 20;  // 1 MiB per text field
constexpr int kMaxLayerDim = 4096;                 // per layer input or output size
constexpr int kMaxLayers = 64;
constexpr int kMaxExamples = 64;
// How many examples choose_examples keeps.
constexpr int kDefaultExamples = 32;

// Preallocated forward pass: configure once (may allocate), then run() never allocates.
// The runner keeps its own copy of the weights, so the Actor may go away afterwards.
class ActorRunner {
 public:
  explicit ActorRunner(const Actor& actor);
  // obs has obs_dim floats; act receives act_dim floats (in [-1,1] for a tanh output).
  void run(const float* obs, float* act);
  int obs_dim() const { return obs_dim_; }
  int act_dim() const { return act_dim_; }

 private:
  std::vector<Layer> layers_;
  std::vector<Eigen::VectorXf> buffers_;  // buffers_[i] is the input of layer i
  int obs_dim_ = 0;
  int act_dim_ = 0;
};

// Allocating forward pass for tools and tests (the trainer has its own batched one).
std::vector<float> forward(const Actor& actor, const std::vector<float>& obs);

// Sets a single example: example_input = `input` (obs_dim floats), example_output =
// forward(input).
void set_example(Actor& actor, const std::vector<float>& input);

// Chooses up to `count` examples that exercise the network, from `candidates` (a multiple
// of obs_dim floats; the trainer passes real observations) and from synthetic inputs made
// from them (scaled copies, and seeded uniform inputs on the candidates' range, so inputs
// that real observations leave at 0 are exercised too). Greedy: each next example is the
// candidate whose outputs are furthest from saturation (|y| < 0.9 preferred) and that turns
// on the most hidden units no earlier example turned on. Sets example_input and
// example_output. docs/model-format.md says what the check can and cannot catch.
void choose_examples(Actor& actor, const std::vector<float>& candidates, int count,
                     std::uint64_t seed);

// A freshly initialised actor: obs_dim -> hidden... -> act_dim, ReLU hidden layers, tanh
// output, weights U[-1/sqrt(in), 1/sqrt(in)] from `seed`, and examples already chosen.
// For tests and tools that need a valid model file before any training.
Actor make_actor(ActorMeta meta, const std::vector<int>& hidden, std::uint64_t seed);

// Throws ModelError ("what: problem") if the actor is not one a model file may hold: dims
// that do not chain obs_dim -> ... -> act_dim, non-finite weights, unknown mission or role,
// agent index out of range, example count not in [1, 64], any example output not
// reproduced within 1e-5.
void validate_actor(const Actor& actor, const std::string& what);

// Where a run keeps agent i's model: DIR/agent<i>.actor.
std::string model_path(const std::string& dir, int agent);

// One actor shared by every UAV of a navigate mission (issue 19): role "shared", trained
// on the local observation (world::Observation, stored in mission_config), so it flies any
// number of UAVs that observation fits; agent_index is 0 and num_agents the swarm size of
// the last stage it was trained at. Kept as DIR/shared.actor.
constexpr const char* kSharedRole = "shared";
constexpr const char* kSharedModelFile = "shared.actor";
inline bool is_shared(const ActorMeta& m) { return m.role == kSharedRole; }
std::string shared_model_path(const std::string& dir);
// A model file's bytes; throws ModelError "PATH: cannot open: <reason>" or "PATH: read error".
std::vector<std::uint8_t> read_model_file(const std::string& path);
// Throws ModelError naming the file and what is wrong (magic, version, truncation,
// checksum, dims, example output mismatch).
Actor load_actor(const std::string& path);
// Validates first (as validate_actor), then writes a temp file beside `path` and renames
// it over `path`, so a reader never sees half a file.
void save_actor(const std::string& path, const Actor& actor);
// Encode/decode to bytes (the same bytes as the file), for sending a model over DDS.
std::vector<std::uint8_t> encode_actor(const Actor& actor);
Actor decode_actor(const std::vector<std::uint8_t>& bytes, const std::string& what);
// The checksum of an encoded model (FNV-1a 64 over every byte before the 8-byte trailer)
// as 16 lower-case hex digits; for a valid file it equals the stored trailer. Throws
// ModelError if `bytes` is shorter than the smallest possible file.
std::string actor_checksum(const std::vector<std::uint8_t>& bytes);
std::uint64_t fnv1a64(const std::uint8_t* data, std::size_t n);

}  // namespace swarm::policy
