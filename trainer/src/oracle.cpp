// The scripted reference policy. Gains are derived from the mission's physics so the
// controller stays tuned when dt, damping or accel change.
#include "swarm/trainer/oracle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace swarm::trainer {
namespace {

using world::Vec2;

// Closed-loop double pole of the navigate PD controller, per step. 0.5 settles a UAV
// within 2 cm of a landmark 2 m away in about 15 steps without overshoot at the standard
// physics (tests/policy/test_oracle.cpp); larger is slower, smaller rings once saturated.
constexpr double kNavigatePole = 0.5;
// Pursuers and targets steer at full thrust; the PD gains below only shape the direction
// (position error in m against velocity in m/s).
constexpr double kPursueKp = 4.0;
constexpr double kPursueKd = 0.5;
// Keep-out band around obstacles, m beyond contact, where agents are pushed away.
constexpr double kObstacleMargin = 0.1;
// The target starts to turn back this far from the centre, m (MPE's bound() starts at 0.9).
constexpr double kBoundary = 0.8;

// Scales u so that max(|u.x|, |u.y|) <= 1 while keeping its direction.
Vec2 fit_square(Vec2 u) {
  const double m = std::max(std::fabs(u.x), std::fabs(u.y));
  if (!std::isfinite(m)) return Vec2{};
  return m > 1.0 ? u * (1.0 / m) : u;
}
// Full thrust in u's direction (zero stays zero).
Vec2 full(Vec2 u) {
  const double m = std::max(std::fabs(u.x), std::fabs(u.y));
  return (m > 1e-12 && std::isfinite(m)) ? u * (1.0 / m) : Vec2{};
}

// PD gains placing both closed-loop poles of the unsaturated discrete system
//   e' = e + dt v,  v' = (1 - damping) v + dt accel u,  u = -kp e - kd v
// at `pole`: trace = 2 pole, determinant = pole^2.
void pd_gains(const world::MissionParams& p, double accel, double pole, double* kp, double* kd) {
  const double b = p.dt * accel;
  const double c = 1.0 - p.damping;
  *kd = (1.0 + c - 2.0 * pole) / b;
  *kp = (pole * pole - c + b * *kd) / (p.dt * b);
}

// Push away from obstacles within kObstacleMargin of contact, growing to 1 at contact.
Vec2 avoid_obstacles(const world::MissionParams& p, const world::State& s, int agent) {
  Vec2 push{};
  if (p.mission != world::Mission::kRoundup) return push;
  const double reach = world::kind_of(p, agent).size + p.obstacle_size;
  for (const Vec2& o : s.fixed) {
    const Vec2 d = s.p[agent] - o;
    const double dist = world::norm(d);
    const double gap = dist - reach;
    if (gap < kObstacleMargin && dist > 1e-9) {
      push += d * ((kObstacleMargin - gap) / kObstacleMargin / dist);
    }
  }
  return push;
}

void navigate(const world::MissionParams& p, const world::State& s, Vec2* u) {
  const int n = world::num_agents(p);
  const int l = static_cast<int>(s.fixed.size());
  std::vector<double> cost(static_cast<std::size_t>(n) * l);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < l; ++k) cost[i * l + k] = world::norm(s.p[i] - s.fixed[k]);
  }
  const std::vector<int> goal = l > 0 ? min_cost_assignment(cost, n, l) : std::vector<int>(n, -1);
  double kp = 0.0;
  double kd = 0.0;
  pd_gains(p, p.uav.accel, kNavigatePole, &kp, &kd);
  for (int i = 0; i < n; ++i) {
    const Vec2 error = goal[i] >= 0 ? s.fixed[goal[i]] - s.p[i] : Vec2{};
    u[i] = fit_square(error * kp - s.v[i] * kd);
  }
}

