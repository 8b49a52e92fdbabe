#include "swarm/link/validate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <string>

#include "swarm/world/limits.hpp"

namespace swarm::link {

void Refusal::set(const char* format, ...) {
  if (!ok()) return;
  va_list args;
  va_start(args, format);
  std::vsnprintf(text_, sizeof text_, format, args);
  va_end(args);
  if (text_[0] == '\0') std::snprintf(text_, sizeof text_, "refused");
}

bool LogLimit::admit(Clock::time_point now) {
  ++total_;
  if (total_ <= burst_) {
    if (total_ == burst_) next_ = now + period_;
    suppressed_ = 0;
    return true;
  }
  if (now >= next_) {
    suppressed_ = pending_;
    pending_ = 0;
    next_ = now + period_;
    return true;
  }
  ++pending_;
  return false;
}

namespace {

// The enum values the plain structs may carry straight from the wire.
constexpr int kCommands = 3;
constexpr int kKinds = 2;
constexpr int kRoles = 3;
constexpr int kLifecycles = 5;
constexpr int kOutcomes = 5;
constexpr int kObservationKinds = 2;

template <typename E>
bool known(E e, int count) {
  const int v = static_cast<int>(e);
  return v >= 0 && v < count;
}

bool in(double x, double lo, double hi) { return std::isfinite(x) && x >= lo && x <= hi; }

bool position_ok(world::Vec2 p) {
  return in(p.x, -kMaxPosition, kMaxPosition) && in(p.y, -kMaxPosition, kMaxPosition);
}

// Hex digits only ("" allowed): the FNV-1a 64 checksum of a model file.
bool hex_or_empty(const std::string& s) {
  for (const char c : s) {
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'))) {
      return false;
    }
  }
  return true;
}

// No control characters: the text is printed to an operator's terminal.
bool printable(const std::string& s) {
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) return false;
  }
  return true;
}

void check_places(const std::vector<world::Vec2>& places, int lo, Refusal& r) {
  const auto n = static_cast<int>(places.size());
  if (n < lo || n > kMaxPlaces) {
    r.set("places: %d given, must be %d..%d", n, lo, kMaxPlaces);
    return;
  }
  for (int i = 0; i < n; ++i) {
    if (!position_ok(places[i])) {
      r.set("places[%d] = (%g, %g): must be finite, within %g m", i, places[i].x, places[i].y,
            kMaxPosition);
      return;
    }
  }
}

world::Role role_of(const MissionInfo& m, int uav) {
  if (m.kind == world::Mission::kNavigate) return world::Role::kUav;
  return uav < m.num_uavs ? world::Role::kPursuer : world::Role::kTarget;
}

