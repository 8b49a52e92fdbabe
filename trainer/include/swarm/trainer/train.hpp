// The training loop: plays episodes with exploration noise, stores joint transitions,
// runs a learning round every `update_every` env steps, and writes the per-episode CSV
// and the actor model files.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "swarm/policy/actor.hpp"
#include "swarm/trainer/config.hpp"
#include "swarm/trainer/learner.hpp"

namespace swarm::trainer {

struct TrainOptions {
  std::string out_dir = "runs/train";
  std::string git_commit = "unknown";
  bool progress_tty = false;  // a live progress line (\r) on stderr
  int log_percent = 5;        // otherwise: a plain stderr line every this % of episodes
  bool quiet = false;         // no progress output at all (tests)
};

struct TrainResult {
  int episodes = 0;
  long long env_steps = 0;
  long long learning_rounds = 0;
  double wall_s = 0.0;
  double learn_s = 0.0;        // time inside learning rounds
  double final_noise_std = 0.0;
  std::uint64_t shield_interventions = 0;  // actions the shield changed (train.shield)
};

// Seeding: episode e resets the world with Rng(world::episode_seed(config.seed, e));
// exploration noise and network initialisation use their own streams of config.seed.
TrainResult train(const TrainConfig& config, const TrainOptions& options);

// What a training run starts from, printed before it: the mean literature-scale R of the
// random and no-op policies on `episodes` episodes of the config's world (episodes 0.. of
// config.seed by the seed rule, as `swarm-trainer eval --policy random|noop --seed S`
// plays them; with the shield when train.shield), and when learning starts: the first
// learning round comes at the first env step k >= warmup with k % update_every == 0.
struct TrainBaselines {
  int episodes = 0;
  double random_R = 0.0, noop_R = 0.0;
  long long first_learning_step = 0;  // env step k above (1-based)
  int first_learning_episode = 0;     // the episode (1-based) that holds it; > config.episodes: none
};
TrainBaselines train_baselines(const TrainConfig& config, int episodes);

// One model file's content for agent i of a learner. example_obs: a real observation.
policy::Actor make_model(const TrainConfig& config, const Learner& learner, int agent,
                         const std::vector<float>& example_obs, const std::string& git_commit);
// Writes DIR/agent<i>.actor (policy::model_path) for every agent, each written to a temp
// file and renamed.
void save_models(const TrainConfig& config, const Learner& learner, const std::vector<float>& example_obs_all,
                 const std::string& dir, const std::string& git_commit);

// Seed offsets of the trainers' random streams (episode resets use world::episode_seed()):
// the exploration noise and the network initialisation, per-agent and shared alike.
constexpr std::uint64_t kNoiseStream = 0x6e6f697365ULL;  // "noise"
constexpr std::uint64_t kInitStream = 0x696e6974ULL;     // "init"

// A duration for progress lines: "4m07s", "1h12m".
std::string format_duration(double seconds);

// train.svg: `values` per episode (e.g. the return R) as the mean over bins of about 1/200 of
// the run with a min-max band, so a 60,000-episode curve stays readable; `name` labels the
// series. Nothing is written for no values.
void write_reward_curve(const std::string& path, const std::vector<double>& values, const std::string& name,
                        const std::string& title, const std::string& ylabel);

// Training rewards from the world's per-agent rewards r: out_i = (1 - w) r_i + w * (sum of
// r_j over agent i's team), where the teams are the UAVs or pursuers, and the targets.
void mix_team_rewards(const world::MissionParams& p, double w, const double* r, float* out);

}  // namespace swarm::trainer
