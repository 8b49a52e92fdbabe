#include "swarm/process/realtime.hpp"

#include <sched.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace swarm::process {

void set_realtime_priority(int priority) {
  const std::string what = "--rt-priority " + std::to_string(priority);
  if (priority < kMinRtPriority || priority > kMaxRtPriority) {
    throw std::runtime_error(what + ": out of range [" + std::to_string(kMinRtPriority) + ", " +
                             std::to_string(kMaxRtPriority) + "]");
  }
  sched_param param{};
  param.sched_priority = priority;
  // pid 0: the calling thread; the threads and processes it starts afterwards inherit it.
  if (sched_setscheduler(0, SCHED_FIFO, &param) != 0) {
    const int err = errno;
    std::string why = std::strerror(err);
    if (err == EPERM) {
      why += " (SCHED_FIFO needs root, CAP_SYS_NICE or an RLIMIT_RTPRIO of at least " +
             std::to_string(priority) + ": ulimit -r)";
    }
    throw std::runtime_error(what + ": sched_setscheduler(SCHED_FIFO): " + why);
  }
}

bool apply_rt_priority_option(int priority, const std::string& who) {
  if (priority <= 0) return true;
  try {
    set_realtime_priority(priority);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", who.c_str(), e.what());
    return false;
  }
  std::fprintf(stderr, "%s: scheduling: %s\n", who.c_str(), scheduling_of_this_thread().c_str());
  return true;
}

std::string scheduling_of_this_thread() {
  const int policy = sched_getscheduler(0);
  sched_param param{};
  sched_getparam(0, &param);
  switch (policy) {
    case SCHED_FIFO: return "SCHED_FIFO priority " + std::to_string(param.sched_priority);
    case SCHED_RR: return "SCHED_RR priority " + std::to_string(param.sched_priority);
    case SCHED_OTHER: return "SCHED_OTHER";
    case SCHED_BATCH: return "SCHED_BATCH";
    case SCHED_IDLE: return "SCHED_IDLE";
    default: return "policy " + std::to_string(policy);
  }
}

}  // namespace swarm::process
