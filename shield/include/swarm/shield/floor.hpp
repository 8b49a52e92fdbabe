// The crowd floor: UAV collisions that no controller, shielded or not, can avoid after a
// reset, counted exactly for the first three steps of a world without speed caps
// (navigate, reconnaissance). world::spawn_floor takes each pair overlapping at reset
// alone; in a crowd a third UAV can be kicked into a pair, or a spawn pair pushed together
// again, whatever anyone does. Reporting only: the success rule still counts beyond
// world::spawn_floor (docs/shield.md).
#pragma once

#include "swarm/world/world.hpp"

namespace swarm::shield {

// Overlapping UAV pairs summed over steps 1..3 that every choice of actions in the
// action box leaves overlapping, from the reset state `s` (every velocity 0): step 1
// cannot move anyone (positions advance with the old velocity), and the positions after
// steps 2 and 3 are those of zero actions (the world's contact forces at the reset
// positions, applied twice: the first step does not move them) plus a term linear in the
// actions, so a pair is forced to overlap there when even its best pair of actions (a
// vertex of the difference box) leaves it closer than the sum of the radii. Pairs are
// bounded one by one, so the sum is a lower bound. Returns max(that, spawn_floor's
// uav_steps); spawn_floor's uav_steps alone when an agent has a speed cap or a velocity.
int crowd_floor(const world::MissionParams& p, const world::State& s);

}  // namespace swarm::shield
