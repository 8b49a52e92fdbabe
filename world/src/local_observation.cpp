// The local observation (world.hpp, Observation kLocal; docs/world.md "Local observation"):
// a fixed-size view of the nearest UAVs and landmarks, the same for any swarm size.
#include <algorithm>

#include "local_observation.hpp"

namespace swarm::world {
namespace {

// The `count` nearest of `n` candidates to `own` (skipping index `skip`) within range2 (a
// squared distance), sorted by (distance, index) into idx; returns how many were found.
// Insertion into a list of at most kMaxLocalSlots: no allocation, O(n x count).
int nearest(const Vec2* pos, int n, int skip, Vec2 own, double range2, int count, int* idx) {
  double d2[kMaxLocalSlots];
  int found = 0;
  for (int j = 0; j < n; ++j) {
    if (j == skip) continue;
    const double dx = pos[j].x - own.x;
    const double dy = pos[j].y - own.y;
    const double d = dx * dx + dy * dy;
    if (!(d <= range2)) continue;
    if (found == count && d >= d2[count - 1]) continue;  // ties keep the lower index
    int k = found < count ? found++ : count - 1;
    while (k > 0 && d2[k - 1] > d) {
      d2[k] = d2[k - 1];
      idx[k] = idx[k - 1];
      --k;
    }
    d2[k] = d;
    idx[k] = j;
  }
  return found;
}

}  // namespace

void observe_local(const MissionParams& p, int agent, const AgentsView& view, float* out) {
  const Observation& o = p.observation;
  const Vec2 own = view.p[agent];
  const Vec2 own_v = view.v[agent];
  out = put(out, own_v);
  out = put(out, own);
  const double range2 = o.range * o.range;
  int idx[kMaxLocalSlots];
  const int nn = o.neighbours > 0 ? nearest(view.p, p.num_uavs, agent, own, range2, o.neighbours, idx) : 0;
  for (int k = 0; k < o.neighbours; ++k) {
    if (k < nn) {
      *out++ = 1.0f;
      out = put(out, view.p[idx[k]] - own);
      out = put(out, view.v[idx[k]] - own_v);
    } else {
      std::fill(out, out + kLocalNeighbourSlot, 0.0f);
      out += kLocalNeighbourSlot;
    }
  }
  const int nl = o.landmarks > 0 ? nearest(view.fixed, p.num_landmarks, -1, own, range2, o.landmarks, idx) : 0;
  for (int k = 0; k < o.landmarks; ++k) {
    if (k < nl) {
      *out++ = 1.0f;
      out = put(out, view.fixed[idx[k]] - own);
    } else {
      std::fill(out, out + kLocalLandmarkSlot, 0.0f);
      out += kLocalLandmarkSlot;
    }
  }
}


}  // namespace swarm::world
