// The curriculum loop of the shared actor (shared.hpp): stages in order, checkpoints, resume.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "swarm/trainer/shared.hpp"
#include "swarm/trainer/train.hpp"
#include "swarm/world/config.hpp"
#include "swarm/world/episode.hpp"

namespace swarm::trainer {
namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

constexpr char kMagic[8] = {'S', 'W', 'S', 'H', 'C', 'K', 'P', '1'};

volatile std::sig_atomic_t g_stop = 0;
extern "C" void on_stop_signal(int) { g_stop = 1; }

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Everything a resumed run needs besides the learner and the buffer.
struct Progress {
  int stage = 0;           // the stage being played
  int episodes_done = 0;   // in all stages
  int stage_done = 0;      // in this stage
  double noise = 0.0;
  // Per mission of the stage: single-agent transitions stored, update_every periods passed.
  std::vector<long long> transitions, rounds_seen;
  long long learning_rounds = 0;
  double wall_before = 0.0;   // training time of the runs before this one
  std::uint64_t csv_bytes = 0;
  std::vector<double> curve_R;
  std::vector<double> stage_wall;
  world::Rng::Snapshot noise_rng{};  // the exploration noise stream, as written
};

// One mission of a stage: its world, buffer and scratch (allocated here; play() allocates
// only when the learner must be resized for this mission's N, between episodes).
class StagePlayer {
 public:
  // first_episode: the global index of the stage's first episode, whose reset gives the
  // observations the model files' examples are chosen from (the same on a resumed run);
  // share: how many missions the stage's buffer_size is split among.
  StagePlayer(const SharedConfig& c, const world::MissionParams& params, SharedLearner& learner, int first_episode,
              int share)
      : c_(c),
        p_(params),
        n_(world::num_agents(p_)),
        d_(learner.obs_dim()),
        learner_(learner),
        buffer_(std::max(1, c.train.buffer_size / (n_ * share)), n_, n_ * d_, world::kActDim),
        obs_(static_cast<std::size_t>(n_ * d_)),
        next_obs_(obs_.size()),
        act_(static_cast<std::size_t>(n_ * world::kActDim)),
        rew_(static_cast<std::size_t>(n_)),
        r_(static_cast<std::size_t>(n_)),
        u_(static_cast<std::size_t>(n_)) {
    metrics_.start(n_);
    world::Rng rng(world::episode_seed(c_.train.seed, static_cast<std::uint64_t>(first_episode)));
    world::observe_all(p_, world::reset(p_, rng), first_obs_);
  }

  ReplayBuffer& buffer() { return buffer_; }
  const std::vector<float>& first_obs() const { return first_obs_; }

  int agents() const { return n_; }

  const world::EpisodeMetrics& play(int global_ep, double noise, long long& transitions, long long& rounds_seen,
                                    long long& learning_rounds, world::Rng& noise_rng) {
    if (learner_.agents() != n_) learner_.set_agents(n_);
    world::Rng env_rng(world::episode_seed(c_.train.seed, static_cast<std::uint64_t>(global_ep)));
    world::State s = world::reset(p_, env_rng);
    world::observe_all(p_, s, obs_);
    metrics_.start(n_);
    const long long every = c_.train.update_every;
    for (int t = 1; t <= p_.episode_length; ++t) {
      learner_.act(obs_.data(), act_.data());
      for (int i = 0; i < n_; ++i) {
        float* ai = act_.data() + world::kActDim * i;
        for (int k = 0; k < world::kActDim; ++k) {
          ai[k] = static_cast<float>(std::clamp(ai[k] + noise * noise_rng.normal(), -1.0, 1.0));
        }
        u_[static_cast<std::size_t>(i)] = {static_cast<double>(ai[0]), static_cast<double>(ai[1])};
      }
      world::step(p_, s, u_.data());
      world::observe_all(p_, s, next_obs_);
      world::rewards(p_, s, r_.data());
      mix_team_rewards(p_, c_.train.team_reward, r_.data(), rew_.data());
      metrics_.add(t, world::metrics(p_, s), r_.data());
      buffer_.add(obs_.data(), act_.data(), rew_.data(), next_obs_.data());
      obs_.swap(next_obs_);
      transitions += n_;
      // A learning round every update_every single-agent transitions, once warm.
      while (rounds_seen < transitions / every) {
        ++rounds_seen;
        if (static_cast<long long>(buffer_.size()) * n_ >= c_.train.warmup) {
          learner_.update(buffer_);
          ++learning_rounds;
        }
      }
    }
    return metrics_;
  }

