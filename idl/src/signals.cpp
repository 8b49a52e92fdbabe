#include "swarm/link/signals.hpp"

#include <signal.h>

#include <ctime>

namespace swarm::link {

namespace {

sigset_t stop_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

}  // namespace

SignalWatcher::SignalWatcher(std::function<void()> on_signal) : on_signal_(std::move(on_signal)) {
  const sigset_t set = stop_signals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  thread_ = std::thread([this, set] {
    // 100 ms: how long the destructor may wait for this thread to notice `done_`.
    const timespec timeout{0, 100000000};
    while (!done_) {
      const int sig = sigtimedwait(&set, nullptr, &timeout);
      if (sig > 0) {
        received_ = sig;
        on_signal_();
      }
    }
  });
}

SignalWatcher::~SignalWatcher() {
  done_ = true;
  thread_.join();
}

void SignalWatcher::unblock_in_child() {
  const sigset_t set = stop_signals();
  pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
}

}  // namespace swarm::link
