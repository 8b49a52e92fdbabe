// The episode contract: what every program that plays an episode of the world shares, so
// `swarm-trainer` (training and eval) and the ground station (over DDS) count, seed and
// record an episode the same way, bit for bit.
//   - the seed rule: episode e of a run with seed S resets with Rng(episode_seed(S, e));
//   - the metric accumulator: what an episode's steps add up to;
//   - the success rule (the goal, and the goal within the mission's collision limits);
//   - one row of a trajectory CSV (`swarm-trainer eval --dump`, the ground station's
//     trajectory.csv).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "swarm/world/vec2.hpp"
#include "swarm/world/world.hpp"

namespace swarm::world {

struct SuccessRule;  // config.hpp: the mission file's `success:` limits

// The seed of episode e: S in the high 32 bits, e in the low 32, so no two (S, e) pairs
// with S, e < 2^32 share a stream.
constexpr std::uint64_t episode_seed(std::uint64_t seed, std::uint64_t episode) {
  return (seed << 32) + episode;
}

// An episode's metrics, summed step by step in step order (the order fixes the floating
// point sums). Sized by start(); add() never allocates.
struct EpisodeMetrics {
  int steps = 0;                // steps added
  double R = 0.0;               // literature-scale return: sum of StepMetrics::literature_reward
  double d_sum = 0.0;           // sum over steps of D_t (StepMetrics::nearest_sum), m
  int collisions = 0;           // UAV-UAV overlapping pairs, summed over steps
  int obstacle_contacts = 0;    // summed over steps
  int captures = 0;             // summed over steps
  int landmarks_occupied = 0;   // at the last step added
  int first_capture_step = -1;  // first step (1-based) with a capture, -1 = none
  int targets_struck = 0;       // roundup with strike: targets struck in the episode
  int last_strike_step = -1;    // the step (1-based) of the latest strike, -1 = none
  std::vector<double> returns;  // per agent, sum of the rewards passed to add()

  // Zeroes everything for an episode of num_agents agents.
  void start(int num_agents);
  // Adds step `step` (1-based): its metrics and every agent's reward (returns.size() values).
  void add(int step, const StepMetrics& m, const double* rewards);
  // Mean D_t over the steps added (0 before any step).
  double d_per_step() const;
};

// The success rule. Navigate: at least one step and every landmark occupied at the last
// step; roundup: at least one capture in the episode; roundup with strike: every target
// struck (all_struck).
bool episode_success(const MissionParams& p, const EpisodeMetrics& m);
// Roundup with strike: every target struck in the episode.
bool all_struck(const MissionParams& p, const EpisodeMetrics& m);
// The mission succeeded: the goal met (episode_success) and the collisions and obstacle
// contacts within the mission file's `success:` rule. The ground station's outcome and
// `swarm-trainer eval`'s "success rate (goal + safe)" both use the overload below with the
// spawn floor; this one knows no floor (`count: avoidable` then counts every collision).
bool mission_success(const MissionParams& p, const EpisodeMetrics& m, const SuccessRule& rule);

// The floor no controller can beat: the pairs that overlap in the reset state `s` (UAV
// pairs; roundup also (pursuer, obstacle) pairs) and, for each, the fewest steps it still
// overlaps when it flies out of the contact as fast as the world allows: the pair alone
// (every other body far away), the UAV(s) holding one full action on the box's edge, away
// from each other, for 64 directions, under world::step's own dynamics (the first step
// cannot move them: positions advance with the old, zero velocity; the speed cap then
// limits how fast a deep overlap clears). An estimate (others' contact forces could in
// principle push a pair apart sooner), counted the way metrics() counts a step.
struct SpawnFloor {
  int uav_pairs = 0;       // UAV pairs overlapping at reset (spawn_overlaps)
  int obstacle_pairs = 0;  // (pursuer, obstacle) pairs overlapping at reset
  int uav_steps = 0;       // sum over those pairs of their fewest overlapping steps
  int obstacle_steps = 0;
};
SpawnFloor spawn_floor(const MissionParams& p, const State& reset_state);

// What the success rule counts: every collision (obstacle contact), or with
// `count: avoidable` those beyond the spawn floor (never below 0).
int counted_collisions(const EpisodeMetrics& m, const SpawnFloor& floor, const SuccessRule& rule);
int counted_obstacle_contacts(const EpisodeMetrics& m, const SpawnFloor& floor, const SuccessRule& rule);
// The same as mission_success(p, m, rule) with the spawn floor known: the goal met and
// the counted collisions within the rule's limits (what the ground station and eval use).
bool mission_success(const MissionParams& p, const EpisodeMetrics& m, const SpawnFloor& floor,
                     const SuccessRule& rule);

// Trajectory CSV: this header, then one row per agent and step: the state after `step`
// (step 0: the reset state) and the u applied in that step (0 at step 0), every double
// with %.17g so a row reads back to the same bits.
inline constexpr const char* kTrajectoryCsvHeader = "episode,step,uav,x,y,vx,vy,ax,ay\n";
// One row, newline included.
std::string trajectory_row(int episode, int step, int uav, Vec2 p, Vec2 v, Vec2 u);

}  // namespace swarm::world