 private:
  const SharedConfig& c_;
  const world::MissionParams& p_;
  const int n_, d_;
  SharedLearner& learner_;
  ReplayBuffer buffer_;
  std::vector<float> obs_, next_obs_, first_obs_, act_, rew_;
  std::vector<double> r_;
  std::vector<world::Vec2> u_;
  world::EpisodeMetrics metrics_;
};

template <typename T>
void put(std::vector<std::uint8_t>& out, const T& v) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
  out.insert(out.end(), p, p + sizeof(T));
}
template <typename T>
T get(const std::vector<std::uint8_t>& in, std::size_t& pos, const std::string& what) {
  if (pos + sizeof(T) > in.size()) throw std::runtime_error(what + ": truncated checkpoint");
  T v;
  std::memcpy(&v, in.data() + pos, sizeof(T));
  pos += sizeof(T);
  return v;
}
void put_doubles(std::vector<std::uint8_t>& out, const std::vector<double>& xs) {
  put<std::uint64_t>(out, xs.size());
  for (double x : xs) put(out, x);
}
std::vector<double> get_doubles(const std::vector<std::uint8_t>& in, std::size_t& pos, const std::string& what) {
  const auto n = get<std::uint64_t>(in, pos, what);
  if (n > (in.size() - pos) / sizeof(double)) throw std::runtime_error(what + ": truncated checkpoint");
  std::vector<double> xs(static_cast<std::size_t>(n));
  for (double& x : xs) x = get<double>(in, pos, what);
  return xs;
}

void write_file_atomic(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(tmp + ": cannot open for writing");
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) throw std::runtime_error(tmp + ": write failed (disk full?)");
  }
  fs::rename(tmp, path);
}

// buffers: the stage's replay buffers, one per mission (none at a stage's start).
void write_checkpoint(const std::string& path, const SharedConfig& c, const Progress& pr, const SharedLearner& learner,
                      const std::vector<const ReplayBuffer*>& buffers) {
  std::vector<std::uint8_t> out;
  out.insert(out.end(), kMagic, kMagic + 8);
  const auto* text = reinterpret_cast<const std::uint8_t*>(c.train.config_text.data());
  put(out, policy::fnv1a64(text, c.train.config_text.size()));
  put(out, pr.stage);
  put(out, pr.episodes_done);
  put(out, pr.stage_done);
  put(out, pr.noise);
  put(out, pr.learning_rounds);
  put(out, pr.wall_before);
  put(out, pr.csv_bytes);
  put_doubles(out, pr.curve_R);
  put_doubles(out, pr.stage_wall);
  put(out, pr.noise_rng);
  learner.write_state(out);
  put(out, static_cast<int>(buffers.size()));
  for (std::size_t m = 0; m < buffers.size(); ++m) {
    const ReplayBuffer& buffer = *buffers[m];
    put(out, pr.transitions[m]);
    put(out, pr.rounds_seen[m]);
    put(out, buffer.capacity());
    put(out, buffer.rows());
    put(out, buffer.size());
    put(out, buffer.next());
    const auto* cols = reinterpret_cast<const std::uint8_t*>(buffer.data().data());
    out.insert(out.end(), cols, cols + static_cast<std::size_t>(buffer.size()) * buffer.rows() * sizeof(float));
  }
  write_file_atomic(path, out);
}

