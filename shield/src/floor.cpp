#include "swarm/shield/floor.hpp"

#include <algorithm>
#include <vector>

#include "swarm/world/episode.hpp"

namespace swarm::shield {

int crowd_floor(const world::MissionParams& p, const world::State& s) {
  const int alone = world::spawn_floor(p, s).uav_steps;
  const int n = world::num_agents(p);
  for (int i = 0; i < n; ++i) {
    if (world::kind_of(p, i).max_speed > 0.0 || !(s.v[i] == world::Vec2{})) return alone;
  }
  // Zero actions for three steps: the positions after steps 2 and 3 (the contact force of
  // step 3 only changes the velocity after it).
  world::State z = s;
  const std::vector<world::Vec2> zero(static_cast<std::size_t>(n));
  std::vector<world::Vec2> p2;
  for (int t = 1; t <= 3; ++t) {
    world::step(p, z, zero.data());
    if (t == 2) p2 = z.p;
  }
  const std::vector<world::Vec2>& p3 = z.p;
  const double keep = 1.0 - p.damping;
  int forced = 0;
  for (int a = 0; a < p.num_uavs; ++a) {
    for (int b = a + 1; b < p.num_uavs; ++b) {
      const double dmin = p.uav.size + p.uav.size;
      // The actions' share of the difference of the two positions: accel dt^2 x (u_a - u_b)
      // after step 2, accel dt^2 x ((1 + keep)(u0_a - u0_b) + u1_a - u1_b) after step 3;
      // each component of u in [-1, 1] (the world clamps to the box).
      const double k2 = world::kind_of(p, a).accel * p.dt * p.dt * 2.0;
      const double k3 = k2 * (2.0 + keep);
      auto max_dist = [&](world::Vec2 d, double k) {
        double best = 0.0;
        for (int sx = -1; sx <= 1; sx += 2) {
          for (int sy = -1; sy <= 1; sy += 2) best = std::max(best, world::norm(d + world::Vec2{sx * k, sy * k}));
        }
        return best;
      };
      forced += world::norm(s.p[a] - s.p[b]) < dmin ? 1 : 0;
      forced += max_dist(p2[a] - p2[b], k2) < dmin ? 1 : 0;
      forced += max_dist(p3[a] - p3[b], k3) < dmin ? 1 : 0;
    }
  }
  return std::max(alone, forced);
}

}  // namespace swarm::shield
