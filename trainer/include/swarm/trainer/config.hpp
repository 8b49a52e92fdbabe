// The training configuration: a YAML file `config/train/<mission>_<algorithm>.yaml` with
// `mission: <mission file, relative to this file>` and a `train:` map. Parsed once into
// TrainConfig; unknown keys and out-of-range values are errors naming file, key and line.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "swarm/shield/shield.hpp"
#include "swarm/world/config.hpp"
#include "swarm/world/world.hpp"

namespace swarm::trainer {

enum class Algorithm { kMaddpg, kImproved, kDdpg };
const char* to_string(Algorithm a);
Algorithm algorithm_from_string(const std::string& s);  // throws std::invalid_argument
// maddpg and improved train centralised critics (all obs, all actions); ddpg does not.
inline bool centralised(Algorithm a) { return a != Algorithm::kDdpg; }

// Defaults are openai/maddpg's where the paper is silent.
struct TrainConfig {
  Algorithm algorithm = Algorithm::kMaddpg;
  std::vector<int> actor_hidden{64, 64};
  std::vector<int> critic_hidden{64, 64};
  double lr_actor = 1e-2;
  double lr_critic = 1e-2;
  double gamma = 0.95;
  double tau = 0.01;          // Polyak rate per learning round
  int batch_size = 1024;
  int buffer_size = 1000000;  // transitions
  int update_every = 100;     // env steps between learning rounds
  int updates_per_round = 1;  // gradient steps per agent per round
  int warmup = -1;            // transitions before learning; -1 = batch_size * episode_length
  double noise_std = 0.1;     // Gaussian exploration noise on u, per component
  double noise_decay = 1.0;   // multiplied into noise_std after every episode
  double noise_min = 0.0;
  double grad_clip = 0.5;     // global L2 norm per network; 0 = off (openai: 0.5)
  double actor_reg = 1e-3;    // weight of mean(pre-tanh output^2) in the actor loss (openai)
  int episodes = 60000;
  std::uint64_t seed = 1;
  int checkpoint_every = 1000;  // episodes between actor checkpoints
  int threads = 1;              // learner threads (agents are updated in parallel)
  // One minibatch per round for all agents instead of one per agent (openai/maddpg), so
  // the target actors run once per round instead of once per agent: ~15% faster rounds.
  bool shared_batch = false;
  // Weight w of the team's total in each agent's training reward:
  // r_i <- (1 - w) r_i + w * (sum of r_j over i's team). Teams: the UAVs (navigate) or the
  // pursuers, and the targets. The paper trains navigate on the cluster's total (w = 1).
  double team_reward = 0.0;
  // Train with the collision shield between the actors (with their exploration noise) and
  // the world: `train.shield: true` turns on the mission's `shield:` section (its margin,
  // horizon and contacts) for training; train.shield_margin and train.shield_horizon
  // override the first two. The replay buffer keeps the actors' actions, so the
  // shield is part of the world each agent learns in, as it is when the policy flies.
  shield::Params shield;
  // With the shield in training: this is taken from the training reward of an agent in
  // every step where the shield changed its action, so the actors learn to need it less
  // instead of leaning on it (0: the shield only flies).
  double shield_penalty = 0.0;

  // The mission, with the reward scheme and episode length of this config applied.
  world::MissionParams params;
  std::string config_path;
  std::string config_text;   // the config file as read
  std::string mission_path;
  std::string mission_text;  // the mission file as read
};

// Memory that training with a config needs, estimated before anything is allocated: the
// replay buffer (buffer_size transitions of every agent's obs, next obs, action and reward,
// float32) and the learner (per agent: its minibatch, critic inputs, network work buffers
// for batch_size samples, and parameters with their targets, gradients and Adam moments).
struct MemoryEstimate {
  std::uint64_t replay = 0;   // bytes
  std::uint64_t learner = 0;  // bytes
  std::uint64_t total() const { return replay + learner; }
};
MemoryEstimate estimate_memory(const TrainConfig& c);
// load_train_config refuses a config whose estimate is above this, naming buffer_size (when
// the replay buffer alone is over it) or batch_size, instead of ending in std::bad_alloc.
constexpr std::uint64_t kMaxTrainingBytes = std::uint64_t{4} << 30;  // 4 GiB

// Loads and validates a config file. Throws world::ConfigError.
TrainConfig load_train_config(const std::string& path);
// The keys of a config's `train:` map into c (c.params: the mission's world, to which the
// reward and episode_length keys are applied; c.config_path, c.mission_path set).
void read_train_keys(world::MapReader& train, TrainConfig& c, const world::MissionFile& mission);

}  // namespace swarm::trainer
