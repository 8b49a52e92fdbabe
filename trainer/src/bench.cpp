#include "swarm/trainer/bench.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "swarm/policy/actor.hpp"
#include "swarm/trainer/config.hpp"
#include "swarm/trainer/learner.hpp"
#include "swarm/trainer/replay.hpp"
#include "swarm/trainer/shared.hpp"
#include "swarm/trainer/train.hpp"
#include "swarm/world/world.hpp"

namespace swarm::trainer {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

TrainConfig navigate_defaults(int hidden, int threads) {
  TrainConfig c;
  c.params = world::default_params(world::Mission::kNavigate);
  c.actor_hidden = {hidden, hidden};
  c.critic_hidden = {hidden, hidden};
  c.threads = threads;
  c.warmup = c.batch_size * c.params.episode_length;
  return c;
}

// World alone: reset, step, observe, rewards, metrics with random u.
double world_steps_per_s() {
  const world::MissionParams p = world::default_params(world::Mission::kNavigate);
  world::Rng rng(1);
  std::vector<world::Vec2> u(3);
  std::vector<float> obs;
  std::vector<double> r(3);
  const int episodes = 40000;
  double sink = 0.0;
  const auto t0 = Clock::now();
  for (int e = 0; e < episodes; ++e) {
    world::State s = world::reset(p, rng);
    for (int t = 0; t < p.episode_length; ++t) {
      for (auto& x : u) x = {rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)};
      world::step(p, s, u.data());
      world::observe_all(p, s, obs);
      world::rewards(p, s, r.data());
      sink += world::metrics(p, s).literature_reward;
    }
  }
  const double dt = seconds_since(t0);
  if (sink == 1.2345) std::puts("");  // keeps the loop from being optimised away
  return episodes * p.episode_length / dt;
}

// Milliseconds per learning round (every agent: one critic and one actor step at batch 1024).
double round_ms(int hidden, int threads, int rounds, bool shared) {
  TrainConfig c = navigate_defaults(hidden, threads);
  c.shared_batch = shared;
  std::vector<int> dims;
  for (int i = 0; i < world::num_agents(c.params); ++i) dims.push_back(world::obs_dim(c.params, i));
  Learner learner(c, dims, 7);
  const int n = learner.num_agents();
  // A full buffer, as in most of a real run (its size decides the cache misses of sampling);
  // 1000 distinct random transitions repeated, so filling it is quick.
  ReplayBuffer buffer(c.buffer_size, n, learner.obs_total(), world::kActDim);
  world::Rng rng(3);
  const int kDistinct = 1000;
  const int rows = 2 * learner.obs_total() + 3 * n;
  Matrix pool(rows, kDistinct);
  for (int j = 0; j < kDistinct; ++j)
    for (int i = 0; i < rows; ++i) pool(i, j) = static_cast<float>(rng.uniform(-1.0, 1.0));
  for (int k = 0; k < buffer.capacity(); ++k) {
    const float* col = pool.col(k % kDistinct).data();
    buffer.add(col, col + learner.obs_total(), col + learner.obs_total() + 2 * n,
               col + learner.obs_total() + 3 * n);
  }
  learner.update(buffer);  // warm caches
  const auto t0 = Clock::now();
  for (int k = 0; k < rounds; ++k) learner.update(buffer);
  return seconds_since(t0) * 1e3 / rounds;
}

// Milliseconds per learning round of the shared actor (shared.hpp) at N agents: one critic
// and one actor step on ceil(1024 / N) joint transitions (about 1024 single-UAV samples),
// with the networks of config/train/navigate_shared.yaml (actor 2x64, critic head 2x128,
// embedding 64, the 47-float local observation), from a buffer of 1000 distinct random
// transitions.
double shared_round_ms(int n, int rounds) {
  TrainConfig c;
  c.algorithm = Algorithm::kImproved;
  c.actor_hidden = {64, 64};
  c.critic_hidden = {128, 128};
  const int d = 4 + 5 * 5 + 3 * 6;
  SharedLearner learner(c, d, 64, 7);
  learner.set_agents(n);
  ReplayBuffer buffer(1000, n, n * d, world::kActDim);
  world::Rng rng(3);
  std::vector<float> col(static_cast<std::size_t>(learner.batch_rows()));
  for (int k = 0; k < buffer.capacity(); ++k) {
    for (float& x : col) x = static_cast<float>(rng.uniform(-1.0, 1.0));
    buffer.add(col.data(), col.data() + n * d, col.data() + n * (d + 2), col.data() + n * (d + 3));
  }
  learner.update(buffer);  // warm caches
  const auto t0 = Clock::now();
  for (int k = 0; k < rounds; ++k) learner.update(buffer);
  return seconds_since(t0) * 1e3 / rounds;
}

