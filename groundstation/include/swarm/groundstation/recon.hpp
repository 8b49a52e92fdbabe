// Reconnaissance at the ground station (docs/missions.md), without DDS: the points planned
// for the UAVs (swarm::plan), flown as the navigate landmarks; what the footprints of the
// live UAVs cover after every step; and a new plan for the UAVs still flying when the set
// of live UAVs changes (a UAV lost or back), flown from the next step on through the
// mission's revision mechanism (the same as `swarm-ctl replace`).
#pragma once

#include <cstdint>
#include <vector>

#include "swarm/groundstation/mission_run.hpp"
#include "swarm/plan/recon_config.hpp"

namespace swarm::groundstation {

// A share of planned_fraction that covered_fraction must reach at the end for the goal.
constexpr double kReconGoalShare = 0.95;

class ReconTracker {
 public:
  struct PlanRecord {
    int step = 0;                    // the first step flown with it
    std::uint32_t revision = 0;      // the mission revision that carries it
    std::vector<int> uavs;           // the UAVs it was planned for
    std::vector<world::Vec2> points; // m, one per UAV in `uavs`
    std::vector<world::Vec2> places; // the landmarks flown (plan::replan_places)
    double planned_fraction = 0.0;
  };

  // Plans for every UAV of the mission (configure phase; throws std::invalid_argument).
  ReconTracker(plan::ReconSpec spec, int uavs, int steps);

  // The landmarks of the first plan: put them into the mission before it starts
  // (MissionRun::set_initial_fixed).
  const std::vector<world::Vec2>& initial_places() const { return plans_.front().places; }
  // After step run.step() (0 = the reset state): the fraction of the area the live UAVs'
  // footprints cover. Recording the same step again overwrites it. No allocation.
  void record(const MissionRun& run);
  // At a step boundary: when the live UAVs are not those of the last plan, plans points for
  // them (kept reconnaissance.separation from each lost UAV's position) and returns true
  // with `places` (one landmark per UAV, plan::replan_places). A planning error or no live
  // UAV keeps the plan (false). Allocates: rare, like an operator command.
  bool replan(const MissionRun& run, std::vector<world::Vec2>& places);

  const plan::ReconSpec& spec() const { return spec_; }
  const std::vector<PlanRecord>& plans() const { return plans_; }
  const plan::Plan& first_plan() const { return first_; }
  double planned_fraction() const { return plans_.back().planned_fraction; }
  double covered_fraction() const;   // at the last recorded step
  // Per step 0..steps: covered fraction (NaN for steps not flown).
  const std::vector<double>& course() const { return course_; }
  // covered_fraction >= kReconGoalShare x planned_fraction (of the last plan).
  bool goal_met() const;

 private:
  plan::ReconSpec spec_;
  plan::AreaGrid grid_;
  plan::Plan first_;
  std::vector<PlanRecord> plans_;
  std::vector<double> course_;
  int last_step_ = -1;
  std::vector<unsigned char> alive_;  // scratch for record()
};

}  // namespace swarm::groundstation