struct Checkpoint {
  Progress pr;
  std::vector<std::uint8_t> bytes;
  std::size_t learner_pos = 0;
};

Checkpoint read_checkpoint_head(const std::string& path, const SharedConfig& c) {
  Checkpoint ck;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open (no checkpoint to resume from)");
  ck.bytes.assign(std::istreambuf_iterator<char>(in), {});
  std::size_t pos = 0;
  if (ck.bytes.size() < 8 || std::memcmp(ck.bytes.data(), kMagic, 8) != 0) {
    throw std::runtime_error(path + ": not a shared-actor checkpoint");
  }
  pos = 8;
  const auto* text = reinterpret_cast<const std::uint8_t*>(c.train.config_text.data());
  if (get<std::uint64_t>(ck.bytes, pos, path) != policy::fnv1a64(text, c.train.config_text.size())) {
    throw std::runtime_error(path + ": written for another training config than " + c.train.config_path +
                             " (resume with the config and options the run started with)");
  }
  Progress& pr = ck.pr;
  pr.stage = get<int>(ck.bytes, pos, path);
  pr.episodes_done = get<int>(ck.bytes, pos, path);
  pr.stage_done = get<int>(ck.bytes, pos, path);
  pr.noise = get<double>(ck.bytes, pos, path);
  pr.learning_rounds = get<long long>(ck.bytes, pos, path);
  pr.wall_before = get<double>(ck.bytes, pos, path);
  pr.csv_bytes = get<std::uint64_t>(ck.bytes, pos, path);
  pr.curve_R = get_doubles(ck.bytes, pos, path);
  pr.stage_wall = get_doubles(ck.bytes, pos, path);
  pr.noise_rng = get<world::Rng::Snapshot>(ck.bytes, pos, path);
  if (pr.stage < 0 || pr.stage >= static_cast<int>(c.stages.size()) || pr.episodes_done < 0 ||
      pr.stage_done < 0 || pr.stage_done > c.stages[static_cast<std::size_t>(pr.stage)].episodes) {
    throw std::runtime_error(path + ": stage or episode out of range for " + c.train.config_path);
  }
  ck.learner_pos = pos;
  return ck;
}

// The learner's state, then the stage's buffers and their counters into `players`' buffers
// (a checkpoint at a stage's start holds none: the stage starts them empty).
void read_checkpoint_rest(Checkpoint& ck, const std::string& path, SharedLearner& learner,
                          const std::vector<ReplayBuffer*>& buffers, Progress& pr) {
  std::size_t pos = ck.learner_pos;
  try {
    learner.read_state(ck.bytes, pos);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  const int count = get<int>(ck.bytes, pos, path);
  if (count != 0 && count != static_cast<int>(buffers.size())) {
    throw std::runtime_error(path + ": " + std::to_string(count) + " replay buffers, the stage has " +
                             std::to_string(buffers.size()) + " missions");
  }
  pr.transitions.assign(buffers.size(), 0);
  pr.rounds_seen.assign(buffers.size(), 0);
  for (int m = 0; m < count; ++m) {
    ReplayBuffer& buffer = *buffers[static_cast<std::size_t>(m)];
    pr.transitions[static_cast<std::size_t>(m)] = get<long long>(ck.bytes, pos, path);
    pr.rounds_seen[static_cast<std::size_t>(m)] = get<long long>(ck.bytes, pos, path);
    const int capacity = get<int>(ck.bytes, pos, path);
    const int rows = get<int>(ck.bytes, pos, path);
    const int size = get<int>(ck.bytes, pos, path);
    const int next = get<int>(ck.bytes, pos, path);
    if (capacity != buffer.capacity() || rows != buffer.rows() || size < 0) {
      throw std::runtime_error(path + ": replay buffer of another shape");
    }
    const std::size_t bytes = static_cast<std::size_t>(size) * static_cast<std::size_t>(rows) * sizeof(float);
    if (ck.bytes.size() - pos < bytes) throw std::runtime_error(path + ": truncated checkpoint");
    std::vector<float> cols(bytes / sizeof(float));
    std::memcpy(cols.data(), ck.bytes.data() + pos, bytes);
    pos += bytes;
    buffer.restore(size, next, cols.data());
  }
  if (pos != ck.bytes.size()) throw std::runtime_error(path + ": unexpected bytes at its end");
  ck.bytes.clear();
  ck.bytes.shrink_to_fit();
}

// A rolling window of the last 100 episodes for the progress line.
struct Window {
  std::deque<double> R, occ, coll;
  void push(double r, double o, double c) {
    R.push_back(r);
    occ.push_back(o);
    coll.push_back(c);
    if (R.size() > 100) R.pop_front(), occ.pop_front(), coll.pop_front();
  }
  static double mean(const std::deque<double>& d) {
    double s = 0.0;
    for (double x : d) s += x;
    return d.empty() ? 0.0 : s / static_cast<double>(d.size());
  }
};

}  // namespace

