#include "swarm/onboard/agent.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "swarm/policy/model_set.hpp"

namespace swarm::onboard {

Agent::Agent(int uav_id, const std::string& model_path)
    : Agent(uav_id, policy::read_model_file(model_path), model_path) {}

Agent::Agent(int uav_id, const std::vector<std::uint8_t>& bytes, const std::string& what)
    : uav_id_(uav_id) {
  actor_ = policy::decode_actor(bytes, what);
  checksum_ = policy::actor_checksum(bytes);
  runner_ = std::make_unique<policy::ActorRunner>(actor_);
  if (policy::is_shared(actor_.meta)) trained_observation_ = policy::shared_observation(actor_.meta, what);
  if (runner_->act_dim() != world::kActDim) {
    throw policy::ModelError(what + ": act_dim " + std::to_string(runner_->act_dim()) +
                             ", expected 2");
  }
}

Agent::Shape Agent::shape() const {
  return Shape{actor_.meta.mission, actor_.meta.role, actor_.meta.agent_index, runner_->obs_dim(),
               trained_observation_};
}

std::string Agent::fits_like(const Shape& other) const {
  if (actor_.meta.mission != other.mission) {
    return "model is for mission " + actor_.meta.mission + ", this UAV flies " + other.mission;
  }
  if (actor_.meta.role != other.role) {
    return "model role " + actor_.meta.role + ", this UAV's role is " + other.role;
  }
  if (runner_->obs_dim() != other.obs_dim) {
    return "model obs_dim " + std::to_string(runner_->obs_dim()) + ", this UAV needs " +
           std::to_string(other.obs_dim);
  }
  if (!policy::is_shared(actor_.meta) && actor_.meta.agent_index != other.agent_index) {
    return "model is the actor of agent index " + std::to_string(actor_.meta.agent_index) +
           ", this UAV flies agent index " + std::to_string(other.agent_index);
  }
  if (policy::is_shared(actor_.meta) && trained_observation_ != other.observation) {
    return "model trained observing " + world::to_string(trained_observation_) + ", this UAV's observes " +
           world::to_string(other.observation);
  }
  return "";
}

std::string Agent::index_refusal(const link::MissionInfo& m) const {
  if (policy::is_shared(actor_.meta)) return "";
  const world::MissionParams params = link::params_of(m);
  int expected = uav_id_;
  if (params.group_size > 0) {
    try {
      const world::Groups groups = link::groups_of(m);
      expected = uav_id_ < params.num_uavs ? groups.slot_of.at(static_cast<std::size_t>(uav_id_))
                                           : params.group_size;
    } catch (const std::exception& e) {
      return std::string("mission groups invalid: ") + e.what();
    }
  }
  if (actor_.meta.agent_index == expected) return "";
  return "model is the actor of agent index " + std::to_string(actor_.meta.agent_index) +
         ", uav " + std::to_string(uav_id_) + " flies agent index " + std::to_string(expected) +
         " in mission " + std::to_string(m.mission_id);
}

std::string Agent::checksum_refusal(const link::MissionInfo& m) const {
  for (const link::Assignment& a : m.uavs) {
    if (a.uav_id == uav_id_ && !a.model_checksum.empty() && a.model_checksum != checksum_) {
      return "model checksum " + checksum_ + ", mission " + std::to_string(m.mission_id) +
             " requires " + a.model_checksum;
    }
  }
  return "";
}

bool Agent::assigned(const link::MissionInfo& m) const {
  for (const link::Assignment& a : m.uavs) {
    if (a.uav_id == uav_id_) return true;
  }
  return false;
}

std::string Agent::fit(const link::MissionInfo& m) const {
  const link::Assignment* mine = nullptr;
  for (const link::Assignment& a : m.uavs) {
    if (a.uav_id == uav_id_) mine = &a;
  }
  if (!mine) return "mission " + std::to_string(m.mission_id) + " does not assign this UAV";
  const world::MissionParams params = link::params_of(m);
  try {
    world::validate(params);
  } catch (const std::exception& e) {
    return std::string("mission parameters invalid: ") + e.what();
  }
  if (uav_id_ >= world::num_agents(params)) {
    return "uav id " + std::to_string(uav_id_) + " is not an agent of the mission";
  }
  if (actor_.meta.mission != world::to_string(m.kind)) {
    return "model is for mission " + actor_.meta.mission + ", mission is " +
           world::to_string(m.kind);
  }
  const bool shared = policy::is_shared(actor_.meta);
  if (shared) {
    // Any UAV of a navigate mission without groups, of any N, observing as it was trained.
    if (mine->role != world::Role::kUav) {
      return "model role " + actor_.meta.role + " flies role uav, mission assigns role " +
             world::to_string(mine->role);
    }
    const std::string why =
        policy::shared_refusal(trained_observation_, params, "the mission");
    if (!why.empty()) return "shared model " + why;
  } else if (actor_.meta.role != world::to_string(mine->role)) {
    return "model role " + actor_.meta.role + ", mission assigns role " +
           world::to_string(mine->role);
  }
  // Navigate in groups: each group flies the models of a group_size-UAV world.
  if (m.kind == world::Mission::kNavigate && params.group_size > 0 && actor_.meta.num_agents != params.group_size) {
    return "model trained for " + std::to_string(actor_.meta.num_agents) + " UAVs, mission flies groups of " +
           std::to_string(params.group_size) + " UAVs";
  }
  if (!shared && m.kind == world::Mission::kNavigate && params.group_size == 0 &&
      actor_.meta.num_agents != world::num_agents(params)) {
    return "model trained for " + std::to_string(actor_.meta.num_agents) + " UAVs, mission has " +
           std::to_string(world::num_agents(params)) + " UAVs";
  }
  // In groups a UAV observes only its own group: the 3-pursuer (3-UAV) layout (world/groups.hpp).
  const int dim = params.group_size > 0 ? world::group_obs_dim(params, uav_id_) : world::obs_dim(params, uav_id_);
  if (runner_->obs_dim() != dim) {
    return "model obs_dim " + std::to_string(runner_->obs_dim()) + ", mission needs " +
           std::to_string(dim) + (params.group_size > 0 ? " (its group's observation)" : "");
  }
  if (params.group_size > 0) {
    try {
      (void)link::groups_of(m);
    } catch (const std::exception& e) {
      return std::string("mission groups invalid: ") + e.what();
    }
  }
  return "";
}

std::string Agent::accept(const link::MissionInfo& m) {
  if (std::string why = fit(m); !why.empty()) return why;
  if (std::string why = checksum_refusal(m); !why.empty()) return why;
  const world::MissionParams params = link::params_of(m);
  const int dim = params.group_size > 0 ? world::group_obs_dim(params, uav_id_) : world::obs_dim(params, uav_id_);
  shield::Params shield_params;
  shield_params.enabled = m.shield_enabled;
  shield_params.margin = m.shield_margin;
  shield_params.horizon = m.shield_horizon;
  shield_params.contacts = m.shield_contacts;
  shield_params.crowd = m.shield_crowd;
  try {
    shield::validate(shield_params);
  } catch (const std::exception& e) {
    return std::string("shield parameters invalid: ") + e.what();
  }
  const int n = world::num_agents(params);
  // A replace keeps the received states (and the shield's memory of them); a new mission
  // starts from none.
  if (!has_mission_ || mission_.mission_id != m.mission_id || static_cast<int>(p_.size()) != n) {
    shield_ = shield::Shield(params, uav_id_, shield_params);
    p_.assign(n, {});
    v_.assign(n, {});
    seen_.assign(n, 0);
    step_ = -1;
    own_step_ = -1;
    revision_ = 0;
    all_present_ = false;
    for (Places& pl : places_) pl.known = false;
  }
  Places& slot = places_[m.revision % kRevisions];
  slot.revision = m.revision;
  slot.fixed = m.fixed;
  slot.groups = params.group_size > 0 ? link::groups_of(m) : world::Groups{};
  slot.known = true;
  obs_.assign(dim, 0.0f);
  params_ = params;
  mission_ = m;
  has_mission_ = true;
  return "";
}

void Agent::on_states(const link::StepStatesMsg& s) {
  if (!has_mission_ || s.mission_id != mission_.mission_id) return;
  if (s.step < step_) return;  // an older sample never replaces a newer one
  const int n = static_cast<int>(p_.size());
  std::fill(seen_.begin(), seen_.end(), 0);
  bool all = static_cast<int>(s.uavs.size()) == n;
  for (const link::StateMsg& u : s.uavs) {
    if (u.uav_id < 0 || u.uav_id >= n || seen_[u.uav_id]) {
      all = false;  // unknown or duplicate entry: the step is not usable
      continue;
    }
    seen_[u.uav_id] = 1;
    p_[u.uav_id] = u.p;
    v_[u.uav_id] = u.v;
  }
  step_ = s.step;
  revision_ = s.revision;
  all_present_ = all;
  if (uav_id_ < n && seen_[uav_id_]) own_step_ = s.step;
}

const Agent::Places* Agent::places_of(std::uint32_t revision) const {
  const Places& pl = places_[revision % kRevisions];
  return pl.known && pl.revision == revision ? &pl : nullptr;
}

bool Agent::complete(int step) const {
  return has_mission_ && step_ == step && all_present_ && has_revision(revision_);
}

link::ActionMsg Agent::act(int step) {
  link::ActionMsg a;
  a.uav_id = uav_id_;
  a.mission_id = mission_.mission_id;
  a.step = step;
  a.failsafe = true;  // until the actor has produced a finite answer
  bool usable = complete(step);
  a.revision = revision_;  // the step's revision, also on a failsafe answer
  const Places* places = usable ? places_of(a.revision) : nullptr;
  for (std::size_t i = 0; usable && i < p_.size(); ++i) {
    usable = world::finite(p_[i]) && world::finite(v_[i]);
  }
  if (usable) {
    for (const world::Vec2& f : places->fixed) usable = usable && world::finite(f);
  }
  if (usable) {
    const world::AgentsView view{p_.data(), v_.data(), places->fixed.data()};
    if (params_.group_size == 0) {
      world::observe(params_, uav_id_, view, obs_.data());
    } else if (uav_id_ < params_.num_uavs) {
      world::observe_group(params_, places->groups, uav_id_, view, obs_.data());  // this revision's groups
    } else {
      world::observe_target_group(params_, places->groups, uav_id_, view, obs_.data());
    }
    float out[world::kActDim];
    const auto t0 = std::chrono::steady_clock::now();
    runner_->run(obs_.data(), out);
    const auto t1 = std::chrono::steady_clock::now();
    last_inference_us_ = std::chrono::duration<double, std::micro>(t1 - t0).count();
    if (std::isfinite(out[0]) && std::isfinite(out[1])) {
      // The same call as swarm-trainer eval's (shield::TeamShield), with this UAV's view.
      const world::Vec2 u = shield_.filter(
          step, world::AgentsView{p_.data(), v_.data(), places->fixed.data()},
          {static_cast<double>(out[0]), static_cast<double>(out[1])});
      a.ax = static_cast<float>(u.x);  // float-exact: the shield returns float values
      a.ay = static_cast<float>(u.y);
      a.shielded = shield_.last_changed();
      a.failsafe = false;
    }
  }
  if (a.failsafe) ++failsafe_count_;
  a.stamp_ns = static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(
          std::chrono::steady_clock::now().time_since_epoch())
          .count());
  return a;
}

}  // namespace swarm::onboard
