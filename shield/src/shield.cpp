#include "swarm/shield/shield.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace swarm::shield {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Among candidates at (nearly) the same distance from the actor's action, prefer the one
// that turns right of the line of sight to the worst threat: two UAVs that meet head-on
// then both turn to their own right and pass, instead of dodging the same way.
constexpr double kRightBias = 0.02;

// Candidate actions: rings around the actor's action (clamped to the action box), 16
// directions each. Directions are normalised integer vectors, so the set is the same on
// every IEEE-754 machine (sqrt is correctly rounded; no libm cos/sin).
constexpr double kRingRadii[] = {0.1, 0.2, 0.35, 0.5, 0.7, 1.0, 1.4, 2.0, 2.8};

std::vector<world::Vec2> candidate_offsets() {
  const int dirs[16][2] = {{1, 0},  {2, 1},  {1, 1},  {1, 2},  {0, 1},  {-1, 2},
                           {-1, 1}, {-2, 1}, {-1, 0}, {-2, -1}, {-1, -1}, {-1, -2},
                           {0, -1}, {1, -2}, {1, -1}, {2, -1}};
  std::vector<world::Vec2> out;
  for (double r : kRingRadii) {
    for (const auto& d : dirs) {
      const double len = std::sqrt(static_cast<double>(d[0] * d[0] + d[1] * d[1]));
      out.push_back({r * d[0] / len, r * d[1] / len});
    }
  }
  return out;
}

inline double clamp1(double x) { return std::isfinite(x) ? std::clamp(x, -1.0, 1.0) : 0.0; }
// The action as the world applies it, rounded to float so that it crosses the float
// ActionCommand unchanged.
inline world::Vec2 as_flown(world::Vec2 u) {
  return {static_cast<double>(static_cast<float>(clamp1(u.x))),
          static_cast<double>(static_cast<float>(clamp1(u.y)))};
}

// The world's contact force on an entity at pa from one at pb (radii sum dmin), world.cpp's
// formula (softplus penetration), mass 1: the velocity change over one step is it x dt.
inline world::Vec2 contact_force(const world::MissionParams& w, world::Vec2 pa, world::Vec2 pb,
                                 double dmin) {
  const world::Vec2 d = pa - pb;
  const double dist = std::sqrt(d.x * d.x + d.y * d.y);
  const double k = w.contact_margin;
  const double z = -(dist - dmin) / k;
  if (!(z >= -746.0) || dist == 0.0 || !std::isfinite(dist)) return {};
  const double pen = (z > 0.0 ? z + std::log1p(std::exp(-z)) : std::log1p(std::exp(z))) * k;
  return {w.contact_force * d.x / dist * pen, w.contact_force * d.y / dist * pen};
}

// The same, zero (without evaluating the softplus) beyond 40 contact margins from contact,
// where it is below 1e-17 of the contact force: for the joint prediction's many pairs.
inline world::Vec2 contact_force_near(const world::MissionParams& w, world::Vec2 pa, world::Vec2 pb,
                                      double dmin) {
  const world::Vec2 d = pa - pb;
  const double reach = dmin + 40.0 * w.contact_margin;
  if (!(d.x * d.x + d.y * d.y < reach * reach)) return {};
  return contact_force(w, pa, pb, dmin);
}

inline void cap_speed(world::Vec2& v, double max_speed) {
  if (max_speed <= 0.0) return;
  const double s = std::sqrt(v.x * v.x + v.y * v.y);
  if (s > max_speed) v = world::Vec2{v.x / s * max_speed, v.y / s * max_speed};
}

}  // namespace

void validate(const Params& p) {
  if (!std::isfinite(p.margin) || p.margin < 0.0 || p.margin > 10.0) {
    throw std::invalid_argument("margin: must be in [0, 10] m");
  }
  if (p.horizon < 1 || p.horizon > kMaxHorizon) {
    throw std::invalid_argument("horizon: must be in [1, " + std::to_string(kMaxHorizon) +
                                "] steps");
  }
}

bool shielded(const world::MissionParams& p, int agent) {
  return world::role_of(p, agent) != world::Role::kTarget;
}

