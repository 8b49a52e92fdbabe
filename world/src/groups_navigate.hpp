// Internal to swarm_world: the navigate half of swarm/world/groups.hpp, called by groups.cpp.
#pragma once

#include "swarm/world/groups.hpp"

namespace swarm::world {

Groups assign_navigate_groups(const MissionParams& p, const State& s);
void observe_navigate_group(const MissionParams& p, const Groups& g, int agent, const AgentsView& view,
                            float* out);

}  // namespace swarm::world
