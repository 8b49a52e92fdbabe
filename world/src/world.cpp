// MPE2 / PettingZoo v3 physics, observations, rewards and metrics (spec: world.md).
// Floating-point operations follow the reference's order wherever it matters, so the golden
// episodes replay with zero difference (conformance_* tests, tests/world/CMakeLists.txt).
#include "swarm/world/world.hpp"

#include "swarm/world/limits.hpp"

#include "local_observation.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace swarm::world {
namespace {

// exp(z) underflows to exactly 0 for z below about -745.13, so softplus(z) is exactly 0
// there and the pair can be skipped without changing a bit of the result.
constexpr double kSoftplusZeroBelow = -746.0;

// Stable softplus, the same branches as numpy's logaddexp(0, z).
inline double softplus(double z) {
  if (z > 0.0) return z + std::log1p(std::exp(-z));
  return std::log1p(std::exp(z));
}

// Adds the contact force between entities at pa and pb (radii sum dmin) to fa and fb
// (either may be null when that entity is immovable). Coincident centres (dist == 0) give
// 0/0 in the reference; here they give no force, so no NaN can enter the state.
inline void contact(const MissionParams& prm, Vec2 pa, Vec2 pb, double dmin, Vec2* fa,
                    Vec2* fb) {
  const Vec2 d = pa - pb;
  const double dist = norm(d);
  const double k = prm.contact_margin;
  const double z = -(dist - dmin) / k;
  if (z < kSoftplusZeroBelow || dist == 0.0) return;
  const double pen = softplus(z) * k;
  const Vec2 f{((prm.contact_force * d.x) / dist) * pen, ((prm.contact_force * d.y) / dist) * pen};
  if (fa) *fa = f + *fa;
  if (fb) *fb = Vec2{-f.x, -f.y} + *fb;
}

inline bool overlap(Vec2 a, Vec2 b, double dmin) { return norm(a - b) < dmin; }

// MPE's bound() penalty for leaving the arena, per coordinate magnitude x.
inline double bound_penalty(double x) {
  if (x < 0.9) return 0.0;
  if (x < 1.0) return (x - 0.9) * 10.0;
  return std::min(std::exp(2.0 * x - 2.0), 10.0);
}

}  // namespace

const char* to_string(Mission m) { return m == Mission::kNavigate ? "navigate" : "roundup"; }
const char* to_string(RewardScheme r) {
  switch (r) {
    case RewardScheme::kStandard: return "standard";
    case RewardScheme::kPaper: return "paper";
    case RewardScheme::kAlloc: return "alloc";
  }
  return "?";
}
const char* to_string(Role r) {
  switch (r) {
    case Role::kUav: return "uav";
    case Role::kPursuer: return "pursuer";
    case Role::kTarget: return "target";
  }
  return "?";
}
Mission mission_from_string(const std::string& s) {
  if (s == "navigate") return Mission::kNavigate;
  if (s == "roundup") return Mission::kRoundup;
  throw std::invalid_argument("unknown mission '" + s + "' (navigate, roundup)");
}
RewardScheme reward_scheme_from_string(const std::string& s) {
  if (s == "standard") return RewardScheme::kStandard;
  if (s == "paper") return RewardScheme::kPaper;
  if (s == "alloc") return RewardScheme::kAlloc;
  throw std::invalid_argument("unknown reward scheme '" + s + "' (standard, paper, alloc)");
}
Role role_from_string(const std::string& s) {
  if (s == "uav") return Role::kUav;
  if (s == "pursuer") return Role::kPursuer;
  if (s == "target") return Role::kTarget;
  throw std::invalid_argument("unknown role '" + s + "' (uav, pursuer, target)");
}

MissionParams default_params(Mission m) {
  MissionParams p;
  p.mission = m;
  if (m == Mission::kRoundup) {
    p.num_uavs = 3;
    p.num_targets = 1;
    p.num_obstacles = 2;
    p.num_landmarks = 0;
    p.uav = AgentKind{0.075, 3.0, 1.0};
    p.target = AgentKind{0.05, 4.0, 1.3};
  } else {
    p.num_uavs = 3;
    p.num_landmarks = 3;
    p.num_targets = 0;
    p.num_obstacles = 0;
  }
  return p;
}

