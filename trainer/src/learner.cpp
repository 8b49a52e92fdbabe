#include "swarm/trainer/learner.hpp"

#include <atomic>
#include <condition_variable>
#include <mutex>

#include "swarm/world/world.hpp"

namespace swarm::trainer {

// Runs task(ctx, i) for i in [0, n) on the calling thread plus `extra` persistent workers.
// Threads are created once; run() only locks and signals (no allocation).
class WorkerPool {
 public:
  explicit WorkerPool(int extra) {
    for (int t = 0; t < extra; ++t) threads_.emplace_back([this] { loop(); });
  }
  ~WorkerPool() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    for (auto& t : threads_) t.join();
  }

  void run(void (*task)(void*, int), void* ctx, int n) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      task_ = task;
      ctx_ = ctx;
      n_ = n;
      next_.store(0);
      active_ = static_cast<int>(threads_.size());
      ++generation_;
    }
    wake_.notify_all();
    work();
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return active_ == 0; });
  }

 private:
  void work() {
    for (int i = next_.fetch_add(1); i < n_; i = next_.fetch_add(1)) task_(ctx_, i);
  }
  void loop() {
    std::uint64_t seen = 0;
    for (;;) {
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
        if (stop_) return;
        seen = generation_;
      }
      work();
      {
        std::lock_guard<std::mutex> lock(mutex_);
        --active_;
      }
      done_.notify_one();
    }
  }

  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  void (*task_)(void*, int) = nullptr;
  void* ctx_ = nullptr;
  int n_ = 0;
  std::atomic<int> next_{0};
  int active_ = 0;
  std::uint64_t generation_ = 0;
  bool stop_ = false;
};

Learner::Learner(const TrainConfig& config, const std::vector<int>& obs_dims, std::uint64_t seed)
    : config_(config), obs_dim_(obs_dims) {
  const int n = static_cast<int>(obs_dims.size());
  const int a = world::kActDim;
  for (int d : obs_dims) {
    obs_off_.push_back(obs_total_);
    obs_total_ += d;
  }
  world::Rng init_rng(seed);
  const int batch = config.batch_size;
  for (int i = 0; i < n; ++i) {
    auto ag = std::make_unique<Agent>();
    const int critic_in = centralised(config.algorithm) ? obs_total_ + n * a : obs_dims[i] + a;
    ag->actor = Mlp(obs_dims[i], config.actor_hidden, a, Activation::kTanh);
    ag->critic = Mlp(critic_in, config.critic_hidden, 1, Activation::kLinear);
    ag->actor.init(init_rng);
    ag->critic.init(init_rng);
    ag->actor_target = ag->actor.params();
    ag->critic_target = ag->critic.params();
    ag->actor_grad = Vector::Zero(ag->actor.num_params());
    ag->critic_grad = Vector::Zero(ag->critic.num_params());
    ag->actor_opt = Adam(ag->actor.num_params(), config.lr_actor);
    ag->critic_opt = Adam(ag->critic.num_params(), config.lr_critic);
    ag->runner = std::make_unique<MlpRunner>(ag->actor);
    // Each agent samples from its own stream, so results do not depend on the thread count.
    ag->rng.reseed(seed * 1000003ULL + 17ULL * static_cast<std::uint64_t>(i + 1));
    ag->batch.resize(2 * obs_total_ + 3 * n, batch);
    ag->q_in.resize(critic_in, batch);
    ag->tq_in.resize(critic_in, batch);
    ag->y.resize(1, batch);
    ag->dq.resize(1, batch);
    ag->dq_actor = Matrix::Constant(1, batch, -1.0f / static_cast<float>(batch));
    ag->dz.resize(a, batch);
    ag->da.resize(a, batch);
    ag->actor_w.resize(ag->actor, batch);
    ag->critic_w.resize(ag->critic, batch);
    ag->tcritic_w.resize(ag->critic, batch);
    // Runs every agent's target actor: the work depends only on hidden and output sizes,
    // which all actors share.
    ag->tactor_w.resize(ag->actor, batch);
    agents_.push_back(std::move(ag));
  }
  if (config.threads > 1) pool_ = std::make_unique<WorkerPool>(config.threads - 1);
  target_ready_ = std::make_unique<std::atomic<int>[]>(static_cast<std::size_t>(n));
  if (config.shared_batch) {
    shared_rng_.reseed(seed * 1000003ULL);
    shared_batch_.resize(2 * obs_total_ + 3 * n, batch);
    shared_tact_.resize(n * a, batch);
    shared_tactor_w_.resize(agents_[0]->actor, batch);
  }
}

Learner::~Learner() = default;

void Learner::act(int agent, const float* obs, float* u) { agents_[agent]->runner->run(obs, u); }

