// --launch-onboard: one swarm-onboard child process per UAV (or per K UAVs,
// --uavs-per-process K), stopped (SIGTERM, then
// SIGKILL after a grace period) and reaped when the launcher goes away, so the children
// end with the ground station on success, error or Ctrl-C alike.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace swarm::groundstation {

class OnboardLauncher {
 public:
  // `exe`: the swarm-onboard executable; `common`: arguments every child gets (--domain ...).
  OnboardLauncher(std::string exe, std::vector<std::string> common);
  ~OnboardLauncher();
  OnboardLauncher(const OnboardLauncher&) = delete;
  OnboardLauncher& operator=(const OnboardLauncher&) = delete;

  // Starts `exe --uav ID --model MODEL <common>`; throws std::runtime_error on failure.
  void launch(int uav, const std::string& model) { launch(std::vector<int>{uav}, {model}); }
  // One child for several UAVs: `exe --uav 0-3 --model M0 ... --model M3 <common>`.
  void launch(const std::vector<int>& uavs, const std::vector<std::string>& models);
  // UAV ids of children that have exited so far (reaped), with their exit status (every
  // UAV of a child that hosted several).
  std::vector<std::pair<int, int>> exited();
  void stop_all(std::chrono::milliseconds grace);

  // swarm-onboard beside the running executable.
  static std::string beside_self(const std::string& name);

 private:
  struct Child {
    std::vector<int> uavs;
    pid_t pid;
    bool reaped;
    int status;
  };
  std::string exe_;
  std::vector<std::string> common_;
  std::vector<Child> children_;
};

}  // namespace swarm::groundstation
