// `swarm-trainer eval --mission FILE` for `mission: reconnaissance` (docs/missions.md): the
// points planned once (swarm::plan, the ground station's planner), then every episode
// resets by the seed rule, flies to them as navigate landmarks (with the shield when on)
// and counts what the UAVs' footprints cover after each step.
#pragma once

#include <cstdio>

#include <cstdint>
#include <string>
#include <vector>

#include "swarm/plan/recon_config.hpp"
#include "swarm/trainer/rollout.hpp"

namespace swarm::trainer {

// What a reconnaissance episode must reach: covered_fraction at the end at least this
// share of planned_fraction (issue 11's target).
constexpr double kReconGoalShare = 0.95;

struct ReconEvalSummary {
  std::string policy;
  std::uint64_t seed = 0;
  int episodes = 0;
  int uavs = 0;
  int group_size = 0;  // UAVs per group (world.group_size; 0 = no groups)
  double spawn_separation = 0.0;  // m (world.spawn_separation; 0 = MPE spawns)
  int episode_length = 0;
  double radius = 0.0;  // m
  plan::Plan plan;      // the points and planned_fraction
  Stat covered;         // covered_fraction at the last step
  double covered_min = 0.0;
  Stat ratio;           // covered / planned at the last step
  double ratio_min = 0.0;
  double goal_rate = 0.0;  // episodes with ratio >= kReconGoalShare
  double safe_goal_rate = 0.0;  // ... and collisions within the success rule
  std::vector<double> course;   // mean covered_fraction after step t = 0..T
  Stat collisions, collisions_beyond_floor, shield_interventions;
  double collision_free_rate = 0.0;  // episodes with no collision beyond the spawn floor
  // The crowd floor (shield::crowd_floor: collisions forced in the first steps whatever
  // anyone does) and what is beyond it, per episode; episodes with nothing beyond it.
  Stat crowd_floor_steps, collisions_beyond_crowd_floor;
  double beyond_crowd_free_rate = 0.0;
  shield::Params shield;
  // A loss flown offline (--lose UAV@STEP): from step lose_step on UAV lose_uav flies the
  // failsafe (zero) action and the others fly a re-plan, as the ground station does.
  int lose_uav = -1;
  int lose_step = 0;
  Stat replanned;  // planned_fraction of the re-plans (they depend on where the UAV stopped)
};

// With lose_uav >= 0, covered and planned are those of the live UAVs and the re-plan.
ReconEvalSummary evaluate_recon(const world::MissionParams& p, const plan::ReconSpec& spec,
                                JointPolicy& policy, std::uint64_t seed, int n,
                                const shield::Params& shield = {},
                                const world::SuccessRule& success = {}, int lose_uav = -1,
                                int lose_step = 0, std::FILE* dump_csv = nullptr);
std::string recon_table(const ReconEvalSummary& s);
std::string recon_json(const ReconEvalSummary& s);

}  // namespace swarm::trainer