void Learner::fill_critic_input(int i, const Matrix& batch, Matrix& q_in) const {
  const int a = world::kActDim;
  if (centralised(config_.algorithm)) {
    q_in = batch.topRows(obs_total_ + num_agents() * a);
  } else {
    q_in.topRows(obs_dim_[i]) = batch.middleRows(obs_off_[i], obs_dim_[i]);
    q_in.bottomRows(a) = batch.middleRows(obs_total_ + a * i, a);
  }
}

void Learner::fill_target_input(int i, const Matrix& batch) {
  Agent& ag = *agents_[i];
  const int a = world::kActDim;
  const int next_row = obs_total_ + num_agents() * (a + 1);
  auto target_action = [&](int k) {
    Agent& other = *agents_[k];
    forward(other.actor, other.actor_target, ag.tactor_w, batch.middleRows(next_row + obs_off_[k], obs_dim_[k]));
  };
  if (centralised(config_.algorithm) && use_shared_tact_) {
    ag.tq_in.topRows(obs_total_) = batch.middleRows(next_row, obs_total_);
    ag.tq_in.bottomRows(a * num_agents()) = shared_tact_;
  } else if (centralised(config_.algorithm)) {
    ag.tq_in.topRows(obs_total_) = batch.middleRows(next_row, obs_total_);
    for (int k = 0; k < num_agents(); ++k) {
      target_action(k);
      ag.tq_in.middleRows(obs_total_ + a * k, a) = ag.tactor_w.out();
    }
  } else {
    ag.tq_in.topRows(obs_dim_[i]) = batch.middleRows(next_row + obs_off_[i], obs_dim_[i]);
    target_action(i);
    ag.tq_in.bottomRows(a) = ag.tactor_w.out();
  }
}

// ag.y = r_i + gamma * Q'_i(o', mu'(o')): reads only target networks, so the agents'
// targets can be computed in any order or in parallel with other agents' steps.
void Learner::compute_target(int i, const Matrix& batch) {
  Agent& ag = *agents_[i];
  const int rew_row = obs_total_ + num_agents() * world::kActDim + i;
  fill_target_input(i, batch);
  forward(ag.critic, ag.critic_target, ag.tcritic_w, ag.tq_in);
  // Episodes end by truncation only, so the target always bootstraps (as openai/maddpg).
  ag.y = batch.row(rew_row) + static_cast<float>(config_.gamma) * ag.tcritic_w.out();
}

// Leaves q - y in ag.dq; returns the mean squared TD error.
double Learner::critic_forward_loss(int i, const Matrix& batch, bool have_target) {
  Agent& ag = *agents_[i];
  if (!have_target) compute_target(i, batch);
  fill_critic_input(i, batch, ag.q_in);
  forward(ag.critic, ag.critic_w, ag.q_in);
  ag.dq = ag.critic_w.out() - ag.y;
  return static_cast<double>(ag.dq.squaredNorm()) / static_cast<double>(ag.dq.cols());
}

double Learner::critic_loss(int i, const Matrix& batch) { return critic_forward_loss(i, batch); }

double Learner::critic_step(int i, const Matrix& batch) { return critic_step_impl(i, batch, false); }

double Learner::critic_step_impl(int i, const Matrix& batch, bool have_target) {
  Agent& ag = *agents_[i];
  const double loss = critic_forward_loss(i, batch, have_target);
  ag.dq *= 2.0f / static_cast<float>(ag.dq.cols());  // d(mean (q-y)^2)/dq
  ag.critic_grad.setZero();
  backward_pre(ag.critic, ag.critic.params(), ag.critic_w, ag.q_in, ag.dq, &ag.critic_grad, nullptr);
  clip_by_global_norm(ag.critic_grad, config_.grad_clip);
  ag.critic_opt.step(ag.critic.params(), ag.critic_grad);
  ag.critic_loss = loss;
  return loss;
}

double Learner::actor_gradient(int i, const Matrix& batch, bool with_gradient) {
  Agent& ag = *agents_[i];
  const int a = world::kActDim;
  const int act_row = centralised(config_.algorithm) ? obs_total_ + a * i : obs_dim_[i];
  const auto obs = batch.middleRows(obs_off_[i], obs_dim_[i]);
  forward(ag.actor, ag.actor_w, obs);
  // Q(o, a_1..mu_i(o_i)..a_N): the other agents' actions stay as stored in the buffer.
  fill_critic_input(i, batch, ag.q_in);
  ag.q_in.middleRows(act_row, a) = ag.actor_w.out();
  forward(ag.critic, ag.critic_w, ag.q_in);
  const float b = static_cast<float>(ag.dq_actor.cols());
  const Matrix& z = ag.actor_w.z_out;
  const double loss = -static_cast<double>(ag.critic_w.out().mean()) +
                      config_.actor_reg * static_cast<double>(z.squaredNorm()) / (b * a);
  if (!with_gradient) return loss;
  // dLoss/da_i through the critic (no critic gradient), then through tanh, plus the
  // pre-activation regulariser d(reg * mean z^2)/dz.
  backward_pre(ag.critic, ag.critic.params(), ag.critic_w, ag.q_in, ag.dq_actor, nullptr, &ag.da, act_row, a);
  const Matrix& u = ag.actor_w.out();
  ag.dz = ag.da.array() * (1.0f - u.array().square()) +
          static_cast<float>(2.0 * config_.actor_reg / (b * a)) * z.array();
  ag.actor_grad.setZero();
  backward_pre(ag.actor, ag.actor.params(), ag.actor_w, obs, ag.dz, &ag.actor_grad, nullptr);
  return loss;
}

