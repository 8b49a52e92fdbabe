// One actor shared by every UAV, for swarms of any size (issue 19; docs/shared.md).
//
// The actor sees the local observation (world::Observation kLocal: its own velocity and
// position, the k nearest UAVs and m nearest landmarks, a fixed size for any N) and carries
// no UAV index. Its critic is centralised and invariant to the order of the agents, and its
// size does not depend on N: for agent i,
//   Q(o_i, a_i, mean over j != i of phi(o_j, a_j)),
// phi a learned embedding (one ReLU layer) of every other agent's observation and action.
// Every UAV's transition trains the one actor and the one critic. Training runs a
// curriculum over swarm sizes: the same networks at N = 3, then 6, then 12, ... (a config
// that lists its `stages:`), and can be stopped and resumed from its last checkpoint to the
// same result as an uninterrupted run.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "swarm/policy/actor.hpp"
#include "swarm/trainer/config.hpp"
#include "swarm/trainer/mlp.hpp"
#include "swarm/trainer/optim.hpp"
#include "swarm/trainer/replay.hpp"
#include "swarm/world/rng.hpp"

namespace swarm::trainer {

// A mission file of a stage: its world, with the training config's reward and episode_length
// applied.
struct SharedMission {
  std::string path;
  std::string text;
  world::MissionParams params;
};

// One stage of the curriculum: `episodes` episodes of one mission (`mission: FILE`) or of
// several flown in turn (`missions: [FILE, ...]`: episode k of the stage flies mission
// k mod M, each with its own replay buffer of buffer_size / (N M) joint transitions), so a
// last stage can keep every swarm size of the curriculum in training.
struct SharedStage {
  std::string mission_path;  // the first mission's
  std::string mission_text;
  world::MissionParams params;
  int episodes = 0;
  std::vector<SharedMission> mix;  // every mission of the stage, the first one first
};

// A staged training config: `stages:` (a list of {mission: FILE, episodes: E} or
// {missions: [FILE, ...], episodes: E}, paths relative to the config file) and `train:` (the keys of a per-agent config, buffer_size, warmup and
// update_every counted in single-agent transitions, plus critic_embed: the width of phi).
// Every stage's mission must have the same local observation.
struct SharedConfig {
  TrainConfig train;  // train.params: the first stage's world
  std::vector<SharedStage> stages;
  int critic_embed = 64;
  int total_episodes() const;
};

// True when the YAML file at `path` is a staged config (has a top-level `stages:` key).
bool is_staged_config(const std::string& path);
// Throws world::ConfigError naming the file, key and line.
SharedConfig load_shared_config(const std::string& path);

// The shared actor and its permutation-invariant critic. set_agents() sizes every buffer
// for a stage of N agents (allocates); act() and update() never allocate.
class SharedLearner {
 public:
  SharedLearner(const TrainConfig& config, int obs_dim, int embed, std::uint64_t seed);

  // A learning round samples ceil(batch_size / N) joint transitions: batch_size or a few more
  // single-agent samples, whatever N is, so a round costs about the same at every N.
  void set_agents(int n);
  int agents() const { return n_; }
  int obs_dim() const { return d_; }
  // Rows of a replay column for N agents: obs (N D), actions (2N), rewards (N), next obs (N D).
  int batch_rows() const { return n_ * (2 * d_ + world::kActDim + 1); }

  // Deterministic actions of the N agents: obs is N x obs_dim floats (agent order), u gets
  // N x 2 (batched forward).
  void act(const float* obs, float* u);
  // updates_per_round times: one critic step and one actor step on a fresh minibatch; then
  // the target networks move by tau.
  void update(const ReplayBuffer& buffer);
  // The steps on a given minibatch (batch_rows() x joint transitions); each returns its loss
  // before the step. For tests.
  double critic_step(const Matrix& batch);
  double actor_step(const Matrix& batch);
  double critic_loss(const Matrix& batch);

  const Mlp& actor() const { return actor_; }
  Mlp& actor() { return actor_; }
  const Mlp& embed() const { return embed_; }
  Mlp& embed() { return embed_; }
  const Mlp& head() const { return head_; }
  Mlp& head() { return head_; }
  bool centralised() const { return centralised_; }

  // Everything that changes while training (parameters, targets, Adam moments, the sampling
  // stream), for checkpoints.
  void write_state(std::vector<std::uint8_t>& out) const;
  // Reads what write_state wrote at `pos`, advancing it; throws std::runtime_error when the
  // bytes do not fit these networks.
  void read_state(const std::vector<std::uint8_t>& in, std::size_t& pos);

 private:
  void fill(const Matrix& batch);
  void pool(const Matrix& phi, Eigen::Ref<Matrix> out);
  void pool_grad(const Matrix& dpool, Matrix& dphi);
  double critic_forward(const Matrix& batch);

  TrainConfig config_;
  int d_ = 0, e_ = 0, n_ = 0, bt_ = 0, cols_ = 0;
  bool centralised_ = true;
  Mlp actor_, embed_, head_;
  Vector actor_target_, embed_target_, head_target_;
  Vector actor_grad_, embed_grad_, head_grad_;
  Adam actor_opt_, embed_opt_, head_opt_;
  world::Rng rng_;
  // Work, sized by set_agents.
  Matrix batch_, x_, xn_, r_, q_in_, tq_in_, qa_in_, y_, dq_, dq_actor_, dpool_, dphi_, scratch_, da_, dz_;
  Vector pool_sum_;
  MlpWork actor_w_, tactor_w_, embed_w_, tembed_w_, head_w_, thead_w_, act_w_;
};

struct SharedTrainOptions {
  std::string out_dir = "runs/shared";
  std::string git_commit = "unknown";
  bool resume = false;       // continue from out_dir/checkpoint.bin
  int stop_after = 0;        // > 0: checkpoint and stop after this many episodes in all (tests)
  bool quiet = false;
};

struct SharedTrainResult {
  int episodes = 0;          // episodes played in all stages, the resumed part included
  bool stopped = false;      // stopped (signal or stop_after) with a checkpoint to resume
  long long learning_rounds = 0;
  double wall_s = 0.0;       // training time, the time before a resume included
  std::vector<double> stage_wall_s;
};

// Plays the stages in order. Writes out_dir/train.csv (a row per episode, with its stage and
// N), train.svg, shared.actor (after every checkpoint and at the end), stage<k>/shared.actor
// (the actor at the end of stage k), and out_dir/checkpoint.bin every checkpoint_every
// episodes, at the end of each stage, and when SIGINT or SIGTERM stops the run.
SharedTrainResult train_shared(const SharedConfig& config, const SharedTrainOptions& options);

// The model file of a shared actor trained with `config`, last at `stage`.
policy::Actor make_shared_model(const SharedConfig& config, const SharedStage& stage, const Mlp& actor,
                                const std::vector<float>& example_obs, const std::string& git_commit);

}  // namespace swarm::trainer