void check_assignments(const MissionInfo& m, int agents, Refusal& r) {
  if (static_cast<int>(m.uavs.size()) != agents) {
    r.set("uavs: %zu assignments for %d agents (num_uavs %d, num_targets %d)", m.uavs.size(),
          agents, m.num_uavs, m.num_targets);
    return;
  }
  bool seen[kMaxUavs] = {};
  for (const Assignment& a : m.uavs) {
    if (a.uav_id < 0 || a.uav_id >= agents) {
      r.set("uavs: uav_id %d outside 0..%d", a.uav_id, agents - 1);
      return;
    }
    if (seen[a.uav_id]) {
      r.set("uavs: uav_id %d assigned twice", a.uav_id);
      return;
    }
    seen[a.uav_id] = true;
    if (!known(a.role, kRoles)) {
      r.set("uavs: uav %d has unknown role value %d", a.uav_id, static_cast<int>(a.role));
      return;
    }
    if (a.role != role_of(m, a.uav_id)) {
      r.set("uavs: uav %d has role %s, the mission's agent %d is a %s", a.uav_id,
            world::to_string(a.role), a.uav_id, world::to_string(role_of(m, a.uav_id)));
      return;
    }
    if (a.model_checksum.size() > 32 || !hex_or_empty(a.model_checksum)) {
      r.set("uavs: uav %d model_checksum is not a hex checksum", a.uav_id);
      return;
    }
    const bool nav_group = m.group_size > 0 && a.role == world::Role::kUav;
    const bool in_group = nav_group || (m.group_size > 0 && a.role == world::Role::kPursuer);
    if (!in_group && (a.group != -1 || a.target != -1)) {
      r.set("uavs: uav %d has group %d and target %d, it flies in no group (-1, -1)", a.uav_id, a.group,
            a.target);
      return;
    }
    // Navigate in groups: `target` is the index of the UAV's matched landmark (in places).
    if (nav_group && (a.group < 0 || a.group >= m.num_uavs / m.group_size || a.target < 0 ||
                      a.target >= static_cast<int>(m.fixed.size()))) {
      r.set("uavs: uav %d has group %d and landmark %d: must be in [0, %d) and [0, %zu)", a.uav_id, a.group,
            a.target, m.num_uavs / m.group_size, m.fixed.size());
      return;
    }
    if (!nav_group && in_group &&
        (a.group < 0 || a.group >= m.num_targets || a.target < m.num_uavs || a.target >= agents)) {
      r.set("uavs: uav %d has group %d and target %d: must be in [0, %d) and [%d, %d)", a.uav_id, a.group,
            a.target, m.num_targets, m.num_uavs, agents);
      return;
    }
  }
  if (m.group_size == 0) return;
  if (m.kind == world::Mission::kNavigate) {
    // Every group has group_size UAVs, every landmark is matched to one UAV.
    int members[world::kMaxNavGroupUavs] = {};
    bool matched[world::kMaxNavGroupUavs] = {};
    for (const Assignment& a : m.uavs) {
      if (matched[a.target]) {
        r.set("uavs: landmark %d is matched to two UAVs", a.target);
        return;
      }
      matched[a.target] = true;
      ++members[a.group];
    }
    for (int g = 0; g < m.num_uavs / m.group_size; ++g) {
      if (members[g] != m.group_size) {
        r.set("uavs: group %d has %d UAVs, group_size is %d", g, members[g], m.group_size);
        return;
      }
    }
    return;
  }
  // Every group has group_size pursuers, all naming the same target.
  int members[world::kMaxGroupTargets] = {};
  int target[world::kMaxGroupTargets];
  for (int& t : target) t = -1;
  for (const Assignment& a : m.uavs) {
    if (a.group < 0) continue;
    ++members[a.group];
    if (target[a.group] >= 0 && target[a.group] != a.target) {
      r.set("uavs: group %d names targets %d and %d", a.group, target[a.group], a.target);
      return;
    }
    target[a.group] = a.target;
  }
  for (int g = 0; g < m.num_targets; ++g) {
    if (members[g] != m.group_size) {
      r.set("uavs: group %d has %d pursuers, group_size is %d", g, members[g], m.group_size);
      return;
    }
  }
}

// The ranges of world::validate and of a mission file's observation: section.
void check_observation(const MissionInfo& m, Refusal& r) {
  const world::Observation& o = m.observation;
  if (!known(o.kind, kObservationKinds)) {
    r.set("observation_kind: unknown value %d (0 = full, 1 = local)", static_cast<int>(o.kind));
  } else if (o.kind == world::ObservationKind::kFull) {
    if (o.neighbours != 0 || o.landmarks != 0 || o.range != 0.0) {
      r.set("observation full: neighbours %d, landmarks %d, range %g must be 0", o.neighbours, o.landmarks,
            o.range);
    }
  } else if (m.kind != world::Mission::kNavigate || m.group_size != 0) {
    r.set("observation local: only for navigate without groups");
  } else if (o.neighbours < 0 || o.neighbours > world::kMaxLocalSlots) {
    r.set("observation_neighbours %d: must be in [0, %d]", o.neighbours, world::kMaxLocalSlots);
  } else if (o.landmarks < 1 || o.landmarks > world::kMaxLocalSlots) {
    r.set("observation_landmarks %d: must be in [1, %d]", o.landmarks, world::kMaxLocalSlots);
  } else if (!in(o.range, 0.0, 1000.0) || o.range == 0.0) {
    r.set("observation_range %g: must be finite, in (0, 1000] m", o.range);
  }
}

}  // namespace

