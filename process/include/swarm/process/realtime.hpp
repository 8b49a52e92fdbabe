// Real-time scheduling for the programs that fly (swarm-onboard, swarm-groundstation):
// `--rt-priority P` runs the whole process under SCHED_FIFO at priority P, as a flight
// computer runs its control loop, so that ordinary work on the machine (builds, logging,
// kernel threads of the normal class) waits while a step is being computed. A kernel that
// does not preempt kernel code (CONFIG_PREEMPT_NONE) still finishes a kernel thread's pass
// first (docs/scale.md, "Real-time priority"). No DDS.
#pragma once

#include <string>

namespace swarm::process {

// The priorities SCHED_FIFO accepts on Linux, and the range `--rt-priority` allows.
inline constexpr int kMinRtPriority = 1;
inline constexpr int kMaxRtPriority = 99;

// Puts the calling thread under SCHED_FIFO at `priority`. Call it from main() before any
// other thread exists (the signal watcher, DDS): threads inherit their creator's policy,
// so the whole process then runs at that priority, and so do the processes it spawns.
// Throws std::runtime_error naming the priority and the reason (out of range; not
// permitted: needs root, CAP_SYS_NICE or an RLIMIT_RTPRIO of at least `priority`).
void set_realtime_priority(int priority);

// What main() of a flying program does with `--rt-priority P` (P > 0; nothing for 0):
// set_realtime_priority(P), then print "<who>: scheduling: SCHED_FIFO priority P" as read
// back to stderr; on failure print "<who>: error: <reason>" there and return false.
bool apply_rt_priority_option(int priority, const std::string& who);

// How the calling thread is scheduled, as read back from the kernel: "SCHED_FIFO priority
// 10", "SCHED_OTHER", ...
std::string scheduling_of_this_thread();

}  // namespace swarm::process
