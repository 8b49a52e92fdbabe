#include "swarm/world/episode.hpp"

#include <algorithm>
#include <cstdio>

#include "swarm/world/config.hpp"

namespace swarm::world {

void EpisodeMetrics::start(int num_agents) {
  steps = 0;
  R = 0.0;
  d_sum = 0.0;
  collisions = 0;
  obstacle_contacts = 0;
  captures = 0;
  landmarks_occupied = 0;
  first_capture_step = -1;
  returns.assign(static_cast<std::size_t>(std::max(0, num_agents)), 0.0);
}

void EpisodeMetrics::add(int step, const StepMetrics& m, const double* rewards) {
  ++steps;
  for (std::size_t i = 0; i < returns.size(); ++i) returns[i] += rewards[i];
  R += m.literature_reward;
  d_sum += m.nearest_sum;
  collisions += m.uav_collisions;
  obstacle_contacts += m.obstacle_contacts;
  captures += m.captures;
  landmarks_occupied = m.landmarks_occupied;
  if (m.captures > 0 && first_capture_step < 0) first_capture_step = step;
}

double EpisodeMetrics::d_per_step() const { return d_sum / std::max(1, steps); }

bool episode_success(const MissionParams& p, const EpisodeMetrics& m) {
  if (p.mission == Mission::kNavigate) {
    return m.steps > 0 && m.landmarks_occupied == p.num_landmarks;
  }
  return m.captures > 0;
}

bool mission_success(const MissionParams& p, const EpisodeMetrics& m, const SuccessRule& rule) {
  return episode_success(p, m) && m.collisions <= rule.max_collisions &&
         m.obstacle_contacts <= rule.max_obstacle_contacts;
}

std::string trajectory_row(int episode, int step, int uav, Vec2 p, Vec2 v, Vec2 u) {
  char buf[256];
  const int len = std::snprintf(buf, sizeof buf, "%d,%d,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                                episode, step, uav, p.x, p.y, v.x, v.y, u.x, u.y);
  return std::string(
      buf, static_cast<std::size_t>(std::clamp(len, 0, static_cast<int>(sizeof buf) - 1)));
}

}  // namespace swarm::world