Refusal check(const MissionInfo& m) {
  Refusal r;
  if (!known(m.command, kCommands)) {
    r.set("command: unknown value %d", static_cast<int>(m.command));
    return r;
  }
  if (!known(m.kind, kKinds)) {
    r.set("kind: unknown mission kind %d", static_cast<int>(m.kind));
    return r;
  }
  if (m.mission_id == 0) r.set("mission_id: 0 is no mission");
  if (!in(m.dt, 0.0, 1.0) || m.dt == 0.0) r.set("dt %g: must be finite, in (0, 1] s", m.dt);
  if (m.step_limit < 1 || m.step_limit > kMaxSteps) {
    r.set("step_limit %d: must be in [1, %d]", m.step_limit, kMaxSteps);
  }
  if (!in(m.state_timeout, 0.0, kMaxStateTimeout) || m.state_timeout == 0.0) {
    r.set("state_timeout %g: must be finite, in (0, %g] s", m.state_timeout, kMaxStateTimeout);
  }
  // The collision shield's ranges (swarm::shield::validate, which the onboard agent applies too).
  if (!in(m.shield_margin, 0.0, 10.0)) {
    r.set("shield_margin %g: must be finite, in [0, 10] m", m.shield_margin);
  }
  if (m.shield_horizon < 1 || m.shield_horizon > 50) {
    r.set("shield_horizon %d: must be in [1, 50] steps", m.shield_horizon);
  }
  // One replace per step boundary at most (the first may come before step 0).
  if (m.command == Command::kStart && m.revision != 0) {
    r.set("revision %u: a start is revision 0", m.revision);
  } else if (m.revision > static_cast<std::uint32_t>(std::max(m.step_limit, 0)) + 1) {
    r.set("revision %u: more replaces than the %d steps allow", m.revision, m.step_limit);
  } else if (m.command == Command::kReplace && m.revision == 0) {
    r.set("revision 0: a replace is revision 1 or later");
  }
  if (!r.ok()) return r;

  const bool navigate = m.kind == world::Mission::kNavigate;
  if (m.num_uavs < 1 || m.num_uavs > kMaxUavs) {
    r.set("num_uavs %d: must be in [1, %d]", m.num_uavs, kMaxUavs);
  } else if (navigate && m.num_targets != 0) {
    r.set("num_targets %d: a navigate mission has none", m.num_targets);
  } else if (!navigate && (m.num_targets < 1 || m.num_uavs + m.num_targets > kMaxUavs)) {
    r.set("num_targets %d: must be at least 1, with num_uavs at most %d agents", m.num_targets,
          kMaxUavs);
  }
  if (m.group_size != 0 && !navigate &&
      (m.group_size < 1 || m.group_size > world::kMaxGroupSize || m.num_targets > world::kMaxGroupTargets ||
       m.num_uavs != m.group_size * m.num_targets)) {
    r.set("group_size %d: must be 0, or in roundup in [1, %d] with num_uavs = group_size x num_targets and "
          "at most %d targets",
          m.group_size, world::kMaxGroupSize, world::kMaxGroupTargets);
  }
  if (m.group_size != 0 && navigate && r.ok() &&
      (m.group_size < 1 || m.group_size > world::kMaxGroupSize || m.num_uavs % m.group_size != 0 ||
       m.num_uavs > world::kMaxNavGroupUavs || static_cast<int>(m.fixed.size()) != m.num_uavs)) {
    r.set("group_size %d: must be 0, or in navigate in [1, %d] with num_uavs = places = group_size x groups and "
          "at most %d UAVs",
          m.group_size, world::kMaxGroupSize, world::kMaxNavGroupUavs);
  }
  if (!r.ok()) return r;
  check_observation(m, r);
  if (!r.ok()) return r;
  // Navigate needs a landmark; roundup may fly without obstacles.
  check_places(m.fixed, navigate ? 1 : 0, r);
  if (!r.ok()) return r;
  check_assignments(m, navigate ? m.num_uavs : m.num_uavs + m.num_targets, r);
  return r;
}

Refusal check_command(const MissionInfo& c) {
  Refusal r;
  if (c.command == Command::kReplace) {
    check_places(c.fixed, 1, r);
  } else if (c.command != Command::kAbort) {
    r.set("command: %d is not an operator command (abort, replace)",
          static_cast<int>(c.command));
  }
  return r;
}

