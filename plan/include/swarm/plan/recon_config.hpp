// The `reconnaissance:` section of a mission file (`mission: reconnaissance`; docs/missions.md):
// the area to cover, each UAV's detection footprint and the planner's settings. Errors name
// the file, the key and the line (world::ConfigError).
#pragma once

#include <optional>
#include <vector>

#include "swarm/plan/coverage.hpp"
#include "swarm/world/config.hpp"

namespace swarm::plan {

struct ReconSpec {
  std::vector<Vec2> area;  // polygon vertices, m, in order
  double radius = 0.0;     // m, the footprint on the ground
  // When the footprint was given as altitude and field of view (else 0): radius =
  // altitude * tan(fov / 2).
  double altitude = 0.0;   // m
  double fov_deg = 0.0;    // full cone angle, degrees
  PlanOptions options;     // min_separation: the `separation` key, default 2 x uav.size + 0.1 m
};

// Reads the section; `p` is the mission's world (navigate physics: landmarks must equal
// uavs, and the area must lie within the landmarks' spawn square, where the navigate
// actors were trained to go).
ReconSpec parse_recon(world::MapReader& r, const world::MissionParams& p);
// The section of a loaded mission file; nullopt when it is not `mission: reconnaissance`.
std::optional<ReconSpec> recon_of(const world::MissionFile& f);

// The plan for the UAVs of a reconnaissance mission: n points by spec (options as given).
Plan plan_for(const ReconSpec& spec, int n);

}  // namespace swarm::plan
