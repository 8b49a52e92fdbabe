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
  const std::string want = mission + " has " + std::to_string(agents) + " agents: use models trained for " +
                           std::to_string(agents) + " agents";
  if (files.empty()) throw ModelError(models + ": no agent0.actor model file, but " + want);
  // What the set was trained for: the first file's count (the files are checked one by one below).
  const Actor first = load_actor(files.front());
  const int trained = first.meta.num_agents;
  if (static_cast<int>(files.size()) != agents) {
    throw ModelError(models + ": " + std::to_string(files.size()) + " model files (trained for " +
                     std::to_string(trained) + " agents) but " + want);
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    const int n = i == 0 ? trained : load_actor(files[i]).meta.num_agents;
    if (n != agents) {
      throw ModelError(files[i] + ": trained for a mission of " + std::to_string(n) + " agents, but " + want);
    }
  }
}

}  // namespace swarm::policy
