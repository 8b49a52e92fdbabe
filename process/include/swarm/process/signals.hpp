// The one shutdown path of every swarm program: SIGINT and SIGTERM are blocked in all
// threads and received by one watcher thread, which only calls the given stop function
// (that sets an atomic flag and wakes the main loop). Construct it first in main(),
// before any other thread (DDS creates some), so every thread inherits the mask.
#pragma once

#include <atomic>
#include <functional>
#include <mutex>
#include <thread>

namespace swarm::process {

// The stop request of a program: set by the signal watcher's thread, read by the main
// loop. What stop must wake (a node that main creates and destroys) is attached and
// detached under a mutex, so the signal thread never reaches it half-built or destroyed.
// main(): StopRequest, then SignalWatcher calling request(), then the node, then an
// Attachment for it (destroyed before the node).
class StopRequest {
 public:
  // From the signal thread: sets the flag, then calls the attached wake function.
  void request();
  bool requested() const { return flag_.load(); }
  const std::atomic<bool>& flag() const { return flag_; }

  // While alive, request() calls `wake`; the destructor returns only when no call of it
  // is running. Calls `wake` at once when a stop was already requested.
  class Attachment {
   public:
    Attachment(StopRequest& stop, std::function<void()> wake);
    ~Attachment();
    Attachment(const Attachment&) = delete;
    Attachment& operator=(const Attachment&) = delete;

   private:
    StopRequest& stop_;
  };

 private:
  std::atomic<bool> flag_{false};
  std::mutex mutex_;  // guards wake_
  std::function<void()> wake_;
};

class SignalWatcher {
 public:
  explicit SignalWatcher(std::function<void()> on_signal);
  ~SignalWatcher();
  SignalWatcher(const SignalWatcher&) = delete;
  SignalWatcher& operator=(const SignalWatcher&) = delete;

  // Which signal arrived (0 = none yet).
  int received() const { return received_; }

 private:
  std::function<void()> on_signal_;
  std::atomic<bool> done_{false};
  std::atomic<int> received_{0};
  std::thread thread_;
};

}  // namespace swarm::process
