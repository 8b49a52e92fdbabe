// The ground station's result files: trajectory.csv (the episode contract's rows, as
// `swarm-trainer eval --dump` writes them), summary.json and trajectory.svg.
#pragma once

#include <string>

#include "swarm/groundstation/controller.hpp"
#include "swarm/groundstation/mission_run.hpp"
#include "swarm/groundstation/recon.hpp"
#include "swarm/groundstation/run_config.hpp"

namespace swarm::groundstation {

struct StepTimes {
  double median_us = 0.0;
  double p99_us = 0.0;
  double max_us = 0.0;
  int counted = 0;  // steps whose actions all arrived
};
StepTimes step_times(const std::vector<double>& step_us);

// The few lines an operator reads first (on stderr, before the key=value lines): the
// outcome, steps flown of the limit, the verdict (collisions against the rule), the UAVs
// lost (with their lost steps) and the replaces done and refused. Ends with a newline.
std::string operator_summary(const MissionRun& run, const RunResult& result);

// trajectory.csv's text: episode,step,uav,x,y,vx,vy,ax,ay (ax, ay: the applied action,
// normalised to [-1, 1]; see docs/runtime.md).
std::string trajectory_csv(const MissionRun& run);
// --out, checked before anything flies: creates `dir` (and its parents) when missing and
// writes, then removes, a probe file in it. Throws std::runtime_error naming the path and
// the reason when the directory cannot be created or written, so that a mission is never
// flown only for its outputs to be lost at the end.
void prepare_out_dir(const std::string& dir);
// Throws std::runtime_error naming the file it cannot write.
void write_trajectory_csv(const std::string& path, const MissionRun& run);
// steps.csv's text, one row per step flown:
// step,start_us,publish_us,step_us,missed,polls,gs_overrun (start_us: when the step's
// states went out, since the first step's; step_us: states out -> every action in, empty
// when some action was missing; missed: UAVs that missed the step's deadline; gs_overrun:
// 1 when the ground station itself started the step late and re-synced its schedule).
// It shows when a realtime mission's deadlines were missed (docs/scale.md).
std::string steps_csv(const RunResult& result);
void write_steps_csv(const std::string& path, const RunResult& result);
// `recon` (reconnaissance missions, else null) adds planned_fraction, covered_fraction,
// its course and the plans to summary.json, and the area and footprints to the SVG.
void write_summary_json(const std::string& path, const MissionRun& run, const RunConfig& config,
                        const RunResult& result, const ReconTracker* recon = nullptr);
void write_trajectory_svg(const std::string& path, const MissionRun& run,
                          const ReconTracker* recon = nullptr);

}  // namespace swarm::groundstation