Shield::Shield(const world::MissionParams& world, int agent, const Params& params)
    : world_(world), params_(params), agent_(agent) {
  validate(params_);
  const int n = world::num_agents(world_);
  if (agent < 0 || agent >= n) throw std::invalid_argument("shield: agent index out of range");
  active_ = params_.enabled && shielded(world_, agent);
  const world::AgentKind& own = world::kind_of(world_, agent);
  own_speed_cap_ = own.max_speed;
  accel_ = own.accel;
  for (int j = 0; j < n; ++j) {
    // Other UAVs of ours; never the target a pursuer must catch.
    if (j == agent || !shielded(world_, j)) continue;
    const double r = own.size + world::kind_of(world_, j).size + params_.margin;
    obstacles_.push_back({j, false, r, r * r, world::kind_of(world_, j).accel});
  }
  if (world_.mission == world::Mission::kRoundup) {
    for (int k = 0; k < world_.num_obstacles; ++k) {
      const double r = own.size + world_.obstacle_size + params_.margin;
      obstacles_.push_back({k, true, r, r * r, 0.0});
    }
  }
  predicted_.assign(obstacles_.size() * static_cast<std::size_t>(params_.horizon), {});
  offsets_ = candidate_offsets();
  // Displacement at step h + 2 per unit of a constant action from now on, per unit of
  // accel (no speed cap): dt^2 x sum over m <= h of (1 + keep + ... + keep^m).
  gain_.assign(static_cast<std::size_t>(params_.horizon), 0.0);
  {
    const double keep = 1.0 - world_.damping;
    double v = 0.0, x = 0.0;
    for (int h = 0; h < params_.horizon; ++h) {
      v = v * keep + 1.0;
      x += v;
      gain_[h] = x * world_.dt * world_.dt;
    }
  }
  prev_p_.assign(static_cast<std::size_t>(n), {});
  if (params_.crowd) {
    jq_.assign(static_cast<std::size_t>(n), {});
    jv_.assign(static_cast<std::size_t>(n), {});
    jf_.assign(static_cast<std::size_t>(n), {});
  }
  reset();
}

void Shield::reset() {
  prev_step_ = -1;
  last_changed_ = false;
  interventions_ = 0;
  last_clearance_ = kInf;
}

world::Vec2 Shield::contact_on(int j, const world::Vec2* p, const world::Vec2* fixed) const {
  if (!params_.predicts_contacts()) return {};
  const int n = world::num_agents(world_);
  const double size_j = world::kind_of(world_, j).size;
  world::Vec2 f{};
  for (int k = 0; k < n; ++k) {
    if (k != j) f += contact_force(world_, p[j], p[k], size_j + world::kind_of(world_, k).size);
  }
  if (world_.mission == world::Mission::kRoundup && fixed != nullptr) {
    for (int k = 0; k < world_.num_obstacles; ++k) {
      f += contact_force(world_, p[j], fixed[k], size_j + world_.obstacle_size);
    }
  }
  return f;
}

void Shield::remember(int step, const world::AgentsView& view) {
  for (std::size_t j = 0; j < prev_p_.size(); ++j) prev_p_[j] = view.p[j];
  prev_step_ = step;
}

