// MADDPG (Lowe et al. 2017) and its independent-learner baseline DDPG, for N agents.
// Each agent has a deterministic actor on its own observation and a critic: over every
// agent's observation and action (centralised, maddpg/improved) or over its own (ddpg).
// Configure (allocate everything) in the constructor; update() never allocates.
#pragma once

#include <atomic>
#include <memory>
#include <thread>
#include <vector>

#include "swarm/trainer/config.hpp"
#include "swarm/trainer/mlp.hpp"
#include "swarm/trainer/optim.hpp"
#include "swarm/trainer/replay.hpp"
#include "swarm/world/rng.hpp"

namespace swarm::trainer {

class WorkerPool;

class Learner {
 public:
  // obs_dims: every agent's observation size. Networks are initialised from `seed`.
  Learner(const TrainConfig& config, const std::vector<int>& obs_dims, std::uint64_t seed);
  ~Learner();
  Learner(const Learner&) = delete;
  Learner& operator=(const Learner&) = delete;

  int num_agents() const { return static_cast<int>(agents_.size()); }
  int obs_total() const { return obs_total_; }
  int obs_offset(int agent) const { return obs_off_[agent]; }
  int obs_dim(int agent) const { return obs_dim_[agent]; }
  // Rows of a replay column (see ReplayBuffer).
  int batch_rows() const { return 2 * obs_total_ + 3 * num_agents(); }

  // The deterministic action of one agent (no noise), act_dim floats in [-1,1].
  void act(int agent, const float* obs, float* u);

  // One learning round: for every agent, updates_per_round times: sample its own minibatch
  // (or, with shared_batch, one minibatch for all agents whose target actions are computed
  // once), one critic step, one actor step; then every target network moves by tau.
  void update(const ReplayBuffer& buffer);

  // The pieces of update(), on a given minibatch (batch_rows() x batch_size). Each returns
  // its loss before the step: critic mean squared TD error; actor -mean Q + reg term.
  double critic_step(int agent, const Matrix& batch);
  double actor_step(int agent, const Matrix& batch);
  // Losses on a batch without a step (for tests).
  double critic_loss(int agent, const Matrix& batch);
  double actor_loss(int agent, const Matrix& batch);
  // The actor loss and its gradient (before clipping), left in actor_grad(agent); no step.
  double actor_gradient(int agent, const Matrix& batch, bool with_gradient = true);
  const Vector& actor_grad(int agent) const { return agents_[agent]->actor_grad; }
  // Mutable parameters, for tests that perturb them.
  Vector& actor_params(int agent) { return agents_[agent]->actor.params(); }
  void update_targets();

  const Mlp& actor(int agent) const { return agents_[agent]->actor; }
  const Mlp& critic(int agent) const { return agents_[agent]->critic; }
  double last_critic_loss(int agent) const { return agents_[agent]->critic_loss; }
  double last_actor_loss(int agent) const { return agents_[agent]->actor_loss; }

 private:
  struct Agent {
    Mlp actor, critic;
    Vector actor_target, critic_target;
    Vector actor_grad, critic_grad;
    Adam actor_opt, critic_opt;
    std::unique_ptr<MlpRunner> runner;
    // Per-agent scratch, so agents can be updated on different threads.
    world::Rng rng;  // minibatch sampling
    Matrix batch, q_in, tq_in, y, dq, dz, da, dq_actor;
    MlpWork actor_w, critic_w, tactor_w, tcritic_w;
    double critic_loss = 0.0, actor_loss = 0.0;
  };

  void fill_critic_input(int agent, const Matrix& batch, Matrix& q_in) const;
  void fill_target_input(int agent, const Matrix& batch);
  void compute_target(int agent, const Matrix& batch);
  double critic_forward_loss(int agent, const Matrix& batch, bool have_target = false);
  double critic_step_impl(int agent, const Matrix& batch, bool have_target);
  void run_task(int task, const ReplayBuffer& buffer);
  void step_agent_on_shared(int agent);
  void run_tasks(void (*fn)(Learner&, int, const ReplayBuffer&), const ReplayBuffer& buffer, int count);

  TrainConfig config_;
  std::vector<int> obs_dim_, obs_off_;
  int obs_total_ = 0;
  std::vector<std::unique_ptr<Agent>> agents_;
  std::unique_ptr<WorkerPool> pool_;
  std::unique_ptr<std::atomic<int>[]> target_ready_;  // per agent: TD target computed this round
  // shared_batch: the round's minibatch and every agent's target action on it (2N x batch).
  world::Rng shared_rng_;
  Matrix shared_batch_, shared_tact_;
  MlpWork shared_tactor_w_;
  bool use_shared_tact_ = false;
};

}  // namespace swarm::trainer