void validate(const MissionParams& p) {
  auto check = [](bool ok, const char* field, const char* rule) {
    if (!ok) throw std::invalid_argument(std::string(field) + ": must be " + rule);
  };
  auto kind_ok = [](const AgentKind& k) {
    return std::isfinite(k.size) && k.size > 0 && std::isfinite(k.accel) && k.accel >= 0 &&
           std::isfinite(k.max_speed) && k.max_speed >= 0;
  };
  // Limits: swarm/world/limits.hpp (the DDS messages carry at most these).
  static_assert(kMaxAgents == 128 && kMaxPlaces == 128, "update the messages below");
  if (p.mission == Mission::kNavigate) {
    check(p.num_uavs >= 1 && p.num_uavs <= kMaxAgents, "uavs", "in [1, 128]");
    check(p.num_landmarks >= 1 && p.num_landmarks <= kMaxPlaces, "landmarks", "in [1, 128]");
  } else {
    check(p.num_uavs >= 1 && p.num_uavs < kMaxAgents, "pursuers", "in [1, 127]");
    check(p.num_targets >= 1 && p.num_uavs + p.num_targets <= kMaxAgents, "targets",
          ">= 1, with pursuers + targets at most 128");
    check(p.num_obstacles >= 0 && p.num_obstacles <= kMaxPlaces, "obstacles", "in [0, 128]");
  }
  check(kind_ok(p.uav), "uav", "size > 0, accel >= 0, max_speed >= 0");
  check(kind_ok(p.target), "target", "size > 0, accel >= 0, max_speed >= 0");
  check(p.landmark_size > 0 && p.obstacle_size > 0, "landmark_size/obstacle_size", "> 0");
  check(p.occupy_radius > 0, "occupy_radius", "> 0");
  check(p.dt > 0 && p.dt <= 1.0, "dt", "in (0, 1] s");
  check(p.damping >= 0 && p.damping < 1.0, "damping", "in [0, 1)");
  check(p.contact_force >= 0, "contact_force", ">= 0");
  check(p.contact_margin > 0, "contact_margin", "> 0");
  check(p.agent_spawn > 0 && p.landmark_spawn > 0 && p.obstacle_spawn > 0, "spawn", "> 0");
  // Random sequential placement of discs of diameter s (centres in a square of side 2a, so
  // the discs in one of side 2a + s) jams near 55 % of that area covered; at most 30 % keeps
  // every reset far from jamming (tests/world/test_spawn_separation.cpp).
  const double side = 2.0 * p.agent_spawn + p.spawn_separation;
  const double disc = 0.25 * 3.14159265358979 * p.spawn_separation * p.spawn_separation;
  check(std::isfinite(p.spawn_separation) && p.spawn_separation >= 0 &&
            num_agents(p) * disc <= 0.3 * side * side,
        "spawn_separation",
        ">= 0 m, with agents x pi (spawn_separation / 2)^2 at most 30 % of (2 agent_spawn + spawn_separation)^2");
  check(p.episode_length >= 1 && p.episode_length <= kMaxEpisodeLength, "episode_length",
        "in [1, 1000000]");
  check(p.reward != RewardScheme::kAlloc || p.mission == Mission::kNavigate, "reward",
        "standard or paper in roundup (alloc is a navigate reading)");
  check(std::isfinite(p.reward_margin) && p.reward_margin >= 0 && p.reward_margin <= 1.0,
        "reward_margin", "in [0, 1] m");
  check(!p.strike || p.mission == Mission::kRoundup, "strike", "false outside roundup");
  check(p.group_size == 0 || p.mission == Mission::kNavigate ||
            (p.group_size >= 1 && p.group_size <= kMaxGroupSize && p.num_targets <= kMaxGroupTargets &&
             p.num_uavs == p.group_size * p.num_targets),
        "group_size", "0, or in roundup in [1, 8] with pursuers = group_size x targets and at most 4 targets");
  check(p.group_size == 0 || p.mission == Mission::kRoundup ||
            (p.group_size >= 1 && p.group_size <= kMaxGroupSize && p.num_uavs % p.group_size == 0 &&
             p.num_uavs <= kMaxNavGroupUavs &&
             p.num_landmarks == p.num_uavs),
        "group_size", "0, or in navigate in [1, 8] with uavs = landmarks = group_size x groups and at most 12 UAVs");
  const Observation& o = p.observation;
  if (o.kind == ObservationKind::kLocal) {
    check(p.mission == Mission::kNavigate && p.group_size == 0, "observation",
          "full (kind: local is for navigate without groups)");
    check(o.neighbours >= 0 && o.neighbours <= kMaxLocalSlots, "observation.neighbours", "in [0, 16]");
    check(o.landmarks >= 1 && o.landmarks <= kMaxLocalSlots, "observation.landmarks", "in [1, 16]");
    check(std::isfinite(o.range) && o.range > 0 && o.range <= 1000.0, "observation.range", "in (0, 1000] m");
  } else {
    check(o.neighbours == 0 && o.landmarks == 0 && o.range == 0.0, "observation",
          "kind: local to give neighbours, landmarks or range");
  }
  check(episode_record_bytes(p.episode_length, num_agents(p)) <= kMaxEpisodeBytes,
        "episode_length", "such that (episode_length + 1) x agents x 64 bytes fits in 1 GiB");
}

