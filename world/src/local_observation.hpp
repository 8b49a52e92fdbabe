// Internal to the world library: the local observation behind world::observe(), and the
// float writer both observations use.
#pragma once

#include "swarm/world/world.hpp"

namespace swarm::world {

// Writes a as two float32 (MPE casts observations so), returns the next slot.
inline float* put(float* out, Vec2 a) {
  out[0] = static_cast<float>(a.x);
  out[1] = static_cast<float>(a.y);
  return out + 2;
}

// observe() for p.observation.kind == kLocal: obs_dim(p, agent) floats into out, no allocation.
void observe_local(const MissionParams& p, int agent, const AgentsView& view, float* out);

}  // namespace swarm::world
