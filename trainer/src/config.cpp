#include "swarm/trainer/config.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace swarm::trainer {

const char* to_string(Algorithm a) {
  switch (a) {
    case Algorithm::kMaddpg: return "maddpg";
    case Algorithm::kImproved: return "improved";
    case Algorithm::kDdpg: return "ddpg";
  }
  return "?";
}

Algorithm algorithm_from_string(const std::string& s) {
  if (s == "maddpg") return Algorithm::kMaddpg;
  if (s == "improved") return Algorithm::kImproved;
  if (s == "ddpg") return Algorithm::kDdpg;
  throw std::invalid_argument("unknown algorithm '" + s + "' (maddpg, improved, ddpg)");
}

namespace {

std::vector<int> get_sizes(world::MapReader& r, const std::string& key, const std::vector<int>& def) {
  if (!r.has(key)) return def;
  std::vector<int> out;
  for (double d : r.get_doubles(key)) {
    if (d != std::floor(d) || d < 1 || d > 4096) r.fail(key, "layer sizes must be integers in [1, 4096]");
    out.push_back(static_cast<int>(d));
  }
  if (out.empty()) r.fail(key, "needs at least one hidden layer");
  return out;
}

// Parameters of an MLP in -> hidden... -> out.
std::uint64_t mlp_params(int in, const std::vector<int>& hidden, int out) {
  std::uint64_t n = 0;
  int prev = in;
  for (int h : hidden) {
    n += static_cast<std::uint64_t>(prev + 1) * static_cast<std::uint64_t>(h);
    prev = h;
  }
  return n + static_cast<std::uint64_t>(prev + 1) * static_cast<std::uint64_t>(out);
}

std::uint64_t sum(const std::vector<int>& xs) {
  std::uint64_t s = 0;
  for (int x : xs) s += static_cast<std::uint64_t>(x);
  return s;
}

std::string mib(std::uint64_t bytes) { return std::to_string(bytes >> 20) + " MiB"; }

}  // namespace

MemoryEstimate estimate_memory(const TrainConfig& c) {
  const world::MissionParams& p = c.params;
  const int n = world::num_agents(p);
  const int a = world::kActDim;
  std::uint64_t obs_total = 0;
  for (int i = 0; i < n; ++i) obs_total += static_cast<std::uint64_t>(world::obs_dim(p, i));
  const std::uint64_t un = static_cast<std::uint64_t>(n);
  const std::uint64_t batch = static_cast<std::uint64_t>(c.batch_size);
  MemoryEstimate m;
  m.replay = static_cast<std::uint64_t>(c.buffer_size) * (2 * obs_total + un * (a + 1)) * 4;
  for (int i = 0; i < n; ++i) {
    const std::uint64_t od = static_cast<std::uint64_t>(world::obs_dim(p, i));
    const std::uint64_t critic_in = centralised(c.algorithm) ? obs_total + un * a : od + a;
    // Floats per sample: minibatch, critic inputs (and targets'), y, dq, dz, da, and the
    // activations and deltas of actor, target actor, critic and target critic.
    const std::uint64_t per_sample = (2 * obs_total + 3 * un) + 2 * critic_in + 2 + 2 * a +
                                     4 * (sum(c.actor_hidden) + a) + 4 * (sum(c.critic_hidden) + 1);
    // Parameters, targets, gradients and two Adam moments: 5 copies.
    const std::uint64_t params = mlp_params(static_cast<int>(od), c.actor_hidden, a) +
                                 mlp_params(static_cast<int>(critic_in), c.critic_hidden, 1);
    m.learner += (batch * per_sample + 5 * params) * 4;
  }
  return m;
}