int num_agents(const MissionParams& p) {
  return p.mission == Mission::kNavigate ? p.num_uavs : p.num_uavs + p.num_targets;
}
int num_fixed(const MissionParams& p) {
  return p.mission == Mission::kNavigate ? p.num_landmarks : p.num_obstacles;
}
Role role_of(const MissionParams& p, int agent) {
  if (p.mission == Mission::kNavigate) return Role::kUav;
  return agent < p.num_uavs ? Role::kPursuer : Role::kTarget;
}
const AgentKind& kind_of(const MissionParams& p, int agent) {
  return role_of(p, agent) == Role::kTarget ? p.target : p.uav;
}

std::string to_string(const Observation& o) {
  if (o.kind == ObservationKind::kFull) return "full";
  char buf[96];
  std::snprintf(buf, sizeof buf, "local neighbours=%d landmarks=%d range=%.17g", o.neighbours, o.landmarks, o.range);
  return buf;
}

int obs_dim(const MissionParams& p, int agent) {
  if (p.observation.kind == ObservationKind::kLocal) {
    return 4 + kLocalNeighbourSlot * p.observation.neighbours + kLocalLandmarkSlot * p.observation.landmarks;
  }
  const int n = num_agents(p);
  const int base = 4 + 2 * num_fixed(p) + 2 * (n - 1);
  if (p.mission == Mission::kNavigate) return base + 2 * (n - 1);  // + comm of others
  // Roundup: + velocity of every other target (MPE: every other non-adversary).
  const int other_targets = p.num_targets - (role_of(p, agent) == Role::kTarget ? 1 : 0);
  return base + 2 * other_targets;
}

std::string obs_layout(const MissionParams& p, int agent) {
  if (p.observation.kind == ObservationKind::kLocal) {
    return "v2,p2,neighbours" + std::to_string(p.observation.neighbours) + "x5,landmarks" +
           std::to_string(p.observation.landmarks) + "x3";
  }
  const int n = num_agents(p);
  const int f = num_fixed(p);
  std::string s = "v2,p2,";
  if (p.mission == Mission::kNavigate) {
    s += "rel_landmarks" + std::to_string(2 * f) + ",rel_others" + std::to_string(2 * (n - 1)) +
         ",comm" + std::to_string(2 * (n - 1));
  } else {
    s += "rel_obstacles" + std::to_string(2 * f) + ",rel_others" + std::to_string(2 * (n - 1));
    const int other_targets = p.num_targets - (role_of(p, agent) == Role::kTarget ? 1 : 0);
    if (other_targets > 0) s += ",v_targets" + std::to_string(2 * other_targets);
  }
  return s;
}