void roundup(const world::MissionParams& p, const world::State& s, Vec2* u) {
  const int n = world::num_agents(p);
  const int pursuers = p.num_uavs;
  // Pursuer top speed, m/s; without a cap, the terminal speed under full thrust.
  const double speed =
      p.uav.max_speed > 0 ? p.uav.max_speed : p.uav.accel * p.dt / std::max(p.damping, 1e-3);
  for (int i = 0; i < pursuers; ++i) {
    int best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    for (int t = pursuers; t < n; ++t) {
      const double d = world::norm(s.p[t] - s.p[i]);
      if (d < best_d) best_d = d, best = t;
    }
    if (best < 0) {
      u[i] = fit_square(s.v[i] * -1.0);
      continue;
    }
    const Vec2 aim = s.p[best] + s.v[best] * (best_d / speed);
    u[i] = full((aim - s.p[i]) * kPursueKp - s.v[i] * kPursueKd + avoid_obstacles(p, s, i));
  }
  for (int t = pursuers; t < n; ++t) {
    int near = -1;
    double near_d = std::numeric_limits<double>::infinity();
    for (int i = 0; i < pursuers; ++i) {
      const double d = world::norm(s.p[t] - s.p[i]);
      if (d < near_d) near_d = d, near = i;
    }
    Vec2 away{};
    if (near >= 0 && near_d > 1e-9) away = (s.p[t] - s.p[near]) * (1.0 / near_d);
    // Turn back before MPE's boundary penalty (|x| > 0.9) starts, harder the further out.
    Vec2 inward{};
    const Vec2 q = s.p[t];
    if (std::fabs(q.x) > kBoundary)
      inward.x = -std::copysign((std::fabs(q.x) - kBoundary) * 10.0, q.x);
    if (std::fabs(q.y) > kBoundary)
      inward.y = -std::copysign((std::fabs(q.y) - kBoundary) * 10.0, q.y);
    u[t] = full(away + inward + avoid_obstacles(p, s, t) * 2.0);
  }
}

}  // namespace

std::vector<int> min_cost_assignment(const std::vector<double>& cost, int rows, int cols) {
  if (rows < 0 || cols < 0 || cost.size() != static_cast<std::size_t>(rows) * cols) {
    throw std::invalid_argument("min_cost_assignment: cost is not rows x cols");
  }
  if (rows == 0 || cols == 0) return std::vector<int>(rows, -1);
  if (rows > cols) {
    // Assign every column a row on the transpose, then invert.
    std::vector<double> t(cost.size());
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < cols; ++c) t[c * rows + r] = cost[r * cols + c];
    }
    const std::vector<int> col_to_row = min_cost_assignment(t, cols, rows);
    std::vector<int> out(rows, -1);
    for (int c = 0; c < cols; ++c) out[col_to_row[c]] = c;
    return out;
  }
  // Shortest augmenting paths with row potentials pot_r and column potentials pot_c; index
  // 0 is a virtual column that the path search starts from. 1-based rows and columns.
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> pot_r(rows + 1, 0.0), pot_c(cols + 1, 0.0), slack(cols + 1);
  std::vector<int> row_of(cols + 1, 0), prev(cols + 1, 0);
  std::vector<char> done(cols + 1);
  for (int r = 1; r <= rows; ++r) {
    row_of[0] = r;
    int col = 0;
    std::fill(slack.begin(), slack.end(), inf);
    std::fill(done.begin(), done.end(), 0);
    do {
      done[col] = 1;
      const int row = row_of[col];
      double delta = inf;
      int next = 0;
      for (int c = 1; c <= cols; ++c) {
        if (done[c]) continue;
        const double reduced = cost[(row - 1) * cols + (c - 1)] - pot_r[row] - pot_c[c];
        if (reduced < slack[c]) slack[c] = reduced, prev[c] = col;
        if (slack[c] < delta) delta = slack[c], next = c;
      }
      for (int c = 0; c <= cols; ++c) {
        if (done[c]) {
          pot_r[row_of[c]] += delta;
          pot_c[c] -= delta;
        } else {
          slack[c] -= delta;
        }
      }
      col = next;
    } while (row_of[col] != 0);
    // Flip the augmenting path back to the virtual column.
    do {
      const int before = prev[col];
      row_of[col] = row_of[before];
      col = before;
    } while (col != 0);
  }
  std::vector<int> out(rows, -1);
  for (int c = 1; c <= cols; ++c) {
    if (row_of[c] != 0) out[row_of[c] - 1] = c - 1;
  }
  return out;
}

void oracle_actions(const world::MissionParams& p, const world::State& s, world::Vec2* u) {
  if (p.mission == world::Mission::kNavigate) {
    navigate(p, s, u);
  } else {
    roundup(p, s, u);
  }
}

}  // namespace swarm::trainer