void Shield::predict_jointly(const world::AgentsView& view, bool have_prev) {
  const double dt = world_.dt;
  const double keep = 1.0 - world_.damping;
  const int n = world::num_agents(world_);
  const int h_max = params_.horizon;
  const bool obstacles_collide = world_.mission == world::Mission::kRoundup && view.fixed != nullptr;
  // Velocities now (estimated as in filter()) and positions after the next step.
  for (int j = 0; j < n; ++j) {
    world::Vec2 q = view.p[j];
    world::Vec2 v{};
    if (j == agent_) {
      v = v0_;
    } else if (have_prev) {
      v = (q - prev_p_[j]) * (1.0 / dt) * keep + contact_on(j, prev_p_.data(), view.fixed) * dt;
      cap_speed(v, world::kind_of(world_, j).max_speed);
    }
    if (!world::finite(q) || !world::finite(v)) q = {kInf, kInf}, v = {};
    jq_[j] = q;
    jv_[j] = v;
  }
  // The world's order, step by step from the positions seen (k = 0): forces at the
  // positions of step t + k, positions advance with the old velocity, then the velocity
  // takes damping and force. This UAV takes part at k = 0 and 1 (its positions there do
  // not depend on its action); later its positions are the candidate's, and a candidate
  // that comes that close is unsafe anyway.
  for (int k = 0; k <= h_max; ++k) {
    const bool forces = k < h_max;  // the last velocity is not needed
    if (forces) {
      for (int j = 0; j < n; ++j) jf_[j] = {};
      const bool with_own = k <= 1;
      for (int a = 0; a < n; ++a) {
        if (a == agent_ && !with_own) continue;
        const double size_a = world::kind_of(world_, a).size;
        for (int b = a + 1; b < n; ++b) {
          if (b == agent_ && !with_own) continue;
          const world::Vec2 f =
              contact_force_near(world_, jq_[a], jq_[b], size_a + world::kind_of(world_, b).size);
          jf_[a] += f;
          jf_[b] -= f;
        }
        if (obstacles_collide) {
          for (int m = 0; m < world_.num_obstacles; ++m)
            jf_[a] += contact_force_near(world_, jq_[a], view.fixed[m], size_a + world_.obstacle_size);
        }
      }
      if (k == 1) {
        own_contact_dv2_ = jf_[agent_] * dt;
        if (!world::finite(own_contact_dv2_)) own_contact_dv2_ = {};
      }
    }
    for (int j = 0; j < n; ++j) {
      if (j == agent_) {
        jq_[j] = p1_;  // used at k = 1 only
        continue;
      }
      jq_[j] += jv_[j] * dt;
      if (forces) {
        jv_[j] = jv_[j] * keep + jf_[j] * dt;
        cap_speed(jv_[j], world::kind_of(world_, j).max_speed);
        if (!world::finite(jv_[j])) jv_[j] = {};
      }
    }
    if (k >= 1) {  // positions after step t + k + 1
      for (std::size_t o = 0; o < obstacles_.size(); ++o) {
        const Obstacle& ob = obstacles_[o];
        predicted_[o * h_max + (k - 1)] = ob.fixed ? view.fixed[ob.index] : jq_[ob.index];
      }
    }
  }
}

template <class Visit>
int Shield::walk_own(world::Vec2 c, Visit&& visit) const {
  const double dt = world_.dt;
  const double keep = 1.0 - world_.damping;
  const world::Vec2 dv = c * (accel_ * dt);
  world::Vec2 p = p1_;
  world::Vec2 v = v0_ * keep + dv + own_contact_dv_;
  cap_speed(v, own_speed_cap_);
  const int h_max = params_.horizon;
  for (int h = 0; h < h_max; ++h) {
    p += v * dt;  // own position after step h + 2
    if (visit(h, p)) return h;
    v = v * keep + dv;
    if (h == 0 && params_.crowd) v += own_contact_dv2_;
    cap_speed(v, own_speed_cap_);
  }
  return h_max;
}

world::Vec2 Shield::offset(std::size_t o, int h, world::Vec2 p, world::Vec2 c) const {
  world::Vec2 d = p - predicted_[o * static_cast<std::size_t>(params_.horizon) + static_cast<std::size_t>(h)];
  if (static_cast<int>(o) == recip_) d += c * (obstacles_[o].accel * gain_[static_cast<std::size_t>(h)]);
  return d;
}

double Shield::clearance(world::Vec2 c, bool stop_if_unsafe, int* worst, double floor) const {
  double best = kInf;
  const std::size_t m = obstacles_.size();
  walk_own(c, [&](int h, world::Vec2 p) {
    for (std::size_t o = 0; o < m; ++o) {
      const Obstacle& ob = obstacles_[o];
      const world::Vec2 d = offset(o, h, p, c);
      const double d2 = d.x * d.x + d.y * d.y;
      if (stop_if_unsafe) {
        if (d2 < ob.radius2) {  // only the sign is asked for: no sqrt
          best = -1.0;
          return true;
        }
        continue;
      }
      // Only a distance below best + radius can lower the minimum: most pairs need no sqrt.
      const double t = best + ob.radius;
      if (t <= 0.0 || d2 >= t * t) continue;
      const double gap = std::sqrt(d2) - ob.radius;
      if (gap < best) {
        best = gap;
        if (worst) *worst = static_cast<int>(o);
        if (best < floor) return true;  // the caller cannot use it any more
      }
    }
    return false;
  });
  return best;
}