State reset(const MissionParams& p, Rng& rng) {
  State s;
  const int n = num_agents(p);
  const int f = num_fixed(p);
  s.p.resize(n);
  s.v.assign(n, Vec2{});
  s.fixed.resize(f);
  const double sep2 = p.spawn_separation * p.spawn_separation;
  // Without spawn_separation one draw per agent (MPE, the golden episodes' stream); with it
  // an agent is drawn again until it is that far from every agent before it. validate()
  // keeps the discs to 30 % of the square, well short of jamming, so a free place is hit
  // within a few hundred draws; should 10,000 not do, the last draw stays.
  for (int i = 0; i < n; ++i) {
    Vec2& a = s.p[static_cast<std::size_t>(i)];
    auto too_close = [&] {
      for (int j = 0; j < i; ++j) {
        const double dx = a.x - s.p[static_cast<std::size_t>(j)].x;
        const double dy = a.y - s.p[static_cast<std::size_t>(j)].y;
        if (dx * dx + dy * dy < sep2) return true;
      }
      return false;
    };
    int draws = 0;
    do {
      a.x = rng.uniform(-p.agent_spawn, p.agent_spawn);
      a.y = rng.uniform(-p.agent_spawn, p.agent_spawn);
    } while (sep2 > 0.0 && ++draws < 10000 && too_close());
  }
  const double r = p.mission == Mission::kNavigate ? p.landmark_spawn : p.obstacle_spawn;
  for (auto& l : s.fixed) {
    l.x = rng.uniform(-r, r);
    l.y = rng.uniform(-r, r);
  }
  s.force.assign(n, Vec2{});
  s.struck_at.assign(p.mission == Mission::kRoundup ? static_cast<std::size_t>(p.num_targets) : 0, 0);
  s.t = 0;
  return s;
}

int step(const MissionParams& p, State& s, const Vec2* u) {
  const int n = num_agents(p);
  if (static_cast<int>(s.force.size()) != n) s.force.assign(n, Vec2{});
  if (p.strike && s.struck_at.size() != static_cast<std::size_t>(p.num_targets)) {
    s.struck_at.assign(static_cast<std::size_t>(p.num_targets), 0);
  }
  // With strike, a target struck before this step is out of the world: no force acts on it
  // and it exerts none (a target is struck at the end of a step, so before this one).
  auto out = [&](int i) { return i >= p.num_uavs && p.mission == Mission::kRoundup && struck(p, s, i); };
  int repaired = 0;
  // Action forces: F = u * accel, u clamped to [-1,1]; non-finite components become 0.
  for (int i = 0; i < n; ++i) {
    double ux = u[i].x;
    double uy = u[i].y;
    if (!std::isfinite(ux)) ux = 0.0, ++repaired;
    if (!std::isfinite(uy)) uy = 0.0, ++repaired;
    if (ux > 1.0 || ux < -1.0) ux = std::clamp(ux, -1.0, 1.0), ++repaired;
    if (uy > 1.0 || uy < -1.0) uy = std::clamp(uy, -1.0, 1.0), ++repaired;
    const double accel = kind_of(p, i).accel;
    s.force[i] = Vec2{ux * accel, uy * accel};
  }
  // Contact forces, pairs (a, b), a < b in entity order: agents, then fixed entities.
  // Navigate landmarks do not collide; roundup obstacles do but never move.
  const bool obstacles_collide = p.mission == Mission::kRoundup;
  const int f = num_fixed(p);
  for (int a = 0; a < n; ++a) {
    if (p.strike && out(a)) continue;
    const double size_a = kind_of(p, a).size;
    for (int b = a + 1; b < n; ++b) {
      if (p.strike && out(b)) continue;
      contact(p, s.p[a], s.p[b], size_a + kind_of(p, b).size, &s.force[a], &s.force[b]);
    }
    if (obstacles_collide) {
      for (int k = 0; k < f; ++k) {
        contact(p, s.p[a], s.fixed[k], size_a + p.obstacle_size, &s.force[a], nullptr);
      }
    }
  }
  // Integration, PettingZoo v3 order: position from the old velocity, then damping, force,
  // speed cap. Mass is 1 for every entity.
  for (int i = 0; i < n; ++i) {
    if (p.strike && out(i)) continue;  // struck: stays where it was struck, at rest
    Vec2& pos = s.p[i];
    Vec2& vel = s.v[i];
    pos += vel * p.dt;
    vel = vel * (1.0 - p.damping);
    vel += s.force[i] * p.dt;
    const double max_speed = kind_of(p, i).max_speed;
    if (max_speed > 0.0) {
      const double speed = std::sqrt(vel.x * vel.x + vel.y * vel.y);
      if (speed > max_speed) vel = Vec2{vel.x / speed * max_speed, vel.y / speed * max_speed};
    }
  }
  ++s.t;
  if (p.strike) {
    // A capture (a pursuer overlapping a target, as metrics() counts it) strikes the target.
    const double capture_dist = p.uav.size + p.target.size;
    for (int t = p.num_uavs; t < n; ++t) {
      if (struck(p, s, t)) continue;
      for (int a = 0; a < p.num_uavs; ++a) {
        if (overlap(s.p[t], s.p[a], capture_dist)) {
          s.struck_at[static_cast<std::size_t>(t - p.num_uavs)] = s.t;
          s.v[t] = Vec2{};
          break;
        }
      }
    }
  }
  return repaired;
}

