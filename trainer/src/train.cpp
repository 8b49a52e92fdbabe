#include "swarm/trainer/train.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <limits>
#include <memory>
#include <stdexcept>

#include "swarm/plot/svg.hpp"
#include "swarm/trainer/replay.hpp"
#include "swarm/trainer/rollout.hpp"
#include "swarm/world/episode.hpp"
#include "swarm/world/world.hpp"

namespace swarm::trainer {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}


// DIR/train.csv: a header, then one row per episode; flushed about once a second so a
// crash loses little.
class TrainCsv {
 public:
  TrainCsv(const std::string& out_dir, int num_agents) {
    path_ = (std::filesystem::path(out_dir) / "train.csv").string();
    f_ = std::fopen(path_.c_str(), "w");
    if (f_ == nullptr) throw std::runtime_error(path_ + ": cannot open for writing");
    std::fputs("episode", f_);
    for (int i = 0; i < num_agents; ++i) std::fprintf(f_, ",reward_%d", i);
    std::fputs(",R,uav_collisions,obstacle_contacts,captures,landmarks_occupied,wall_s\n", f_);
    last_flush_ = Clock::now();
  }
  ~TrainCsv() {
    if (f_ != nullptr) std::fclose(f_);
  }
  TrainCsv(const TrainCsv&) = delete;
  TrainCsv& operator=(const TrainCsv&) = delete;

  void row(int episode, const world::EpisodeMetrics& m, double wall_s) {
    std::fprintf(f_, "%d", episode);
    for (double r : m.returns) std::fprintf(f_, ",%.6g", r);
    std::fprintf(f_, ",%.6g,%d,%d,%d,%d,%.3f\n", m.R, m.collisions, m.obstacle_contacts, m.captures,
                 m.landmarks_occupied, wall_s);
    const auto now = Clock::now();
    if (now - last_flush_ > std::chrono::seconds(1)) {
      std::fflush(f_);
      last_flush_ = now;
    }
  }
  void close() {
    const int rc = std::fclose(f_);
    f_ = nullptr;
    if (rc != 0) throw std::runtime_error(path_ + ": write failed");
  }

 private:
  std::string path_;
  std::FILE* f_ = nullptr;
  Clock::time_point last_flush_;
};

// The progress line on stderr: running means over the last kWindow episodes, live (\r)
// on a terminal, else a plain line every log_percent % of the episodes.
class Progress {
 public:
  Progress(const TrainConfig& config, const TrainOptions& options, Clock::time_point t0)
      : episodes_(config.episodes),
        options_(options),
        last_line_(t0),
        log_every_(std::max(1, config.episodes * std::max(1, options.log_percent) / 100)) {}

  void episode_done(int ep, const world::EpisodeMetrics& m, double noise, double wall) {
    double reward_sum = 0.0;
    for (double r : m.returns) reward_sum += r;
    push(R_, m.R);
    push(reward_, reward_sum);
    push(collisions_, m.collisions);
    push(captures_, m.captures);
    if (options_.quiet) return;
    const double eps = (ep + 1) / std::max(wall, 1e-9);
    // The ETA counts from the first learning round: warm-up episodes (no learning) are much
    // faster and would make it far too short. Unknown until an episode after it has ended.
    const bool learning = learn_ep_ >= 0 && ep > learn_ep_ && wall > learn_wall_;
    const double learn_eps = learning ? (ep - learn_ep_) / (wall - learn_wall_) : 0.0;
    const std::string eta_text =
        learning ? format_duration((episodes_ - ep - 1) / std::max(learn_eps, 1e-9))
                 : std::string("after warm-up");
    char line[256];
    std::snprintf(line, sizeof line,
                  "episode %d/%d  %.0f ep/s  ETA %s  R(100) %.1f  reward(100) %.2f  collisions(100) %.2f%s  noise %.3f",
                  ep + 1, episodes_, eps, eta_text.c_str(), mean(R_), mean(reward_),
                  mean(collisions_), captures_text().c_str(), noise);
    const bool last = ep + 1 == episodes_;
    if (options_.progress_tty) {
      const auto now = Clock::now();
      if (now - last_line_ > std::chrono::milliseconds(250) || last) {
        std::fprintf(stderr, "\r%s\x1b[K", line);
        last_line_ = now;
      }
    } else if (ep + 1 >= next_log_ || last) {
      std::fprintf(stderr, "%s\n", line);
      next_log_ = ep + 1 + log_every_;
    }
  }
  // The episode ep, ending at wall s, held the first learning round.
  void learning_started(int ep, double wall) {
    if (learn_ep_ < 0) {
      learn_ep_ = ep;
      learn_wall_ = wall;
    }
  }
  void finish() const {
    if (!options_.quiet && options_.progress_tty) std::fputc('\n', stderr);
  }

