// `swarm-trainer bench`: the speed figures of issue 3 (env steps/s, learning-round time,
// projected 60,000-episode time, peak memory).
#pragma once

#include <string>

namespace swarm::trainer {

struct BenchOptions {
  int threads = 1;
  int rounds = 40;           // learning rounds timed per network size
  int loop_episodes = 2000;  // episodes of the acting loop timed (no learning)
  std::string tmp_dir = "";  // where the timed loop may write (default: a temp directory)
};

// Prints a report to stdout; returns 0.
int run_bench(const BenchOptions& options);

}  // namespace swarm::trainer