int Shield::first_contact(world::Vec2 c, double* gap) const {
  const std::size_t m = obstacles_.size();
  return walk_own(c, [&](int h, world::Vec2 p) {
    bool hit = false;
    double deepest = kInf;
    for (std::size_t o = 0; o < m; ++o) {
      const world::Vec2 d = offset(o, h, p, c);
      const double touch = obstacles_[o].radius - params_.margin;
      const double d2 = d.x * d.x + d.y * d.y;
      if (d2 < touch * touch) {
        hit = true;
        deepest = std::min(deepest, std::sqrt(d2) - touch);
      }
    }
    if (hit) *gap = deepest;
    return hit;
  });
}

world::Vec2 Shield::filter(int step, const world::AgentsView& view, world::Vec2 u) {
  last_changed_ = false;
  last_clearance_ = kInf;
  if (!active_ || obstacles_.empty()) {
    remember(step, view);
    return u;
  }
  const double dt = world_.dt;
  const double keep = 1.0 - world_.damping;
  const world::Vec2 p0 = view.p[agent_];
  v0_ = view.v[agent_];
  if (!world::finite(p0) || !world::finite(v0_)) {
    remember(step, view);
    return u;
  }
  p1_ = p0 + v0_ * dt;  // the action cannot change the next position (old velocity)
  own_contact_dv_ = contact_on(agent_, view.p, view.fixed) * dt;
  if (!world::finite(own_contact_dv_)) own_contact_dv_ = {};
  // The others coast (no force, damping only): their velocities are not in this UAV's
  // observation, so each is estimated from the displacement since the previous view (the
  // velocity of the last step: positions advance with the old velocity) and one step of
  // damping. With no previous view (the first step after reset, or a gap) they are taken
  // as still, which is exact right after reset (every velocity is 0 there). Holding their
  // last acceleration instead was measured worse: a swerve is not held (docs/shield.md).
  const bool have_prev = prev_step_ >= 0 && step == prev_step_ + 1;
  const int h_max = params_.horizon;
  own_contact_dv2_ = {};
  if (params_.crowd) {
    predict_jointly(view, have_prev);
  } else {
  for (std::size_t o = 0; o < obstacles_.size(); ++o) {
    const Obstacle& ob = obstacles_[o];
    world::Vec2 q = ob.fixed ? view.fixed[ob.index] : view.p[ob.index];
    world::Vec2 v{};
    world::Vec2 push{};  // the contact force it gets now (m/s^2)
    if (!ob.fixed) {
      const double cap = world::kind_of(world_, ob.index).max_speed;
      if (have_prev) {
        v = (q - prev_p_[ob.index]) * (1.0 / dt) * keep +
            contact_on(ob.index, prev_p_.data(), view.fixed) * dt;
        cap_speed(v, cap);
      }
      push = contact_on(ob.index, view.p, view.fixed);
    }
    if (!world::finite(q) || !world::finite(v) || !world::finite(push)) q = {kInf, kInf}, v = {}, push = {};
    q += v * dt;  // step 1
    const double cap = ob.fixed ? 0.0 : world::kind_of(world_, ob.index).max_speed;
    for (int h = 0; h < h_max; ++h) {
      v = v * keep + (h == 0 ? push * dt : world::Vec2{});
      if (h == 0) cap_speed(v, cap);
      q += v * dt;
      predicted_[o * h_max + h] = q;
    }
  }
  }
  remember(step, view);

  const world::Vec2 uc = as_flown(u);
  int worst = -1;
  const double c0 = clearance(uc, false, &worst);
  if (c0 >= 0.0) {
    last_clearance_ = c0;
    return u;
  }
  world::Vec2 right{};
  if (worst >= 0) {
    const Obstacle& ob = obstacles_[worst];
    const world::Vec2 rel = (ob.fixed ? view.fixed[ob.index] : view.p[ob.index]) - p0;
    const double len = world::norm(rel);
    if (len > 0.0 && std::isfinite(len)) right = {rel.y / len, -rel.x / len};
  }
  auto key = [&](world::Vec2 c) {
    const world::Vec2 d = c - uc;
    return d.x * d.x + d.y * d.y - kRightBias * (d.x * right.x + d.y * right.y);
  };
  // The nearest safe candidate.
  world::Vec2 best = uc;
  double best_key = kInf;
  bool found = false;
  for (const world::Vec2& off : offsets_) {
    const world::Vec2 c = as_flown(uc + off);
    const double k = key(c);
    if (k >= best_key) continue;  // cannot win: skip the prediction
    if (clearance(c, true, nullptr) >= 0.0) {
      best = c;
      best_key = k;
      found = true;
    }
  }
  double best_clear = c0;
  if (found) {
    best_clear = clearance(best, false, nullptr);
  } else {
    // None is safe: the one that keeps the most clearance (ties: the nearest). With
    // `crowd`, the one whose first contact (the radii touching, margin aside) comes
    // latest, then the shallowest contact there (the most clearance when none touches):
    // a candidate held constant is a pessimistic model of the later steps, so the
    // nearest contact is the one to avoid first.
    best_key = key(uc);
    // With `crowd` the worst threat, when it is a UAV of ours (its shield runs this same
    // rule), is taken to escape by the mirror of our action, so that both share the
    // escape instead of each taking the other as coasting.
    if (params_.crowd && worst >= 0 && !obstacles_[worst].fixed) {
      recip_ = worst;
      best_clear = clearance(uc, false, nullptr);
    }
    double best_depth = 0.0;  // crowd: the gap at the first contact (< 0)
    int best_hit = params_.crowd ? first_contact(uc, &best_depth) : 0;
    for (const world::Vec2& off : offsets_) {
      const world::Vec2 c = as_flown(uc + off);
      const double k = key(c);
      if (params_.crowd) {
        double depth = 0.0;
        const int hit = first_contact(c, &depth);
        if (hit < best_hit) continue;
        if (hit < params_.horizon) {
          // Both touch at the same step: the shallower contact there wins.
          if (hit == best_hit && (depth < best_depth || (depth == best_depth && k >= best_key))) continue;
          best = c;
          best_key = k;
          best_hit = hit;
          best_depth = depth;
          best_clear = clearance(c, false, nullptr);
          continue;
        }
        const double cl = clearance(c, false, nullptr, hit == best_hit ? best_clear : -kInf);
        if (hit > best_hit || cl > best_clear || (cl == best_clear && k < best_key)) {
          best = c;
          best_clear = cl;
          best_key = k;
          best_hit = hit;
        }
        continue;
      }
      const double cl = clearance(c, false, nullptr, best_clear);
      if (cl > best_clear || (cl == best_clear && k < best_key)) {
        best = c;
        best_clear = cl;
        best_key = k;
      }
    }
  }
  if (recip_ >= 0) {
    recip_ = -1;
    best_clear = clearance(best, false, nullptr);
  }
  last_clearance_ = best_clear;
  if (best == u) return u;
  last_changed_ = true;
  ++interventions_;
  return best;
}

TeamShield::TeamShield(const world::MissionParams& world, const Params& params) : params_(params) {
  const int n = world::num_agents(world);
  for (int i = 0; i < n; ++i) shields_.emplace_back(world, i, params);
}

void TeamShield::reset() {
  for (Shield& s : shields_) s.reset();
}

int TeamShield::apply(const world::State& s, world::Vec2* u) {
  const world::AgentsView view{s.p.data(), s.v.data(), s.fixed.data()};
  int changed = 0;
  for (std::size_t i = 0; i < shields_.size(); ++i) {
    u[i] = shields_[i].filter(s.t, view, u[i]);
    changed += shields_[i].last_changed() ? 1 : 0;
  }
  return changed;
}

std::uint32_t TeamShield::interventions() const {
  std::uint32_t n = 0;
  for (const Shield& s : shields_) n += s.interventions();
  return n;
}

}  // namespace swarm::shield
