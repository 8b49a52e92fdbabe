#include "swarm/groundstation/launcher.hpp"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace swarm::groundstation {

OnboardLauncher::OnboardLauncher(std::string exe, std::vector<std::string> common)
    : exe_(std::move(exe)), common_(std::move(common)) {}

OnboardLauncher::~OnboardLauncher() { stop_all(std::chrono::milliseconds(3000)); }

std::string OnboardLauncher::beside_self(const std::string& name) {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the own executable: " + ec.message());
  return (self.parent_path() / name).string();
}

void OnboardLauncher::launch(const std::vector<int>& uavs, const std::vector<std::string>& models) {
  std::string ids;
  for (int u : uavs) ids += (ids.empty() ? "" : ",") + std::to_string(u);
  std::vector<std::string> args = {exe_, "--uav", ids};
  for (const std::string& m : models) args.insert(args.end(), {"--model", m});
  args.insert(args.end(), common_.begin(), common_.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  // The child starts with SIGINT/SIGTERM unblocked and at their defaults: the ground
  // station blocks them in all its threads (SignalWatcher), and a mask is inherited.
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none;
  sigemptyset(&none);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, exe_.c_str(), nullptr, &attr, argv.data(), environ);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) {
    throw std::runtime_error("cannot start " + exe_ + " for uav " + ids + ": " +
                             std::strerror(rc));
  }
  children_.push_back({uavs, pid, false, 0});
}

std::vector<std::pair<int, int>> OnboardLauncher::exited() {
  std::vector<std::pair<int, int>> out;
  for (Child& c : children_) {
    if (c.reaped) continue;
    int status = 0;
    if (waitpid(c.pid, &status, WNOHANG) == c.pid) {
      c.reaped = true;
      c.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      for (int u : c.uavs) out.emplace_back(u, c.status);
    }
  }
  return out;
}

void OnboardLauncher::stop_all(std::chrono::milliseconds grace) {
  for (Child& c : children_) {
    if (!c.reaped) kill(c.pid, SIGTERM);
  }
  const auto until = std::chrono::steady_clock::now() + grace;
  for (;;) {
    exited();
    bool all = true;
    for (const Child& c : children_) all = all && c.reaped;
    if (all) return;
    if (std::chrono::steady_clock::now() >= until) break;
    // Polling every 10 ms: waitpid has no timeout, and children exit within ~100 ms.
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  for (Child& c : children_) {
    if (c.reaped) continue;
    kill(c.pid, SIGKILL);
    int status = 0;
    waitpid(c.pid, &status, 0);  // SIGKILL cannot be ignored: this returns promptly
    c.reaped = true;
  }
}

}  // namespace swarm::groundstation
