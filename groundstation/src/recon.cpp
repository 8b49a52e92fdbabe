#include "swarm/groundstation/recon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace swarm::groundstation {

ReconTracker::ReconTracker(plan::ReconSpec spec, int uavs, int steps)
    : spec_(std::move(spec)), grid_(spec_.area, spec_.options.eval_grid) {
  first_ = plan::plan_for(spec_, uavs);
  PlanRecord r;
  for (int i = 0; i < uavs; ++i) r.uavs.push_back(i);
  r.points = first_.points;
  r.places = first_.points;
  r.planned_fraction = first_.planned_fraction;
  plans_.push_back(r);
  course_.assign(static_cast<std::size_t>(steps) + 1, std::numeric_limits<double>::quiet_NaN());
  alive_.assign(static_cast<std::size_t>(uavs), 1);
}

void ReconTracker::record(const MissionRun& run) {
  const int n = run.params().num_uavs;
  for (int i = 0; i < n && i < static_cast<int>(alive_.size()); ++i) alive_[i] = run.alive(i) ? 1 : 0;
  const int step = run.step();
  if (step < 0 || step >= static_cast<int>(course_.size())) return;
  course_[static_cast<std::size_t>(step)] =
      grid_.covered(run.state().p.data(), n, spec_.radius, alive_.data());
  last_step_ = std::max(last_step_, step);
}

bool ReconTracker::replan(const MissionRun& run, std::vector<world::Vec2>& places) {
  const int n = run.params().num_uavs;
  std::vector<int> live;
  std::vector<world::Vec2> parked;  // lost UAVs: the new points keep clear of them
  for (int i = 0; i < n; ++i) {
    if (run.alive(i)) {
      live.push_back(i);
    } else {
      parked.push_back(run.state().p[static_cast<std::size_t>(i)]);
    }
  }
  if (live == plans_.back().uavs || live.empty()) return false;
  plan::Plan p;
  try {
    p = plan::plan_for(spec_, static_cast<int>(live.size()), parked);
  } catch (const std::invalid_argument&) {
    return false;  // the spec was checked when the mission was read; a guard only
  }
  PlanRecord r;
  r.step = run.step();
  r.revision = run.revision() + 1;
  r.uavs = live;
  r.points = p.points;
  r.places = plan::replan_places(p.points, parked);
  r.planned_fraction = p.planned_fraction;
  places = r.places;
  plans_.push_back(std::move(r));
  return true;
}

double ReconTracker::covered_fraction() const {
  return last_step_ >= 0 ? course_[static_cast<std::size_t>(last_step_)] : 0.0;
}

bool ReconTracker::goal_met() const {
  return covered_fraction() >= kReconGoalShare * planned_fraction();
}

}  // namespace swarm::groundstation
