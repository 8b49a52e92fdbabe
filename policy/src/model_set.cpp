#include "swarm/policy/model_set.hpp"

#include <exception>
#include <filesystem>

#include <yaml-cpp/yaml.h>

#include "swarm/policy/actor.hpp"
#include "swarm/world/config.hpp"

namespace swarm::policy {

std::string shared_model_in(const std::string& dir) {
  const std::string shared = shared_model_path(dir);
  if (!std::filesystem::exists(shared)) return "";
  if (std::filesystem::exists(model_path(dir, 0))) {
    throw ModelError(dir + ": holds both " + kSharedModelFile +
                     " and agent0.actor: keep the shared actor or the per-UAV actors, not both");
  }
  return shared;
}

world::Observation shared_observation(const ActorMeta& meta, const std::string& what) {
  world::MissionParams p;
  try {
    p = world::parse_mission(YAML::Load(meta.mission_config), what + ": mission_config").params;
  } catch (const std::exception& e) {
    // A world::ConfigError names the text already; a YAML error does not.
    const std::string text = e.what();
    throw ModelError(text.rfind(what, 0) == 0 ? text : what + ": mission_config: " + text);
  }
  const std::string shared = std::string("a ") + kSharedRole + " actor";
  if (p.mission != world::Mission::kNavigate || p.group_size != 0) {
    throw ModelError(what + ": " + shared + " flies navigate without groups, its mission_config does not");
  }
  if (p.observation.kind != world::ObservationKind::kLocal) {
    throw ModelError(what + ": " + shared + " is trained on the local observation, its mission_config "
                     "observes " + world::to_string(p.observation));
  }
  if (meta.obs_dim != world::obs_dim(p, 0) || meta.obs_layout != world::obs_layout(p, 0)) {
    throw ModelError(what + ": obs_dim " + std::to_string(meta.obs_dim) + " (" + meta.obs_layout + "), its " +
                     "mission_config's observation (" + world::to_string(p.observation) + ") has " +
                     std::to_string(world::obs_dim(p, 0)) + " (" + world::obs_layout(p, 0) + ")");
  }
  return p.observation;
}

std::string shared_refusal(const world::Observation& trained, const world::MissionParams& p,
                           const std::string& mission) {
  if (p.mission != world::Mission::kNavigate) {
    return std::string("a ") + kSharedRole + " actor flies navigate, " + mission + " is " + world::to_string(p.mission);
  }
  if (p.group_size != 0) {
    return std::string("a ") + kSharedRole + " actor flies navigate without groups, " + mission +
           " flies groups of " + std::to_string(p.group_size);
  }
  if (trained != p.observation) {
    return "trained observing " + world::to_string(trained) + ", but " + mission + " observes " +
           world::to_string(p.observation);
  }
  return "";
}

void require_shared_fit(const std::string& file, const world::MissionParams& p, const std::string& mission) {
  const Actor actor = load_actor(file);
  if (!is_shared(actor.meta)) {
    throw ModelError(file + ": role " + actor.meta.role + ", not " + kSharedRole);
  }
  const std::string why = shared_refusal(shared_observation(actor.meta, file), p, mission);
  if (!why.empty()) throw ModelError(file + ": " + why + ": use a shared actor trained on its observation");
}

std::vector<std::string> model_files(const std::string& dir) {
  std::vector<std::string> files;
  for (int i = 0; std::filesystem::exists(model_path(dir, i)); ++i) files.push_back(model_path(dir, i));
  return files;
}

void require_agent_count(const std::string& models, const std::vector<std::string>& files, int agents,
                         const std::string& mission) {
  const std::string want = mission + " has " + std::to_string(agents) + " UAVs: use models trained for " +
                           std::to_string(agents) + " UAVs";
  if (files.empty()) throw ModelError(models + ": no agent0.actor model file, but " + want);
  // A file that cannot be read is named with its UAV.
  auto trained_for = [&](std::size_t i) {
    try {
      return load_actor(files[i]).meta.num_agents;
    } catch (const ModelError& e) {
      throw ModelError("uav " + std::to_string(i) + ": " + e.what());
    }
  };
  // What the set was trained for: the first file's count (the files are checked one by one below).
  const int trained = trained_for(0);
  if (static_cast<int>(files.size()) != agents) {
    throw ModelError(models + ": " + std::to_string(files.size()) + " model files (trained for " +
                     std::to_string(trained) + " UAVs) but " + want);
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    const int n = i == 0 ? trained : trained_for(i);
    if (n != agents) {
      throw ModelError(files[i] + ": trained for a mission of " + std::to_string(n) + " UAVs, but " + want);
    }
  }
}

}  // namespace swarm::policy