void observe(const MissionParams& p, int agent, const AgentsView& view, float* out) {
  if (p.observation.kind == ObservationKind::kLocal) {
    observe_local(p, agent, view, out);
    return;
  }
  const int n = num_agents(p);
  const int f = num_fixed(p);
  const Vec2 own = view.p[agent];
  out = put(out, view.v[agent]);
  out = put(out, own);
  for (int k = 0; k < f; ++k) out = put(out, view.fixed[k] - own);
  for (int j = 0; j < n; ++j) {
    if (j != agent) out = put(out, view.p[j] - own);
  }
  if (p.mission == Mission::kNavigate) {
    // Communication channels of the others: always silent in this mission.
    std::fill(out, out + 2 * (n - 1), 0.0f);
    return;
  }
  for (int j = p.num_uavs; j < n; ++j) {
    if (j != agent) out = put(out, view.v[j]);
  }
}

void observe_all(const MissionParams& p, const State& s, std::vector<float>& out) {
  const int n = num_agents(p);
  std::size_t total = 0;
  for (int i = 0; i < n; ++i) total += obs_dim(p, i);
  out.resize(total);
  const AgentsView view{s.p.data(), s.v.data(), s.fixed.data()};
  float* dst = out.data();
  for (int i = 0; i < n; ++i) {
    observe(p, i, view, dst);
    dst += obs_dim(p, i);
  }
}