 private:
  static constexpr std::size_t kWindow = 100;
  static void push(std::deque<double>& d, double x) {
    d.push_back(x);
    if (d.size() > kWindow) d.pop_front();
  }
  static double mean(const std::deque<double>& d) {
    double s = 0.0;
    for (double x : d) s += x;
    return d.empty() ? 0.0 : s / static_cast<double>(d.size());
  }
  std::string captures_text() const {
    if (captures_.empty() || mean(captures_) == 0.0) return "";
    char buf[48];
    std::snprintf(buf, sizeof buf, "  captures(100) %.2f", mean(captures_));
    return buf;
  }

  int episodes_;
  const TrainOptions& options_;
  Clock::time_point last_line_;
  int log_every_;
  int next_log_ = 0;
  int learn_ep_ = -1;
  double learn_wall_ = 0.0;
  std::deque<double> R_, reward_, collisions_, captures_;
};

// Plays training episodes: exploration noise on the actors' actions, every transition
// stored, a learning round every update_every env steps once the buffer holds warmup
// transitions. Everything is allocated in the constructor.
class EpisodePlayer {
 public:
  EpisodePlayer(const TrainConfig& config, Learner& learner, ReplayBuffer& buffer)
      : config_(config),
        p_(config.params),
        n_(world::num_agents(p_)),
        learner_(learner),
        buffer_(buffer),
        noise_rng_(config.seed ^ kNoiseStream),
        obs_(static_cast<std::size_t>(learner.obs_total())),
        next_obs_(obs_.size()),
        act_(static_cast<std::size_t>(n_ * world::kActDim)),
        rew_(static_cast<std::size_t>(n_)),
        r_(static_cast<std::size_t>(n_)),
        u_(static_cast<std::size_t>(n_)),
        proposed_(u_.size()) {
    if (config.shield.enabled) shield_ = std::make_unique<shield::TeamShield>(p_, config.shield);
    metrics_.start(n_);
  }

  // Episode ep (reset by the seed rule) with exploration noise of std `noise`.
  const world::EpisodeMetrics& play(int ep, double noise, TrainResult& res) {
    world::Rng env_rng(world::episode_seed(config_.seed, static_cast<std::uint64_t>(ep)));
    world::State s = world::reset(p_, env_rng);
    world::observe_all(p_, s, obs_);
    if (ep == 0) first_obs_ = obs_;
    metrics_.start(n_);
    if (shield_) shield_->reset();
    for (int t = 1; t <= p_.episode_length; ++t) {
      noisy_actions(noise);
      // The buffer keeps act_, what the actors chose; the world flies what the shield lets through.
      if (shield_) {
        proposed_ = u_;
        res.shield_interventions += static_cast<std::uint64_t>(shield_->apply(s, u_.data()));
      }
      world::step(p_, s, u_.data());
      world::observe_all(p_, s, next_obs_);
      world::rewards(p_, s, r_.data());
      mix_team_rewards(p_, config_.team_reward, r_.data(), rew_.data());
      if (shield_ && config_.shield_penalty > 0.0) {
        for (int i = 0; i < n_; ++i) {  // the shield returns a safe action unchanged, bit for bit
          const auto k = static_cast<std::size_t>(i);
          if (u_[k].x != proposed_[k].x || u_[k].y != proposed_[k].y) {
            rew_[k] -= static_cast<float>(config_.shield_penalty);
          }
        }
      }
      metrics_.add(t, world::metrics(p_, s), r_.data());
      buffer_.add(obs_.data(), act_.data(), rew_.data(), next_obs_.data());
      obs_.swap(next_obs_);
      ++res.env_steps;
      if (buffer_.size() >= config_.warmup && res.env_steps % config_.update_every == 0) {
        const auto tl = Clock::now();
        learner_.update(buffer_);
        res.learn_s += seconds_since(tl);
        ++res.learning_rounds;
      }
    }
    return metrics_;
  }
  // Every agent's observation at the reset of episode 0 (the models' examples).
  const std::vector<float>& first_obs() const { return first_obs_; }

 private:
  void noisy_actions(double noise) {
    const int a = world::kActDim;
    for (int i = 0; i < n_; ++i) {
      float* ai = act_.data() + a * i;
      learner_.act(i, obs_.data() + learner_.obs_offset(i), ai);
      for (int k = 0; k < a; ++k) {
        const double x = ai[k] + noise * noise_rng_.normal();
        ai[k] = static_cast<float>(std::clamp(x, -1.0, 1.0));
      }
      u_[i] = {static_cast<double>(ai[0]), static_cast<double>(ai[1])};
    }
  }

