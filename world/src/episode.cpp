#include "swarm/world/episode.hpp"

#include <algorithm>
#include <cmath>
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
  targets_struck = 0;
  last_strike_step = -1;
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
  targets_struck += m.strikes;
  if (m.strikes > 0) last_strike_step = step;
}

double EpisodeMetrics::d_per_step() const { return d_sum / std::max(1, steps); }

bool episode_success(const MissionParams& p, const EpisodeMetrics& m) {
  if (p.mission == Mission::kNavigate) {
    return m.steps > 0 && m.landmarks_occupied == p.num_landmarks;
  }
  if (p.strike) return all_struck(p, m);
  return m.captures > 0;
}

bool all_struck(const MissionParams& p, const EpisodeMetrics& m) {
  return p.mission == Mission::kRoundup && p.strike && m.targets_struck == p.num_targets;
}

namespace {

// Steps the pair (a, b) overlaps (b < 0: agent a and obstacle k) flying out of the contact
// with the best of 64 constant actions on the box's edge; the pair alone in the world.
int escape_steps(const MissionParams& p, const State& reset_state, int a, int b, int k) {
  const int n = num_agents(p);
  const double limit = b >= 0 ? 2.0 * p.uav.size : p.uav.size + p.obstacle_size;
  int best = p.episode_length;
  std::vector<Vec2> u(static_cast<std::size_t>(n));
  for (int d = 0; d < 64 && best > 1; ++d) {
    const double ang = 2.0 * 3.14159265358979323846 * d / 64.0;
    Vec2 dir{std::cos(ang), std::sin(ang)};
    const double scale = 1.0 / std::max(std::abs(dir.x), std::abs(dir.y));
    dir = {dir.x * scale, dir.y * scale};  // on the edge of [-1, 1]^2
    State s = reset_state;
    for (int i = 0; i < n; ++i) {  // everyone else far away from each other and the pair
      if (i == a || i == b) continue;
      s.p[i] = {1.0e4 + 100.0 * i, 1.0e4};
      s.v[i] = {0.0, 0.0};
    }
    for (std::size_t j = 0; j < s.fixed.size(); ++j) {
      if (b < 0 && static_cast<int>(j) == k) continue;
      if (p.mission == Mission::kRoundup) s.fixed[j] = {-1.0e4 - 100.0 * static_cast<double>(j), -1.0e4};
    }
    for (Vec2& x : u) x = {0.0, 0.0};
    u[static_cast<std::size_t>(a)] = dir;
    if (b >= 0) u[static_cast<std::size_t>(b)] = {-dir.x, -dir.y};
    int steps = 0;
    for (int t = 1; t <= p.episode_length && steps < best; ++t) {
      step(p, s, u.data());
      const Vec2 other = b >= 0 ? s.p[static_cast<std::size_t>(b)] : s.fixed[static_cast<std::size_t>(k)];
      if (norm(s.p[static_cast<std::size_t>(a)] - other) >= limit) break;
      ++steps;
    }
    best = std::min(best, steps);
  }
  return best;
}

}  // namespace

SpawnFloor spawn_floor(const MissionParams& p, const State& s) {
  SpawnFloor f;
  for (int a = 0; a < p.num_uavs; ++a) {
    for (int b = a + 1; b < p.num_uavs; ++b) {
      if (norm(s.p[a] - s.p[b]) >= 2.0 * p.uav.size) continue;
      ++f.uav_pairs;
      f.uav_steps += escape_steps(p, s, a, b, -1);
    }
    if (p.mission != Mission::kRoundup) continue;
    for (int k = 0; k < static_cast<int>(s.fixed.size()); ++k) {
      if (norm(s.p[a] - s.fixed[k]) >= p.uav.size + p.obstacle_size) continue;
      ++f.obstacle_pairs;
      f.obstacle_steps += escape_steps(p, s, a, -1, k);
    }
  }
  return f;
}

int counted_collisions(const EpisodeMetrics& m, const SpawnFloor& f, const SuccessRule& rule) {
  return rule.avoidable_only ? std::max(0, m.collisions - f.uav_steps) : m.collisions;
}

int counted_obstacle_contacts(const EpisodeMetrics& m, const SpawnFloor& f, const SuccessRule& rule) {
  return rule.avoidable_only ? std::max(0, m.obstacle_contacts - f.obstacle_steps) : m.obstacle_contacts;
}

bool mission_success(const MissionParams& p, const EpisodeMetrics& m, const SuccessRule& rule) {
  return mission_success(p, m, SpawnFloor{}, rule);
}

bool mission_success(const MissionParams& p, const EpisodeMetrics& m, const SpawnFloor& f,
                       const SuccessRule& rule) {
  return episode_success(p, m) && counted_collisions(m, f, rule) <= rule.max_collisions &&
         counted_obstacle_contacts(m, f, rule) <= rule.max_obstacle_contacts;
}

std::string trajectory_row(int episode, int step, int uav, Vec2 p, Vec2 v, Vec2 u) {
  char buf[256];
  const int len = std::snprintf(buf, sizeof buf, "%d,%d,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                                episode, step, uav, p.x, p.y, v.x, v.y, u.x, u.y);
  return std::string(
      buf, static_cast<std::size_t>(std::clamp(len, 0, static_cast<int>(sizeof buf) - 1)));
}

}  // namespace swarm::world
