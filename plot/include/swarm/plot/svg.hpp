// SVG figures drawn by the project itself (no plotting dependency): the arena with each
// UAV's path, like the paper's Fig. 6 and 9, and line plots with a shaded band for reward
// curves. Pure functions writing plain SVG 1.1 text.
#pragma once

#include <string>
#include <vector>

#include "swarm/world/world.hpp"

namespace swarm::plot {

// An event drawn on a trajectory: a capture (a ring at the target), an operator abort
// (a cross at a UAV) or a replaced place (a diamond at the new landmark/obstacle), with an
// optional label beside it.
struct Mark {
  enum Kind { kCapture, kAbort, kPlace };
  Kind kind = kCapture;
  world::Vec2 at;  // m
  std::string label;
};

// Reconnaissance (docs/missions.md): the area, and detection footprints of `radius` m at
// each agent's final position (footprints[i] for agent i; a non-finite entry draws none,
// e.g. a lost UAV) and, dashed, at the planned points.
struct Coverage {
  std::vector<world::Vec2> area;        // polygon, m
  double radius = 0.0;                  // m
  std::vector<world::Vec2> footprints;  // per agent
  std::vector<world::Vec2> planned;
  std::string note;                     // a line under the legend (e.g. the fractions)
};

// The arena [-1.5, 1.5]^2 m. paths[i] is agent i's positions, m, in step order, and
// roles[i] its role (UAVs and pursuers from a palette, targets green); non-finite points
// are skipped. Drawn: landmarks (navigate; with their occupy radius dashed) or
// obstacles (roundup, at true size), each agent's path as a coloured polyline with a
// hollow start marker and a filled end disc at the agent's true size, the marks, and a
// legend (naming each kind of mark present).
std::string trajectory_svg(const world::MissionParams& params,
                           const std::vector<world::Vec2>& fixed,
                           const std::vector<std::vector<world::Vec2>>& paths,
                           const std::vector<world::Role>& roles, const std::string& title = "",
                           const std::vector<Mark>& marks = {},
                           const Coverage* coverage = nullptr);
// Writes trajectory_svg(...) to `path`; throws std::runtime_error naming the file on failure.
void write_trajectory_svg(const std::string& path, const world::MissionParams& params,
                          const std::vector<world::Vec2>& fixed,
                          const std::vector<std::vector<world::Vec2>>& paths,
                          const std::vector<world::Role>& roles, const std::string& title = "",
                          const std::vector<Mark>& marks = {},
                          const Coverage* coverage = nullptr);

// One curve: mean over seeds at each x, and an optional band [lo, hi] (e.g. min/max or a
// confidence interval; leave lo and hi empty for no band). All vectors as long as x.
struct Series {
  std::string name;
  std::vector<double> x;
  std::vector<double> mean;
  std::vector<double> lo;
  std::vector<double> hi;
};

// A line plot with axes, ticks at 1-2-5 steps, a shaded band per series and a legend.
// Non-finite values are skipped. Throws std::invalid_argument when a series' vectors
// differ in length.
std::string line_plot_svg(const std::string& title, const std::string& xlabel,
                          const std::string& ylabel, const std::vector<Series>& series);
void write_line_plot_svg(const std::string& path, const std::string& title,
                         const std::string& xlabel, const std::string& ylabel,
                         const std::vector<Series>& series);

}  // namespace swarm::plot
