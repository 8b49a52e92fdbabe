// --launch-onboard: one swarm-onboard child process per UAV, stopped (SIGTERM, then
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
  void launch(int uav, const std::string& model);
  // UAV ids of children that have exited so far (reaped), with their exit status.
  std::vector<std::pair<int, int>> exited();
  void stop_all(std::chrono::milliseconds grace);

  // swarm-onboard beside the running executable.
  static std::string beside_self(const std::string& name);

 private:
  struct Child {
    int uav;
    pid_t pid;
    bool reaped;
    int status;
  };
  std::string exe_;
  std::vector<std::string> common_;
  std::vector<Child> children_;
};

}  // namespace swarm::groundstation
