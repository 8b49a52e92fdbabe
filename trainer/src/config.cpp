#include "swarm/trainer/config.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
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

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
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

}  // namespace

TrainConfig load_train_config(const std::string& path) {
  TrainConfig c;
  c.config_path = path;
  c.config_text = read_text_file(path);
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
  c.mission_text = read_text_file(c.mission_path);
  c.params = mission.params;

  world::MapReader t = top.child("train");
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
  // The default, batch x episode length, can pass INT_MAX (65536 x 100000): clamp it.
  const long long default_warmup =
      std::min(100000000LL, static_cast<long long>(c.batch_size) * c.params.episode_length);
  c.warmup = t.get_int("warmup", static_cast<int>(default_warmup), 1, 100000000);
  t.finish();
  top.finish();
  if (c.warmup < c.batch_size) c.warmup = c.batch_size;
  return c;
}

}  // namespace swarm::trainer