// Microseconds per UAV of what each UAV's step computes to act: the local observation (the
// nearest-neighbour search over N UAVs and N landmarks) and the shared actor's forward pass
// (2x64, as shipped), over `states` random states of a navigate world of N UAVs.
double shared_inference_us(int n, int states) {
  world::MissionParams p = world::default_params(world::Mission::kNavigate);
  p.num_uavs = p.num_landmarks = n;
  p.agent_spawn = p.landmark_spawn = std::sqrt(n / 3.0);
  p.observation = {world::ObservationKind::kLocal, 5, 6, 3.0};
  policy::ActorMeta meta;
  meta.mission = "navigate";
  meta.role = policy::kSharedRole;
  meta.num_agents = n;
  meta.obs_dim = world::obs_dim(p, 0);
  meta.obs_layout = world::obs_layout(p, 0);
  meta.mission_config = world::mission_yaml(p, "bench");
  const policy::Actor actor = policy::make_actor(meta, {64, 64}, 5);
  policy::ActorRunner runner(actor);
  world::Rng rng(11);
  std::vector<float> obs(static_cast<std::size_t>(meta.obs_dim));
  float u[2];
  double sink = 0.0, total = 0.0;
  for (int k = 0; k < states; ++k) {
    const world::State s = world::reset(p, rng);
    const world::AgentsView view{s.p.data(), s.v.data(), s.fixed.data()};
    const auto t0 = Clock::now();
    for (int i = 0; i < n; ++i) {
      world::observe(p, i, view, obs.data());
      runner.run(obs.data(), u);
      sink += u[0];
    }
    total += seconds_since(t0);
  }
  if (sink == 1.2345) std::puts("");  // keeps the loop from being optimised away
  return total * 1e6 / (static_cast<double>(states) * n);
}

}  // namespace

int run_bench(const BenchOptions& o) {
  std::printf("swarm-trainer bench (navigate, 3 agents, batch 1024, %d learner thread%s)\n", o.threads,
              o.threads == 1 ? "" : "s");
  const double wsps = world_steps_per_s();
  std::printf("  world alone (step+observe+rewards+metrics): %.0f env steps/s\n", wsps);

  // The acting loop as train() runs it (2x64 actors, noise, replay), without learning.
  std::string dir = o.tmp_dir;
  if (dir.empty()) {
    dir = (std::filesystem::temp_directory_path() / ("swarm-bench-" + std::to_string(::getpid()))).string();
  }
  TrainConfig loop = navigate_defaults(64, 1);
  loop.episodes = o.loop_episodes;
  loop.warmup = 100000000;  // never learn
  loop.checkpoint_every = 100000000;
  TrainOptions topt;
  topt.out_dir = dir;
  topt.quiet = true;
  const TrainResult tr = train(loop, topt);
  std::filesystem::remove_all(dir);
  const double loop_sps = tr.env_steps / tr.wall_s;
  std::printf("  training loop without learning (2x64 actors): %.0f env steps/s\n", loop_sps);

  double ms[2][2];  // [hidden 64, 128][per-agent, shared minibatch]
  for (int h = 0; h < 2; ++h) {
    for (int sh = 0; sh < 2; ++sh) {
      ms[h][sh] = round_ms(h == 0 ? 64 : 128, o.threads, o.rounds, sh == 1);
      std::printf("  learning round, 3 agents, batch 1024, 2x%d, %s: %.2f ms\n", h == 0 ? 64 : 128,
                  sh == 1 ? "shared minibatch  " : "minibatch per agent", ms[h][sh]);
    }
  }
  for (int n : {3, 30, 100}) {
    std::printf("  inference per UAV, shared actor 2x64 with its local observation (nearest-neighbour search), N = %d: %.2f us\n",
                n, shared_inference_us(n, 2000));
  }
  for (int n : {3, 6, 30, 100}) {
    std::printf("  learning round, shared actor 2x64 and pooled critic 2x128 (embed 64), N = %d, ~1024 samples: %.2f ms\n",
                n, shared_round_ms(n, o.rounds));
  }
  // openai settings: 60,000 episodes x 25 steps; a round every 100 steps after the
  // 25,600-transition warm-up.
  const double steps = 60000.0 * 25.0;
  const double rounds = (steps - 1024.0 * 25.0) / 100.0;
  for (int h = 0; h < 2; ++h) {
    for (int sh = 0; sh < 2; ++sh) {
      const double t = steps / loop_sps + rounds * ms[h][sh] / 1e3;
      std::printf("  projected 60,000-episode navigate run, 2x%d, %s: %.0f s (%.1f min)\n", h == 0 ? 64 : 128,
                  sh == 1 ? "shared minibatch  " : "minibatch per agent", t, t / 60.0);
    }
  }

  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  std::printf("  peak memory of this bench (max RSS): %.1f MiB\n", ru.ru_maxrss / 1024.0);
  // A full run fills the whole buffer: one float per row per transition.
  const double buffer_mib = 1e6 * (2 * 54 + 3 * 3) * 4.0 / (1024.0 * 1024.0);
  std::printf("  replay buffer of a full navigate run (1e6 transitions): %.0f MiB\n", buffer_mib);
  return 0;
}

}  // namespace swarm::trainer