void read_train_keys(world::MapReader& t, TrainConfig& c, const world::MissionFile& mission) {
  c.algorithm = algorithm_from_string(
      t.get_choice("algorithm", "maddpg", {"maddpg", "improved", "ddpg"}));
  const bool improved = c.algorithm == Algorithm::kImproved;
  // The paper's networks are 2x128; openai/maddpg's are 2x64.
  const std::vector<int> def_hidden = improved ? std::vector<int>{128, 128} : std::vector<int>{64, 64};
  c.actor_hidden = get_sizes(t, "actor_hidden", def_hidden);
  c.critic_hidden = get_sizes(t, "critic_hidden", def_hidden);
  c.lr_actor = t.get_double("lr_actor", c.lr_actor, 1e-7, 1.0);
  c.lr_critic = t.get_double("lr_critic", c.lr_critic, 1e-7, 1.0);
  c.gamma = t.get_double("gamma", c.gamma, 0.0, 1.0);
  c.tau = t.get_double("tau", c.tau, 0.0, 1.0);
  c.batch_size = t.get_int("batch_size", c.batch_size, 1, 1 << 16);
  c.buffer_size = t.get_int("buffer_size", c.buffer_size, 1, 100000000);
  c.update_every = t.get_int("update_every", c.update_every, 1, 1000000);
  c.updates_per_round = t.get_int("updates_per_round", c.updates_per_round, 1, 1000);
  c.noise_std = t.get_double("noise_std", c.noise_std, 0.0, 10.0);
  c.noise_decay = t.get_double("noise_decay", c.noise_decay, 0.0, 1.0);
  c.noise_min = t.get_double("noise_min", c.noise_min, 0.0, 10.0);
  c.grad_clip = t.get_double("grad_clip", c.grad_clip, 0.0, 1e6);
  c.actor_reg = t.get_double("actor_reg", c.actor_reg, 0.0, 1e3);
  const std::string reward = t.get_choice("reward", improved ? "paper" : world::to_string(c.params.reward), {"standard", "paper", "alloc"});
  c.params.reward = world::reward_scheme_from_string(reward);
  c.params.reward_margin = t.get_double("reward_margin", c.params.reward_margin, 0.0, 1.0);
  c.params.reward_margin_ramp = t.get_bool("reward_margin_ramp", c.params.reward_margin_ramp);
  if (c.params.reward == world::RewardScheme::kAlloc &&
      c.params.mission != world::Mission::kNavigate) {
    t.fail("reward", "alloc is a navigate reading (roundup: standard or paper)");
  }
  c.params.episode_length = t.get_int("episode_length", c.params.episode_length, 1, 100000);
  c.episodes = t.get_int("episodes", c.episodes, 1, 100000000);
  c.seed = static_cast<std::uint64_t>(t.get_int("seed", static_cast<int>(c.seed), 0, 2147483647));
  c.checkpoint_every = t.get_int("checkpoint_every", c.checkpoint_every, 1, 100000000);
  c.threads = t.get_int("threads", c.threads, 1, 64);
  c.shared_batch = t.get_bool("shared_batch", c.shared_batch);
  c.team_reward = t.get_double("team_reward", c.team_reward, 0.0, 1.0);
  c.shield = shield::parse_params(mission.shield, c.mission_path);
  c.shield.enabled = t.get_bool("shield", false);
  // The shield of training may differ from the mission's (a smaller margin or horizon
  // intervenes only when a collision is near, so the actors' actions keep their effect).
  c.shield.margin = t.get_double("shield_margin", c.shield.margin, 0.0, 10.0);
  c.shield.horizon = t.get_int("shield_horizon", c.shield.horizon, 1, shield::kMaxHorizon);
  c.shield_penalty = t.get_double("shield_penalty", 0.0, 0.0, 100.0);
  for (const char* key : {"shield_margin", "shield_horizon", "shield_penalty"}) {
    if (t.has(key) && !c.shield.enabled) t.fail(key, "needs shield: true (it sets the shield of training)");
  }
  // The default, batch x episode length, can pass INT_MAX (65536 x 100000): clamp it.
  const long long default_warmup =
      std::min(100000000LL, static_cast<long long>(c.batch_size) * c.params.episode_length);
  c.warmup = t.get_int("warmup", static_cast<int>(default_warmup), 1, 100000000);
}

TrainConfig load_train_config(const std::string& path) {
  TrainConfig c;
  c.config_path = path;
  c.config_text = world::read_config_text(path);
  YAML::Node root = world::load_yaml_file(path);
  world::MapReader top(root, path);
  const std::string mission_rel = top.get_string("mission", "");
  if (mission_rel.empty()) top.fail("mission", "missing (path of a mission file, relative to this file)");
  std::filesystem::path mp(mission_rel);
  if (mp.is_relative()) mp = std::filesystem::path(path).parent_path() / mp;
  c.mission_path = mp.lexically_normal().string();
  if (!std::filesystem::is_regular_file(c.mission_path)) {
    top.fail("mission", "no mission file at " + c.mission_path + " (the path is relative to this file)");
  }
  world::MissionFile mission = world::load_mission_file(c.mission_path);
  c.mission_text = world::read_config_text(c.mission_path);
  c.params = mission.params;

  world::MapReader t = top.child("train");
  read_train_keys(t, c, mission);
  t.finish();
  top.finish();
  const MemoryEstimate mem = estimate_memory(c);
  if (mem.total() > kMaxTrainingBytes) {
    const std::string need = "training needs about " + mib(mem.total()) + " (replay buffer " +
                             mib(mem.replay) + ", learner " + mib(mem.learner) + ") for " +
                             std::to_string(world::num_agents(c.params)) +
                             " agents, more than the 4 GiB limit";
    if (mem.replay > kMaxTrainingBytes / 2) t.fail("buffer_size", need + "; lower buffer_size");
    t.fail("batch_size", need + "; lower batch_size, the network sizes or the agent count");
  }
  if (c.warmup < c.batch_size) c.warmup = c.batch_size;
  return c;
}

}  // namespace swarm::trainer
