#include "swarm/policy/model_set.hpp"

#include <filesystem>

#include "swarm/policy/actor.hpp"

namespace swarm::policy {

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