Refusal check(const StepStatesMsg& s) {
  Refusal r;
  if (s.mission_id == 0) r.set("mission_id: 0 is no mission");
  if (s.step < 0 || s.step > kMaxSteps) r.set("step %d: must be in [0, %d]", s.step, kMaxSteps);
  if (s.revision > static_cast<std::uint32_t>(std::max(s.step, 0)) + 1) {
    r.set("revision %u: more replaces than %d steps allow", s.revision, s.step);
  }
  const auto n = static_cast<int>(s.uavs.size());
  if (n < 1 || n > kMaxUavs) r.set("uavs: %d states, must be 1..%d", n, kMaxUavs);
  if (!r.ok()) return r;
  bool seen[kMaxUavs] = {};
  for (const StateMsg& u : s.uavs) {
    if (u.uav_id < 0 || u.uav_id >= n) {
      r.set("uavs: uav_id %d outside 0..%d", u.uav_id, n - 1);
    } else if (seen[u.uav_id]) {
      r.set("uavs: uav_id %d twice", u.uav_id);
    } else if (!position_ok(u.p)) {
      r.set("uav %d: position (%g, %g) must be finite, within %g m", u.uav_id, u.p.x, u.p.y,
            kMaxPosition);
    } else if (!in(u.v.x, -kMaxSpeed, kMaxSpeed) || !in(u.v.y, -kMaxSpeed, kMaxSpeed)) {
      r.set("uav %d: velocity (%g, %g) must be finite, within %g m/s", u.uav_id, u.v.x, u.v.y,
            kMaxSpeed);
    }
    if (!r.ok()) return r;
    seen[u.uav_id] = true;
  }
  return r;
}

Refusal check(const AgentStatusMsg& s) {
  Refusal r;
  if (s.uav_id < 0 || s.uav_id >= kMaxUavs) {
    r.set("uav_id %d: must be in [0, %d]", s.uav_id, kMaxUavs - 1);
  } else if (!known(s.state, kLifecycles)) {
    r.set("state: unknown lifecycle value %d", static_cast<int>(s.state));
  } else if (s.last_step < -1 || s.last_step > kMaxSteps) {
    r.set("last_step %d: must be in [-1, %d]", s.last_step, kMaxSteps);
  } else if (!in(s.inference_us, 0.0, 1.0e9)) {
    r.set("inference_us %g: must be finite, in [0, 1e9]", s.inference_us);
  } else if (s.model_checksum.size() > 32 || !hex_or_empty(s.model_checksum)) {
    r.set("model_checksum: not a hex checksum");
  } else if (!s.role.empty() && s.role != "uav" && s.role != "pursuer" && s.role != "target" &&
             s.role != "shared") {  // shared: one actor for every UAV (policy::kSharedRole)
    r.set("role: not uav, pursuer, target or shared");
  } else if (s.detail.size() > 200 || !printable(s.detail)) {
    r.set("detail: longer than 200 or has control characters");
  }
  return r;
}

Refusal check(const MissionStatusMsg& s) {
  Refusal r;
  if (!known(s.outcome, kOutcomes)) {
    r.set("outcome: unknown value %d", static_cast<int>(s.outcome));
  } else if (s.step < 0 || s.step > kMaxSteps) {
    r.set("step %d: must be in [0, %d]", s.step, kMaxSteps);
  } else if (!std::isfinite(s.return_sum) || !std::isfinite(s.literature_return)) {
    r.set("return_sum/literature_return: must be finite");
  } else if (s.landmarks_occupied < 0 || s.landmarks_occupied > kMaxPlaces ||
             s.uav_collisions < 0 || s.captures < 0) {
    r.set("landmarks_occupied/uav_collisions/captures: must be >= 0 (landmarks at most %d)",
          kMaxPlaces);
  } else if (s.uavs.size() > static_cast<std::size_t>(kMaxUavs)) {
    r.set("uavs: %zu flags, at most %d", s.uavs.size(), kMaxUavs);
  }
  if (!r.ok()) return r;
  for (const UavFlags& f : s.uavs) {
    if (f.uav_id < 0 || f.uav_id >= static_cast<int>(s.uavs.size())) {
      r.set("uavs: uav_id %d outside 0..%zu", f.uav_id, s.uavs.size() - 1);
      return r;
    }
  }
  return r;
}

}  // namespace swarm::link