double Learner::actor_loss(int i, const Matrix& batch) { return actor_gradient(i, batch, false); }

double Learner::actor_step(int i, const Matrix& batch) {
  Agent& ag = *agents_[i];
  const double loss = actor_gradient(i, batch, true);
  clip_by_global_norm(ag.actor_grad, config_.grad_clip);
  ag.actor_opt.step(ag.actor.params(), ag.actor_grad);
  ag.actor_loss = loss;
  return loss;
}

void Learner::update_targets() {
  for (auto& ag : agents_) {
    polyak_update(ag->actor_target, ag->actor.params(), config_.tau);
    polyak_update(ag->critic_target, ag->critic.params(), config_.tau);
  }
}

// Tasks 0..N-1 sample agent t's minibatch and compute its TD target; task N+i waits for
// target i, then takes agent i's critic and actor steps. The pool hands out tasks in index
// order, so every awaited target is already running: with 2 threads and 3 agents this
// keeps both threads busy (~1.8x) where one task per agent would leave one idle (1.5x).
void Learner::run_task(int t, const ReplayBuffer& buffer) {
  const int n = num_agents();
  if (t < n) {
    Agent& ag = *agents_[t];
    buffer.sample(ag.rng, ag.batch);
    compute_target(t, ag.batch);
    target_ready_[t].store(1, std::memory_order_release);
  } else {
    const int i = t - n;
    while (target_ready_[i].load(std::memory_order_acquire) == 0) std::this_thread::yield();
    critic_step_impl(i, agents_[i]->batch, true);
    actor_step(i, agents_[i]->batch);
  }
}

void Learner::step_agent_on_shared(int i) {
  critic_step(i, shared_batch_);
  actor_step(i, shared_batch_);
}

namespace {
struct UpdateCtx {
  Learner* learner;
  const ReplayBuffer* buffer;
  void (*fn)(Learner&, int, const ReplayBuffer&);
};
}  // namespace

void Learner::run_tasks(void (*fn)(Learner&, int, const ReplayBuffer&), const ReplayBuffer& buffer, int count) {
  if (pool_) {
    UpdateCtx ctx{this, &buffer, fn};
    pool_->run([](void* c, int i) {
      auto* x = static_cast<UpdateCtx*>(c);
      x->fn(*x->learner, i, *x->buffer);
    }, &ctx, count);
  } else {
    for (int i = 0; i < count; ++i) fn(*this, i, buffer);
  }
}

void Learner::update(const ReplayBuffer& buffer) {
  if (config_.shared_batch) {
    const int a = world::kActDim;
    const int next_row = obs_total_ + num_agents() * (a + 1);
    for (int k = 0; k < config_.updates_per_round; ++k) {
      buffer.sample(shared_rng_, shared_batch_);
      if (centralised(config_.algorithm)) {
        for (int j = 0; j < num_agents(); ++j) {
          Agent& other = *agents_[j];
          forward(other.actor, other.actor_target, shared_tactor_w_,
                  shared_batch_.middleRows(next_row + obs_off_[j], obs_dim_[j]));
          shared_tact_.middleRows(a * j, a) = shared_tactor_w_.out();
        }
        use_shared_tact_ = true;
      }
      run_tasks([](Learner& l, int i, const ReplayBuffer&) { l.step_agent_on_shared(i); }, buffer, num_agents());
      use_shared_tact_ = false;
    }
  } else {
    for (int k = 0; k < config_.updates_per_round; ++k) {
      for (int i = 0; i < num_agents(); ++i) target_ready_[i].store(0);
      run_tasks([](Learner& l, int t, const ReplayBuffer& b) { l.run_task(t, b); }, buffer, 2 * num_agents());
    }
  }
  // Targets move after every agent has stepped (the paper's step vi), so the agents of
  // one round see the same target networks whatever the order or thread count.
  update_targets();
}

}  // namespace swarm::trainer
