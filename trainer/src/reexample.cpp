// New examples for existing model files (reexample.hpp).
#include "swarm/trainer/reexample.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <stdexcept>

#include "swarm/trainer/rollout.hpp"
#include "swarm/world/config.hpp"
#include "swarm/world/episode.hpp"

namespace swarm::trainer {

std::vector<std::vector<float>> observe_episodes(const world::MissionParams& p,
                                                 const std::vector<policy::Actor>& actors,
                                                 std::uint64_t seed, int episodes) {
  const int n = world::num_agents(p);
  if (p.group_size > 0)
    throw std::invalid_argument("observe_episodes: a mission in groups is not supported");
  if (static_cast<int>(actors.size()) != n) {
    throw std::invalid_argument("observe_episodes: " + std::to_string(actors.size()) +
                                " actors for " + std::to_string(n) + " agents");
  }
  std::vector<std::size_t> offset(static_cast<std::size_t>(n) + 1, 0);
  for (int i = 0; i < n; ++i) {
    offset[i + 1] = offset[i] + static_cast<std::size_t>(world::obs_dim(p, i));
  }
  JointPolicy policy(actors);
  std::vector<std::vector<float>> out(static_cast<std::size_t>(n));
  std::vector<float> obs;
  std::vector<world::Vec2> u(static_cast<std::size_t>(n));
  for (int e = 0; e < episodes; ++e) {
    world::Rng rng(world::episode_seed(seed, static_cast<std::uint64_t>(e)));
    world::State s = world::reset(p, rng);
    // The states the actors act on: the reset one and every one after a step but the last.
    for (int t = 0; t < p.episode_length; ++t) {
      world::observe_all(p, s, obs);
      for (int i = 0; i < n; ++i)
        out[i].insert(out[i].end(), obs.begin() + offset[i], obs.begin() + offset[i + 1]);
      policy.act(p, s, rng, u.data());
      world::step(p, s, u.data());
      if (world::all_targets_struck(p, s))
        break;  // strike: the episode ends, as in rollout_episode
    }
  }
  return out;
}

policy::ActorMeta as_version2(const policy::ActorMeta& meta, const std::string& what) {
  if (meta.format_version >= 2) return meta;
  const world::MissionParams p = params_from_meta(meta, what);
  YAML::Node root = YAML::Load(meta.mission_config);  // parsed by params_from_meta already
  YAML::Node rest;  // the sections other than mission: and world:, in their order
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (key != "mission" && key != "world") rest[key] = kv.second;
  }
  policy::ActorMeta out = meta;
  out.mission_config = world::mission_yaml(
      p,
      "The world this model was trained in: its version-1 mission file with the training config's\n"
      "overrides applied (rewritten as format version 2 by swarm-trainer reexample).");
  if (rest.size() > 0) out.mission_config += YAML::Dump(rest) + "\n";
  out.format_version = 2;
  // The new text must read back as the same world and the same other sections.
  const world::MissionFile before = mission_from_meta(meta, what);
  const world::MissionFile after = mission_from_meta(out, what + " (rewritten)");
  if (world::mission_yaml(after.params, "") != world::mission_yaml(before.params, "") ||
      YAML::Dump(after.shield) != YAML::Dump(before.shield) ||
      YAML::Dump(after.run) != YAML::Dump(before.run) || after.kind != before.kind) {
    throw world::ConfigError(
        what + ": mission_config: the version-2 text does not read back as the stored world");
  }
  return out;
}

std::vector<policy::Actor> reexample(const std::vector<policy::Actor>& actors,
                                     const std::string& dir, std::uint64_t seed, int episodes) {
  if (actors.empty()) throw std::runtime_error(dir + ": no agent0.actor in this directory");
  const std::string first = policy::model_path(dir, 0);
  const world::MissionParams p = params_from_meta(actors[0].meta, first);
  const std::string world_text = world::mission_yaml(p, "");
  for (std::size_t i = 0; i < actors.size(); ++i) {
    const std::string path = policy::model_path(dir, static_cast<int>(i));
    const policy::ActorMeta& m = actors[i].meta;
    if (policy::is_shared(m))
      throw std::runtime_error(path + ": role shared: reexample takes agent<i>.actor files");
    if (world::mission_yaml(params_from_meta(m, path), "") != world_text) {
      throw std::runtime_error(path + ": mission_config: another world than " + first + "'s");
    }
    if (m.agent_index != static_cast<int>(i)) {
      throw std::runtime_error(path + ": agent index " + std::to_string(m.agent_index) +
                               ", expected " + std::to_string(i));
    }
  }
  if (p.group_size > 0)
    throw std::runtime_error(first +
                             ": mission_config: group_size: missions in groups are not supported");
  if (static_cast<int>(actors.size()) != world::num_agents(p)) {
    throw std::runtime_error(dir + ": " + std::to_string(actors.size()) +
                             " actor files, its mission has " +
                             std::to_string(world::num_agents(p)) + " agents");
  }
  for (std::size_t i = 0; i < actors.size(); ++i) {
    if (actors[i].meta.obs_dim != world::obs_dim(p, static_cast<int>(i))) {
      throw std::runtime_error(policy::model_path(dir, static_cast<int>(i)) + ": obs_dim " +
                               std::to_string(actors[i].meta.obs_dim) + " but its mission gives " +
                               std::to_string(world::obs_dim(p, static_cast<int>(i))));
    }
  }
  const std::vector<std::vector<float>> obs = observe_episodes(p, actors, seed, episodes);
  std::vector<policy::Actor> out;
  for (std::size_t i = 0; i < actors.size(); ++i) {
    const std::string path = policy::model_path(dir, static_cast<int>(i));
    policy::Actor a = actors[i];
    a.meta = as_version2(a.meta, path);
    policy::choose_examples(a, obs[i], policy::kDefaultExamples, seed * 1000003ULL + i);
    policy::validate_actor(a, path);
    out.push_back(std::move(a));
  }
  return out;
}

Saturation example_saturation(const policy::ActorMeta& meta) {
  Saturation s;
  for (float y : meta.example_output) s.unsaturated += std::fabs(y) < 0.9f;
  s.outputs = meta.example_output.size();
  return s;
}

}  // namespace swarm::trainer
