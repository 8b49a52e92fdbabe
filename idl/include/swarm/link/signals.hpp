// The one shutdown path of every swarm program: SIGINT and SIGTERM are blocked in all
// threads and received by one watcher thread, which only calls the given stop function
// (that sets an atomic flag and wakes the main loop). Construct it first in main(),
// before any other thread (DDS creates some), so every thread inherits the mask.
#pragma once

#include <atomic>
#include <functional>
#include <thread>

namespace swarm::link {

class SignalWatcher {
 public:
  explicit SignalWatcher(std::function<void()> on_signal);
  ~SignalWatcher();
  SignalWatcher(const SignalWatcher&) = delete;
  SignalWatcher& operator=(const SignalWatcher&) = delete;

  // Which signal arrived (0 = none yet).
  int received() const { return received_; }
  // For a child process before exec: restore the default mask (signals unblocked).
  static void unblock_in_child();

 private:
  std::function<void()> on_signal_;
  std::atomic<bool> done_{false};
  std::atomic<int> received_{0};
  std::thread thread_;
};

}  // namespace swarm::link