namespace {

// The paper's collaborative allocation (section 5.1; docs/world.md, "alloc"):
// 1. a landmark is covered when its nearest UAV (lowest index on a tie) is closer than
//    occupy_radius; that UAV earns +10 for it (one UAV may cover several landmarks, the
//    paper's Fig. 6(b)), unless it overlaps another UAV: a collision voids its bonuses;
// 2. the UAVs that cover nothing are matched greedily with the uncovered landmarks, the
//    closest free pair first ("the second nearest landmark"); a matched UAV gets -0.1 d;
//    a UAV left without a landmark gets 0;
// 3. -10 for every other UAV closer than 2 * uav.size + reward_margin (reward_margin_ramp:
//    -10 only when overlapping, falling linearly to 0 across the margin).
void alloc_rewards(const MissionParams& p, const State& s, double* out) {
  const int n = p.num_uavs;
  const int nl = static_cast<int>(s.fixed.size());
  const double dmin = 2.0 * p.uav.size;
  const double dwarn = dmin + p.reward_margin;
  thread_local std::vector<int> covers;    // landmark -> covering UAV or -1
  thread_local std::vector<char> busy;     // UAV covers a landmark or is matched
  thread_local std::vector<char> taken;    // landmark covered or matched
  covers.assign(static_cast<std::size_t>(nl), -1);
  busy.assign(static_cast<std::size_t>(n), 0);
  taken.assign(static_cast<std::size_t>(nl), 0);
  for (int i = 0; i < n; ++i) out[i] = 0.0;
  for (int l = 0; l < nl; ++l) {
    int best = 0;
    double bd = norm(s.p[0] - s.fixed[l]);
    for (int i = 1; i < n; ++i) {
      const double d = norm(s.p[i] - s.fixed[l]);
      if (d < bd) bd = d, best = i;
    }
    if (bd < p.occupy_radius) {
      covers[l] = best;
      busy[best] = 1;
      taken[l] = 1;
    }
  }
  for (int i = 0; i < n; ++i) {
    bool collides = false;
    for (int j = 0; j < n; ++j) {
      if (j == i) continue;
      const double d = norm(s.p[j] - s.p[i]);
      collides = collides || d < dmin;
      if (d < dmin || (d < dwarn && !p.reward_margin_ramp)) {
        out[i] -= 10.0;
      } else if (d < dwarn) {
        out[i] -= 10.0 * (dwarn - d) / p.reward_margin;
      }
    }
    if (collides) continue;
    for (int l = 0; l < nl; ++l) {
      if (covers[l] == i) out[i] += 10.0;
    }
  }
  for (;;) {  // greedy matching of the free UAVs with the uncovered landmarks
    int bi = -1, bl = -1;
    double bd = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i) {
      if (busy[i]) continue;
      for (int l = 0; l < nl; ++l) {
        if (taken[l]) continue;
        const double d = norm(s.p[i] - s.fixed[l]);
        if (d < bd) bd = d, bi = i, bl = l;
      }
    }
    if (bi < 0) break;
    busy[bi] = 1;
    taken[bl] = 1;
    out[bi] -= 0.1 * bd;
  }
}

void navigate_rewards(const MissionParams& p, const State& s, RewardScheme scheme,
                      double* out) {
  const int n = p.num_uavs;
  const double dmin = 2.0 * p.uav.size;
  if (scheme == RewardScheme::kStandard) {
    double g = 0.0;
    for (const Vec2& lm : s.fixed) {
      double best = std::numeric_limits<double>::infinity();
      for (int i = 0; i < n; ++i) best = std::min(best, norm(s.p[i] - lm));
      g -= best;
    }
    for (int i = 0; i < n; ++i) {
      double local = 0.0;
      for (int j = 0; j < n; ++j) {
        if (j != i && overlap(s.p[j], s.p[i], dmin)) local -= 1.0;
      }
      out[i] = g * 0.5 + local * 0.5;
    }
    return;
  }
  if (scheme == RewardScheme::kAlloc) {
    alloc_rewards(p, s, out);
    return;
  }
  // Paper, Eq. 3 per UAV plus -10 per collision with another UAV.
  for (int i = 0; i < n; ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (const Vec2& lm : s.fixed) best = std::min(best, norm(s.p[i] - lm));
    double r = best >= p.occupy_radius ? -0.1 * best : 10.0;
    for (int j = 0; j < n; ++j) {
      if (j != i && overlap(s.p[j], s.p[i], dmin)) r -= 10.0;
    }
    out[i] = r;
  }
}

