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

// The plan for the UAVs of a reconnaissance mission: n points by spec (options as given),
// kept min_separation from the positions in `avoid` (lost UAVs).
Plan plan_for(const ReconSpec& spec, int n, const std::vector<Vec2>& avoid = {});

// The landmarks flown after a re-plan (one per UAV; the navigate actors observe a fixed
// number): the new points for the live UAVs, then one per lost UAV (at `parked`) on the new
// point nearest to it. Chosen by `swarm-trainer eval --lose`: with the lost UAV's own
// position as its landmark the actors reached 0.86-0.90 of the re-plan, with this 0.93-0.997
// (docs/missions.md).
std::vector<Vec2> replan_places(const std::vector<Vec2>& points, const std::vector<Vec2>& parked);

}  // namespace swarm::plan
