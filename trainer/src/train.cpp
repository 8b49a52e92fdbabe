#include "swarm/trainer/train.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <stdexcept>

#include "swarm/trainer/replay.hpp"
#include "swarm/trainer/rollout.hpp"
#include "swarm/world/world.hpp"

namespace swarm::trainer {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string format_duration(double s) {
  char buf[32];
  const long long t = static_cast<long long>(s + 0.5);
  if (t >= 3600) {
    std::snprintf(buf, sizeof buf, "%lldh%02lldm", t / 3600, (t / 60) % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%lldm%02llds", t / 60, t % 60);
  }
  return buf;
}

// Running means over the last kWindow episodes, for the progress line.
constexpr std::size_t kWindow = 100;
struct Recent {
  std::deque<double> R, reward, collisions, captures;
  void push(double r, double rew, double col, double cap) {
    R.push_back(r);
    reward.push_back(rew);
    collisions.push_back(col);
    captures.push_back(cap);
    if (R.size() > kWindow) {
      R.pop_front();
      reward.pop_front();
      collisions.pop_front();
      captures.pop_front();
    }
  }
  static double mean(const std::deque<double>& d) {
    double s = 0.0;
    for (double x : d) s += x;
    return d.empty() ? 0.0 : s / static_cast<double>(d.size());
  }
};

// Seed offsets of the trainer's random streams (episode resets use episode_seed()).
constexpr std::uint64_t kNoiseStream = 0x6e6f697365ULL;  // "noise"
constexpr std::uint64_t kInitStream = 0x696e6974ULL;     // "init"

std::string captures_text(const Recent& r) {
  if (r.captures.empty() || Recent::mean(r.captures) == 0.0) return "";
  char buf[48];
  std::snprintf(buf, sizeof buf, "  captures(100) %.2f", Recent::mean(r.captures));
  return buf;
}

}  // namespace

void mix_team_rewards(const world::MissionParams& p, double w, const double* r, float* out) {
  const int n = world::num_agents(p);
  double team_total[2] = {0.0, 0.0};  // [UAVs or pursuers, targets]
  auto team = [&](int i) { return world::role_of(p, i) == world::Role::kTarget ? 1 : 0; };
  for (int i = 0; i < n; ++i) team_total[team(i)] += r[i];
  for (int i = 0; i < n; ++i) {
    // w = 0 passes r_i through untouched, even when another agent's reward is not finite.
    out[i] = static_cast<float>(w == 0.0 ? r[i] : (1.0 - w) * r[i] + w * team_total[team(i)]);
  }
}

std::string obs_layout(const world::MissionParams& p, int agent) {
  const int n = world::num_agents(p);
  const int f = world::num_fixed(p);
  std::string s = "v2,p2,";
  if (p.mission == world::Mission::kNavigate) {
    s += "rel_landmarks" + std::to_string(2 * f) + ",rel_others" + std::to_string(2 * (n - 1)) + ",comm" +
         std::to_string(2 * (n - 1));
  } else {
    s += "rel_obstacles" + std::to_string(2 * f) + ",rel_others" + std::to_string(2 * (n - 1));
    const int other_targets = p.num_targets - (world::role_of(p, agent) == world::Role::kTarget ? 1 : 0);
    if (other_targets > 0) s += ",v_targets" + std::to_string(2 * other_targets);
  }
  return s;
}

std::string model_path(const std::string& dir, int agent) {
  return (std::filesystem::path(dir) / ("agent" + std::to_string(agent) + ".actor")).string();
}

policy::Actor make_model(const TrainConfig& config, const Learner& learner, int agent,
                         const std::vector<float>& example_obs, const std::string& git_commit) {
  policy::Actor a;
  policy::ActorMeta& m = a.meta;
  m.mission = world::to_string(config.params.mission);
  m.role = world::to_string(world::role_of(config.params, agent));
  m.agent_index = agent;
  m.num_agents = world::num_agents(config.params);
  m.obs_dim = world::obs_dim(config.params, agent);
  m.act_dim = world::kActDim;
  m.obs_layout = obs_layout(config.params, agent);
  m.algorithm = to_string(config.algorithm);
  m.train_config = config.config_text;
  // The world as trained: the mission file with this config's overrides applied.
  m.mission_config = world::mission_yaml(
      config.params, "The world this model was trained in (written by swarm-trainer from the\n"
                     "mission file with the training config's overrides applied).");
  m.git_commit = git_commit;
  a.layers = learner.actor(agent).to_layers();
  // Examples that exercise the network: the real observation and inputs made from it.
  policy::choose_examples(a, example_obs, policy::kDefaultExamples,
                          config.seed * 1000003ULL + static_cast<std::uint64_t>(agent));
  return a;
}

void save_models(const TrainConfig& config, const Learner& learner, const std::vector<float>& example_obs_all,
                 const std::string& dir, const std::string& git_commit) {
  std::filesystem::create_directories(dir);
  for (int i = 0; i < learner.num_agents(); ++i) {
    const auto first = example_obs_all.begin() + learner.obs_offset(i);
    const std::vector<float> obs(first, first + learner.obs_dim(i));
    policy::save_actor(model_path(dir, i), make_model(config, learner, i, obs, git_commit));
  }
}

TrainResult train(const TrainConfig& config, const TrainOptions& options) {
  const world::MissionParams& p = config.params;
  world::validate(p);
  const int n = world::num_agents(p);
  const int a = world::kActDim;
  std::vector<int> dims;
  for (int i = 0; i < n; ++i) dims.push_back(world::obs_dim(p, i));

  // Configure: everything the loop needs is allocated here.
  Learner learner(config, dims, config.seed ^ kInitStream);
  ReplayBuffer buffer(config.buffer_size, n, learner.obs_total(), a);
  world::Rng noise_rng(config.seed ^ kNoiseStream);
  std::vector<float> obs(static_cast<std::size_t>(learner.obs_total()));
  std::vector<float> next_obs(obs.size()), example_obs;
  std::vector<float> act(static_cast<std::size_t>(n * a)), rew(static_cast<std::size_t>(n));
  std::vector<double> r(static_cast<std::size_t>(n)), ep_reward(static_cast<std::size_t>(n));
  std::vector<world::Vec2> u(static_cast<std::size_t>(n));

  std::filesystem::create_directories(options.out_dir);
  const std::string csv_path = (std::filesystem::path(options.out_dir) / "train.csv").string();
  std::FILE* csv = std::fopen(csv_path.c_str(), "w");
  if (csv == nullptr) throw std::runtime_error(csv_path + ": cannot open for writing");
  std::fputs("episode", csv);
  for (int i = 0; i < n; ++i) std::fprintf(csv, ",reward_%d", i);
  std::fputs(",R,uav_collisions,obstacle_contacts,captures,landmarks_occupied,wall_s\n", csv);

  TrainResult res;
  Recent recent;
  double noise = config.noise_std;
  const auto t0 = Clock::now();
  auto last_flush = t0, last_progress = t0;
  long long steps = 0;
  int next_log = 0;
  const int log_every = std::max(1, config.episodes * std::max(1, options.log_percent) / 100);

  for (int ep = 0; ep < config.episodes; ++ep) {
    world::Rng env_rng(episode_seed(config.seed, static_cast<std::uint64_t>(ep)));
    world::State s = world::reset(p, env_rng);
    world::observe_all(p, s, obs);
    if (ep == 0) example_obs = obs;
    std::fill(ep_reward.begin(), ep_reward.end(), 0.0);
    double R = 0.0;
    int collisions = 0, contacts = 0, captures = 0;
    world::StepMetrics m;
    for (int t = 0; t < p.episode_length; ++t) {
      for (int i = 0; i < n; ++i) {
        float* ai = act.data() + a * i;
        learner.act(i, obs.data() + learner.obs_offset(i), ai);
        for (int k = 0; k < a; ++k) {
          const double x = ai[k] + noise * noise_rng.normal();
          ai[k] = static_cast<float>(std::clamp(x, -1.0, 1.0));
        }
        u[i] = {static_cast<double>(ai[0]), static_cast<double>(ai[1])};
      }
      world::step(p, s, u.data());
      world::observe_all(p, s, next_obs);
      world::rewards(p, s, r.data());
      mix_team_rewards(p, config.team_reward, r.data(), rew.data());
      for (int i = 0; i < n; ++i) ep_reward[i] += r[i];
      m = world::metrics(p, s);
      R += m.literature_reward;
      collisions += m.uav_collisions;
      contacts += m.obstacle_contacts;
      captures += m.captures;
      buffer.add(obs.data(), act.data(), rew.data(), next_obs.data());
      obs.swap(next_obs);
      ++steps;
      if (buffer.size() >= config.warmup && steps % config.update_every == 0) {
        const auto tl = Clock::now();
        learner.update(buffer);
        res.learn_s += seconds_since(tl);
        ++res.learning_rounds;
      }
    }
    noise = std::max(config.noise_min, noise * config.noise_decay);

    const double wall = seconds_since(t0);
    std::fprintf(csv, "%d", ep);
    double reward_sum = 0.0;
    for (int i = 0; i < n; ++i) {
      std::fprintf(csv, ",%.6g", ep_reward[i]);
      reward_sum += ep_reward[i];
    }
    std::fprintf(csv, ",%.6g,%d,%d,%d,%d,%.3f\n", R, collisions, contacts, captures, m.landmarks_occupied, wall);
    recent.push(R, reward_sum, collisions, captures);

    const auto now = Clock::now();
    // Flush about once a second so a crash loses little.
    if (now - last_flush > std::chrono::seconds(1)) {
      std::fflush(csv);
      last_flush = now;
    }
    if ((ep + 1) % config.checkpoint_every == 0 && ep + 1 < config.episodes) {
      save_models(config, learner, example_obs, options.out_dir, options.git_commit);
    }
    if (!options.quiet) {
      const double eps = (ep + 1) / std::max(wall, 1e-9);
      const double eta = (config.episodes - ep - 1) / std::max(eps, 1e-9);
      char line[256];
      std::snprintf(line, sizeof line,
                    "episode %d/%d  %.0f ep/s  ETA %s  R(100) %.1f  reward(100) %.2f  collisions(100) %.2f%s  noise %.3f",
                    ep + 1, config.episodes, eps, format_duration(eta).c_str(), Recent::mean(recent.R),
                    Recent::mean(recent.reward), Recent::mean(recent.collisions), captures_text(recent).c_str(), noise);
      if (options.progress_tty) {
        if (now - last_progress > std::chrono::milliseconds(250) || ep + 1 == config.episodes) {
          std::fprintf(stderr, "\r%s\x1b[K", line);
          last_progress = now;
        }
      } else if (ep + 1 >= next_log || ep + 1 == config.episodes) {
        std::fprintf(stderr, "%s\n", line);
        next_log = ep + 1 + log_every;
      }
    }
  }
  if (!options.quiet && options.progress_tty) std::fputc('\n', stderr);
  std::fclose(csv);
  save_models(config, learner, example_obs, options.out_dir, options.git_commit);
  res.episodes = config.episodes;
  res.env_steps = steps;
  res.wall_s = seconds_since(t0);
  res.final_noise_std = noise;
  return res;
}

}  // namespace swarm::trainer
