#include "swarm/process/signals.hpp"

#include <signal.h>

#include <ctime>
#include <utility>

namespace swarm::process {

namespace {

sigset_t stop_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

}  // namespace

void StopRequest::request() {
  flag_ = true;
  std::lock_guard<std::mutex> lock(mutex_);
  if (wake_) wake_();
}

StopRequest::Attachment::Attachment(StopRequest& stop, std::function<void()> wake) : stop_(stop) {
  std::lock_guard<std::mutex> lock(stop_.mutex_);
  stop_.wake_ = std::move(wake);
  // A signal that came before the attachment found nothing to wake.
  if (stop_.flag_) stop_.wake_();
}

StopRequest::Attachment::~Attachment() {
  std::lock_guard<std::mutex> lock(stop_.mutex_);
  stop_.wake_ = nullptr;
}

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

}  // namespace swarm::process