policy::Actor make_shared_model(const SharedConfig& config, const SharedStage& stage, const Mlp& actor,
                                const std::vector<float>& example_obs, const std::string& git_commit) {
  policy::Actor a;
  policy::ActorMeta& m = a.meta;
  m.mission = "navigate";
  m.role = policy::kSharedRole;
  m.agent_index = 0;
  m.num_agents = world::num_agents(stage.params);
  m.obs_dim = world::obs_dim(stage.params, 0);
  m.act_dim = world::kActDim;
  m.obs_layout = world::obs_layout(stage.params, 0);
  m.algorithm = std::string(to_string(config.train.algorithm)) + "-shared";
  m.train_config = config.train.config_text;
  m.mission_config = world::mission_yaml(
      stage.params, "The world of the last stage this shared actor was trained at (written by swarm-trainer\n"
                    "from the stage's mission file with the training config's overrides applied). The\n"
                    "actor flies any N this observation fits.");
  m.git_commit = git_commit;
  a.layers = actor.to_layers();
  policy::choose_examples(a, example_obs, policy::kDefaultExamples, config.train.seed * 1000003ULL);
  return a;
}

SharedTrainResult train_shared(const SharedConfig& c, const SharedTrainOptions& o) {
  const TrainConfig& tc = c.train;
  const int d = world::obs_dim(c.stages[0].params, 0);
  SharedLearner learner(tc, d, c.critic_embed, tc.seed ^ kInitStream);
  world::Rng noise_rng(tc.seed ^ kNoiseStream);
  fs::create_directories(o.out_dir);
  const std::string ck_path = (fs::path(o.out_dir) / "checkpoint.bin").string();
  const std::string csv_path = (fs::path(o.out_dir) / "train.csv").string();

  Progress pr;
  pr.noise = tc.noise_std;
  std::unique_ptr<Checkpoint> ck;
  if (o.resume) {
    ck = std::make_unique<Checkpoint>(read_checkpoint_head(ck_path, c));
    pr = ck->pr;
    noise_rng.restore(pr.noise_rng);
  }
  // train.csv: a resumed run keeps the rows up to its checkpoint.
  std::FILE* csv = nullptr;
  if (o.resume) {
    std::error_code ec;
    const auto have = fs::file_size(csv_path, ec);
    if (ec || have < pr.csv_bytes) throw std::runtime_error(csv_path + ": shorter than at the checkpoint; cannot resume");
    fs::resize_file(csv_path, pr.csv_bytes);
    csv = std::fopen(csv_path.c_str(), "a");
  } else {
    csv = std::fopen(csv_path.c_str(), "w");
    if (csv != nullptr) std::fputs("episode,stage,uavs,R,R_per_uav,uav_collisions,landmarks_occupied,wall_s\n", csv);
  }
  if (csv == nullptr) throw std::runtime_error(csv_path + ": cannot open for writing");
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> csv_owner(csv, &std::fclose);

  g_stop = 0;
  auto old_int = std::signal(SIGINT, on_stop_signal);
  auto old_term = std::signal(SIGTERM, on_stop_signal);
  struct Restore {
    decltype(old_int) a, b;
    ~Restore() {
      std::signal(SIGINT, a);
      std::signal(SIGTERM, b);
    }
  } restore{old_int, old_term};

  const auto t0 = Clock::now();
  const int total = c.total_episodes();
  SharedTrainResult res;
  auto wall = [&] { return pr.wall_before + seconds_since(t0); };
  auto save_actor_files = [&](const SharedStage& st, const StagePlayer& player, const std::string& dir) {
    fs::create_directories(dir);
    policy::save_actor(policy::shared_model_path(dir),
                       make_shared_model(c, st, learner.actor(), player.first_obs(), o.git_commit));
  };
  using Players = std::vector<std::unique_ptr<StagePlayer>>;
  auto checkpoint = [&](const Players& players, const SharedStage& st) {
    std::fflush(csv);
    pr.csv_bytes = static_cast<std::uint64_t>(std::ftell(csv));
    const double before = pr.wall_before;
    pr.wall_before = wall();
    pr.noise_rng = noise_rng.snapshot();
    std::vector<const ReplayBuffer*> buffers;
    for (const auto& pl : players) buffers.push_back(&pl->buffer());
    write_checkpoint(ck_path, c, pr, learner, buffers);
    pr.wall_before = before;
    save_actor_files(st, *players[0], o.out_dir);
  };

  for (int k = pr.stage; k < static_cast<int>(c.stages.size()); ++k) {
    const SharedStage& st = c.stages[static_cast<std::size_t>(k)];
    int first_episode = 0;
    for (int j = 0; j < k; ++j) first_episode += c.stages[static_cast<std::size_t>(j)].episodes;
    const int share = static_cast<int>(st.mix.size());
    Players players;
    std::vector<ReplayBuffer*> buffers;
    for (const SharedMission& m : st.mix) {
      players.push_back(std::make_unique<StagePlayer>(c, m.params, learner, first_episode, share));
      buffers.push_back(&players.back()->buffer());
    }
    if (ck) {
      // The noise stream continues where the checkpoint left it (restored above).
      read_checkpoint_rest(*ck, ck_path, learner, buffers, pr);
      ck.reset();
    }
    if (pr.stage != k) pr.stage = k, pr.stage_done = 0, pr.noise = tc.noise_std;  // a new stage
    if (pr.transitions.size() != players.size()) {
      pr.transitions.assign(players.size(), 0);
      pr.rounds_seen.assign(players.size(), 0);
    }
    if (!o.quiet) {
      std::string what;
      for (const SharedMission& m : st.mix) {
        what += (what.empty() ? "" : ", ") + std::to_string(world::num_agents(m.params)) + " UAVs on " + m.path;
      }
      std::fprintf(stderr, "stage %d/%zu: %s%s, %d episodes (from episode %d)\n", k + 1, c.stages.size(), what.c_str(),
                   share > 1 ? " in turn" : "", st.episodes, pr.stage_done);
    }
    Window win;
    const double stage_t0 = wall();
    auto last_line = Clock::now();
    const int log_every = std::max(1, st.episodes / 20);
    while (pr.stage_done < st.episodes) {
      const std::size_t which = static_cast<std::size_t>(pr.stage_done % share);
      StagePlayer& player = *players[which];
      const int n = player.agents();
      const world::EpisodeMetrics& m = player.play(pr.episodes_done, pr.noise, pr.transitions[which],
                                                   pr.rounds_seen[which], pr.learning_rounds, noise_rng);
      pr.curve_R.push_back(m.R / n);
      win.push(m.R / n, static_cast<double>(m.landmarks_occupied) / n, static_cast<double>(m.collisions) / n);
      std::fprintf(csv, "%d,%d,%d,%.6g,%.6g,%d,%d,%.3f\n", pr.episodes_done, k, n, m.R, m.R / n, m.collisions,
                   m.landmarks_occupied, wall());
      ++pr.episodes_done;
      ++pr.stage_done;
      pr.noise = std::max(tc.noise_min, pr.noise * tc.noise_decay);
      const bool stage_end = pr.stage_done == st.episodes;
      const bool stop = g_stop != 0 || (o.stop_after > 0 && pr.episodes_done >= o.stop_after);
      if (!o.quiet && (pr.stage_done % log_every == 0 || stage_end || seconds_since(last_line) > 30.0)) {
        last_line = Clock::now();
        const double el = wall();
        const double stage_el = el - stage_t0;
        const double eta_stage = pr.stage_done > 0 ? stage_el / pr.stage_done * (st.episodes - pr.stage_done) : 0.0;
        std::fprintf(stderr,
                     "stage %d/%zu N=%d  episode %d/%d (all %d/%d)  R/N(100) %.2f  occupied/N(100) %.3f  "
                     "collisions/N(100) %.3f  noise %.3f  rounds %lld  elapsed %s  stage ETA %s\n",
                     k + 1, c.stages.size(), n, pr.stage_done, st.episodes, pr.episodes_done, total,
                     Window::mean(win.R), Window::mean(win.occ), Window::mean(win.coll), pr.noise, pr.learning_rounds,
                     format_duration(el).c_str(), format_duration(eta_stage).c_str());
      }
      if (stop && !stage_end) {
        checkpoint(players, st);
        res.stopped = true;
        res.episodes = pr.episodes_done;
        res.learning_rounds = pr.learning_rounds;
        res.wall_s = wall();
        if (!o.quiet) {
          std::fprintf(stderr, "stopped after episode %d of %d (stage %d); resume with --resume %s\n",
                       pr.episodes_done, total, k + 1, o.out_dir.c_str());
        }
        return res;
      }
      if (!stage_end && pr.stage_done % tc.checkpoint_every == 0) checkpoint(players, st);
    }
    pr.stage_wall.push_back(wall() - stage_t0);
    save_actor_files(st, *players[0], (fs::path(o.out_dir) / ("stage" + std::to_string(k))).string());
    const bool last = k + 1 == static_cast<int>(c.stages.size());
    if (!last) {
      // The next stage starts fresh (its N differs): the checkpoint holds no buffer then.
      pr.stage = k + 1;
      pr.stage_done = 0;
      pr.transitions.clear();
      pr.rounds_seen.clear();
      pr.noise = tc.noise_std;
      std::fflush(csv);
      pr.csv_bytes = static_cast<std::uint64_t>(std::ftell(csv));
      const double before = pr.wall_before;
      pr.wall_before = wall();
      pr.noise_rng = noise_rng.snapshot();
      write_checkpoint(ck_path, c, pr, learner, {});
      pr.wall_before = before;
      if (g_stop != 0 || (o.stop_after > 0 && pr.episodes_done >= o.stop_after)) {
        res.stopped = true;
        res.episodes = pr.episodes_done;
        res.learning_rounds = pr.learning_rounds;
        res.wall_s = wall();
        if (!o.quiet) {
          std::fprintf(stderr, "stopped after stage %d (episode %d of %d); resume with --resume %s\n", k + 1,
                       pr.episodes_done, total, o.out_dir.c_str());
        }
        return res;
      }
    } else {
      save_actor_files(st, *players[0], o.out_dir);
    }
  }
  if (std::fflush(csv) != 0) throw std::runtime_error(csv_path + ": write failed");
  write_reward_curve((fs::path(o.out_dir) / "train.svg").string(), pr.curve_R, "R per UAV",
                     "training reward per UAV, shared actor (all stages)", "R / N");
  res.episodes = pr.episodes_done;
  res.learning_rounds = pr.learning_rounds;
  res.wall_s = wall();
  res.stage_wall_s = pr.stage_wall;
  std::error_code ec;
  fs::remove(ck_path, ec);  // the run is complete: nothing to resume
  return res;
}

}  // namespace swarm::trainer
