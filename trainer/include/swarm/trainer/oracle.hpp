// A scripted reference policy ("oracle"), so users can see how far learning is from a good
// hand-made controller. Pure functions of the world state; no learning, no RNG.
#pragma once

#include <vector>

#include "swarm/world/world.hpp"

namespace swarm::trainer {

// Writes num_agents(p) actions in [-1,1]^2 to u.
// navigate: the UAV-to-landmark assignment of least total distance (Hungarian, exact,
// recomputed every step; min(N, L) pairs when the counts differ, unassigned UAVs brake),
// each UAV flown to its landmark by a proportional-derivative controller.
// roundup: pursuers head for the nearest target's predicted position (led by the time to
// reach it at full speed); a target flees its nearest pursuer and the arena boundary.
// Both steer around roundup obstacles.
void oracle_actions(const world::MissionParams& p, const world::State& s, world::Vec2* u);

// Minimum-cost assignment (Hungarian algorithm with potentials, O(n^2 m)). `cost` is
// rows x cols, row-major, finite. Returns for each row its column, or -1 when rows > cols
// and the row is left out; exactly min(rows, cols) rows get distinct columns.
std::vector<int> min_cost_assignment(const std::vector<double>& cost, int rows, int cols);

}  // namespace swarm::trainer
