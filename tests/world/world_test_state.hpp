// A world state for the world library's unit tests: the agents at positions `p`, at rest
// and with no force, and `fixed` as the landmarks (navigate) or obstacles (roundup).
#pragma once

#include <utility>
#include <vector>

#include "swarm/world/world.hpp"

namespace swarm::test {

inline world::State make_state(std::vector<world::Vec2> p, std::vector<world::Vec2> fixed) {
  world::State s;
  s.v.assign(p.size(), world::Vec2{});
  s.force.assign(p.size(), world::Vec2{});
  s.p = std::move(p);
  s.fixed = std::move(fixed);
  return s;
}

}  // namespace swarm::test