  const TrainConfig& config_;
  const world::MissionParams& p_;
  const int n_;
  Learner& learner_;
  ReplayBuffer& buffer_;
  world::Rng noise_rng_;
  std::vector<float> obs_, next_obs_, first_obs_, act_, rew_;
  std::vector<double> r_;
  std::vector<world::Vec2> u_, proposed_;
  world::EpisodeMetrics metrics_;
  std::unique_ptr<shield::TeamShield> shield_;
};

}  // namespace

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

void write_reward_curve(const std::string& path, const std::vector<double>& R, const std::string& name,
                        const std::string& title, const std::string& ylabel) {
  if (R.empty()) return;
  const std::size_t bin = std::max<std::size_t>(1, R.size() / 200);
  plot::Series s;
  s.name = name + " (mean of " + std::to_string(bin) + " episodes)";
  for (std::size_t k = 0; k < R.size(); k += bin) {
    const std::size_t end = std::min(R.size(), k + bin);
    double sum = 0.0, lo = R[k], hi = R[k];
    for (std::size_t i = k; i < end; ++i) {
      sum += R[i];
      lo = std::min(lo, R[i]);
      hi = std::max(hi, R[i]);
    }
    s.x.push_back(static_cast<double>(end));
    s.mean.push_back(sum / static_cast<double>(end - k));
    s.lo.push_back(lo);
    s.hi.push_back(hi);
  }
  plot::write_line_plot_svg(path, title, "episode", ylabel, {s});
}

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
  m.obs_layout = world::obs_layout(config.params, agent);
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
    policy::save_actor(policy::model_path(dir, i), make_model(config, learner, i, obs, git_commit));
  }
}

TrainBaselines train_baselines(const TrainConfig& config, int episodes) {
  const world::MissionParams& p = config.params;
  TrainBaselines b;
  b.episodes = episodes;
  std::unique_ptr<shield::TeamShield> shield;
  if (config.shield.enabled) shield = std::make_unique<shield::TeamShield>(p, config.shield);
  for (PolicyKind kind : {PolicyKind::kRandom, PolicyKind::kNoop}) {
    JointPolicy policy(kind);
    double sum = 0.0;
    for (int e = 0; e < episodes; ++e) {
      sum += rollout_episode(p, policy, config.seed, static_cast<std::uint64_t>(e), {}, shield.get()).R;
    }
    (kind == PolicyKind::kRandom ? b.random_R : b.noop_R) = sum / std::max(1, episodes);
  }
  const long long every = std::max(1, config.update_every);
  const long long warmup = std::max<long long>(1, config.warmup);
  b.first_learning_step = (warmup + every - 1) / every * every;
  const long long steps = std::max(1, p.episode_length);
  b.first_learning_episode = static_cast<int>(
      std::min<long long>((b.first_learning_step + steps - 1) / steps, std::numeric_limits<int>::max()));
  return b;
}

TrainResult train(const TrainConfig& config, const TrainOptions& options) {
  const world::MissionParams& p = config.params;
  world::validate(p);
  const int n = world::num_agents(p);
  std::vector<int> dims;
  for (int i = 0; i < n; ++i) dims.push_back(world::obs_dim(p, i));

  // Configure: everything the loop needs is allocated here.
  Learner learner(config, dims, config.seed ^ kInitStream);
  ReplayBuffer buffer(config.buffer_size, n, learner.obs_total(), world::kActDim);
  EpisodePlayer player(config, learner, buffer);
  std::filesystem::create_directories(options.out_dir);
  TrainCsv csv(options.out_dir, n);
  const auto t0 = Clock::now();
  Progress progress(config, options, t0);

  TrainResult res;
  double noise = config.noise_std;
  std::vector<double> curve_R;
  curve_R.reserve(static_cast<std::size_t>(config.episodes));
  for (int ep = 0; ep < config.episodes; ++ep) {
    const world::EpisodeMetrics& m = player.play(ep, noise, res);
    curve_R.push_back(m.R);
    noise = std::max(config.noise_min, noise * config.noise_decay);
    const double wall = seconds_since(t0);
    csv.row(ep, m, wall);
    if ((ep + 1) % config.checkpoint_every == 0 && ep + 1 < config.episodes) {
      save_models(config, learner, player.first_obs(), options.out_dir, options.git_commit);
    }
    if (res.learning_rounds > 0) progress.learning_started(ep, wall);
    progress.episode_done(ep, m, noise, wall);
  }
  progress.finish();
  csv.close();
  write_reward_curve((std::filesystem::path(options.out_dir) / "train.svg").string(), curve_R, "R",
                     "training reward, " + std::string(world::to_string(config.params.mission)) + ", " +
                         to_string(config.algorithm),
                     "return R");
  save_models(config, learner, player.first_obs(), options.out_dir, options.git_commit);
  res.episodes = config.episodes;
  res.wall_s = seconds_since(t0);
  res.final_noise_std = noise;
  return res;
}

}  // namespace swarm::trainer