void roundup_rewards(const MissionParams& p, const State& s, RewardScheme scheme,
                     double* out) {
  const int np = p.num_uavs;
  const int n = num_agents(p);
  const double capture_dist = p.uav.size + p.target.size;
  int capture_pairs = 0;
  for (int t = np; t < n; ++t) {
    if (struck_before(p, s, t)) continue;
    for (int a = 0; a < np; ++a) capture_pairs += overlap(s.p[t], s.p[a], capture_dist);
  }
  for (int t = np; t < n; ++t) {
    double r = 0.0;
    if (struck_before(p, s, t)) {
      out[t] = 0.0;  // out of the world
      continue;
    }
    for (int a = 0; a < np; ++a) {
      if (overlap(s.p[a], s.p[t], capture_dist)) r -= 10.0;
      // Paper Eq. 5: the target gains 0.1 x its distance to each pursuer.
      if (scheme == RewardScheme::kPaper) r += 0.1 * norm(s.p[t] - s.p[a]);
    }
    r -= bound_penalty(std::abs(s.p[t].x));
    r -= bound_penalty(std::abs(s.p[t].y));
    out[t] = r;
  }
  for (int a = 0; a < np; ++a) {
    if (scheme == RewardScheme::kStandard) {
      out[a] = 10.0 * capture_pairs;  // shared team reward, as MPE's simple_tag
      continue;
    }
    // Paper Eq. 7: +1/distance to each target, or +10 when touching it; -10 per
    // collision with another pursuer or with an obstacle.
    double r = 0.0;
    for (int t = np; t < n; ++t) {
      if (struck_before(p, s, t)) continue;
      const double d = norm(s.p[a] - s.p[t]);
      r += d < capture_dist ? 10.0 : 1.0 / d;
    }
    for (int b = 0; b < np; ++b) {
      if (b != a && overlap(s.p[a], s.p[b], 2.0 * p.uav.size)) r -= 10.0;
    }
    for (const Vec2& o : s.fixed) {
      if (overlap(s.p[a], o, p.uav.size + p.obstacle_size)) r -= 10.0;
    }
    out[a] = r;
  }
}

}  // namespace

void rewards(const MissionParams& p, const State& s, RewardScheme scheme, double* out) {
  if (p.mission == Mission::kNavigate) {
    navigate_rewards(p, s, scheme, out);
  } else {
    roundup_rewards(p, s, scheme, out);
  }
}

StepMetrics metrics(const MissionParams& p, const State& s) {
  StepMetrics m;
  const int np = p.num_uavs;
  const double uav_dmin = 2.0 * p.uav.size;
  for (int a = 0; a < np; ++a) {
    for (int b = a + 1; b < np; ++b) m.uav_collisions += overlap(s.p[a], s.p[b], uav_dmin);
  }
  if (p.mission == Mission::kNavigate) {
    for (const Vec2& lm : s.fixed) {
      double best = std::numeric_limits<double>::infinity();
      for (int i = 0; i < np; ++i) best = std::min(best, norm(s.p[i] - lm));
      m.nearest_sum += best;
      m.landmarks_occupied += best < p.occupy_radius;
    }
    // Original MPE reward summed over agents: each gets -D_t - c_i, with c_i counting
    // itself among the agents it overlaps (spec section 8).
    m.literature_reward = -np * m.nearest_sum - np - 2.0 * m.uav_collisions;
    return m;
  }
  const int n = num_agents(p);
  const double capture_dist = p.uav.size + p.target.size;
  for (int a = 0; a < np; ++a) {
    for (const Vec2& o : s.fixed) {
      m.obstacle_contacts += overlap(s.p[a], o, p.uav.size + p.obstacle_size);
    }
  }
  for (int t = np; t < n; ++t) {
    if (struck_before(p, s, t)) continue;
    if (struck(p, s, t)) ++m.strikes;  // struck in this step
    double best = std::numeric_limits<double>::infinity();
    for (int a = 0; a < np; ++a) {
      const double d = norm(s.p[a] - s.p[t]);
      best = std::min(best, d);
      m.captures += d < capture_dist;
    }
    m.nearest_sum += best;
  }
  // The pursuers' standard (MPE simple_tag) reward, summed over the pursuers.
  m.literature_reward = 10.0 * m.captures * np;
  return m;
}

int targets_struck(const MissionParams& p, const State& s) {
  int k = 0;
  if (!p.strike) return 0;
  for (int at : s.struck_at) k += at > 0 ? 1 : 0;
  return k;
}

Vec2 mpe_action_to_u(const double* a5) {
  double c[5];
  for (int i = 0; i < 5; ++i) c[i] = std::clamp(a5[i], 0.0, 1.0);
  return Vec2{c[2] - c[1], c[4] - c[3]};
}

}  // namespace swarm::world
