#include "swarm/groundstation/mission_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "swarm/trainer/oracle.hpp"
#include "swarm/world/rng.hpp"

namespace swarm::groundstation {

MissionRun::MissionRun(const world::MissionParams& params, std::uint64_t seed,
                       std::uint32_t mission_id, int steps)
    : params_(params),
      seed_(seed),
      mission_id_(mission_id),
      n_(world::num_agents(params)),
      steps_(steps > 0 ? steps : params.episode_length) {
  world::validate(params_);
  // The seed rule for episode 0, so a lockstep run equals `eval --seed S`.
  world::Rng rng(world::episode_seed(seed, 0));
  state_ = world::reset(params_, rng);
  spawn_floor_ = world::spawn_floor(params_, state_);
  u_.assign(n_, {});
  answered_.assign(n_, false);
  valid_.assign(n_, false);
  awaited_.assign(n_, true);
  uavs_.resize(n_);
  for (int i = 0; i < n_; ++i) {
    uavs_[i].flags.uav_id = i;
    uavs_[i].role = world::role_of(params_, i);
    // Room for the status strings (bounds from AgentStatus.idl): on_status() copies into
    // them during the loop without allocating.
    uavs_[i].last_status.model_checksum.reserve(32);
    uavs_[i].last_status.role.reserve(16);
    uavs_[i].last_status.detail.reserve(200);
    uavs_[i].report.reserve(200);
  }
  rewards_.assign(n_, 0.0);
  metrics_.start(n_);
  rows_.reserve(static_cast<std::size_t>(steps_ + 1) * n_);
  capture_steps_.reserve(static_cast<std::size_t>(steps_));
  initial_fixed_ = state_.fixed;
  if (params_.group_size > 0) {
    groups_ = world::assign_groups(params_, state_);  // the same groups as eval's episode
    reassigns_.reserve(static_cast<std::size_t>(params_.num_targets));
  }
  last_command_reply_.reserve(200);  // MissionStatus.idl bound: fill_status copies it in place
  record_rows();
}

void MissionRun::set_rules(const world::SuccessRule& success, const shield::Params& shield) {
  shield::validate(shield);
  success_ = success;
  shield_ = shield;
}

link::MissionInfo MissionRun::mission_info(link::Command command, double state_timeout) const {
  link::MissionInfo m;
  m.mission_id = mission_id_;
  m.revision = revision_;
  m.command = command;
  m.kind = params_.mission;
  m.num_uavs = params_.num_uavs;
  m.num_targets = params_.mission == world::Mission::kRoundup ? params_.num_targets : 0;
  m.fixed = state_.fixed;
  for (int i = 0; i < n_; ++i) {
    link::Assignment a;
    a.uav_id = i;
    a.role = uavs_[i].role;
    a.model_checksum = uavs_[i].required_checksum;
    m.uavs.push_back(a);
  }
  m.dt = params_.dt;
  m.step_limit = steps_;
  m.state_timeout = state_timeout;
  m.shield_enabled = shield_.enabled;
  m.shield_margin = shield_.margin;
  m.shield_horizon = shield_.horizon;
  m.shield_contacts = shield_.contacts;
  m.shield_crowd = shield_.crowd;
  m.group_size = params_.group_size;
  m.observation = params_.observation;  // from the mission file's observation: section
  if (params_.group_size > 0) {
    const bool navigate = world::navigate_groups(params_);  // target: the matched landmark
    for (int i = 0; i < params_.num_uavs; ++i) {
      m.uavs[static_cast<std::size_t>(i)].group = groups_.group_of[static_cast<std::size_t>(i)];
      m.uavs[static_cast<std::size_t>(i)].target =
          navigate ? groups_.landmark_of[static_cast<std::size_t>(i)] : world::target_of_pursuer(groups_, i);
    }
  }
  return m;
}

void MissionRun::fill_states(std::uint64_t stamp_ns, link::StepStatesMsg& out) const {
  out.stamp_ns = stamp_ns;
  out.mission_id = mission_id_;
  out.revision = revision_;
  out.step = state_.t;
  out.uavs.resize(n_);
  for (int i = 0; i < n_; ++i) out.uavs[i] = {i, state_.p[i], state_.v[i]};
}

Verdict MissionRun::submit(const link::ActionMsg& a) {
  if (a.uav_id < 0 || a.uav_id >= n_) {
    ++rejected_unknown_;
    return Verdict::kUnknownUav;
  }
  if (a.mission_id != mission_id_ || a.step != state_.t || valid_[a.uav_id]) {
    return Verdict::kIgnored;
  }
  UavRecord& r = uavs_[a.uav_id];
  const bool finite = std::isfinite(a.ax) && std::isfinite(a.ay);
  // An actor's answer computed with another revision's places is not an answer to this
  // step's observation; the failsafe zero action is the same under any revision.
  const bool stale_places = !a.failsafe && a.revision != revision_;
  if (!finite || std::fabs(a.ax) > 1.0f || std::fabs(a.ay) > 1.0f || stale_places) {
    ++r.flags.rejected_actions;
    answered_[a.uav_id] = true;  // flown with the failsafe action unless a valid one follows
    return Verdict::kInvalid;
  }
  u_[a.uav_id] = {static_cast<double>(a.ax), static_cast<double>(a.ay)};
  if (a.failsafe) ++r.flags.failsafe_steps;
  if (a.shielded) {
    ++r.shield_interventions;
    r.last_shielded_step = state_.t;
  }
  answered_[a.uav_id] = true;
  valid_[a.uav_id] = true;
  return Verdict::kAccepted;
}

bool MissionRun::all_answered() const {
  for (int i = 0; i < n_; ++i) {
    if ((uavs_[i].flags.alive || awaited_[i]) && !uavs_[i].scripted && !answered_[i]) return false;
  }
  return true;
}

bool MissionRun::answer_rejoins(int uav) {
  if (uav < 0 || uav >= n_ || uavs_[uav].flags.alive || !valid_[uav]) return false;
  UavRecord& u = uavs_[uav];
  u.rejoin_pending = false;
  u.flags.alive = true;
  ++u.rejoins;
  u.rejoined_at_step = state_.t;
  u.lost_steps += static_cast<std::uint32_t>(std::max(0, state_.t - u.lost_at_step));
  return true;
}

std::uint32_t MissionRun::lost_steps(int uav) const {
  const UavRecord& u = uavs_.at(static_cast<std::size_t>(uav));
  if (u.flags.alive || u.lost_at_step < 0) return u.lost_steps;
  return u.lost_steps + static_cast<std::uint32_t>(std::max(0, state_.t - u.lost_at_step));
}

int MissionRun::alive_count() const {
  int n = 0;
  for (const UavRecord& u : uavs_) n += u.flags.alive && !u.scripted ? 1 : 0;
  return n;
}

int MissionRun::flown_count() const {
  int n = 0;
  for (const UavRecord& u : uavs_) n += u.scripted ? 0 : 1;
  return n;
}

void MissionRun::set_scripted_targets() {
  if (params_.mission != world::Mission::kRoundup) throw std::invalid_argument("--target flee: the mission has no target");
  scripted_targets_ = true;
  scripted_u_.assign(static_cast<std::size_t>(n_), {});
  for (int i = params_.num_uavs; i < n_; ++i) uavs_[i].scripted = true;
}

int MissionRun::model_index(int agent) const {
  if (params_.group_size == 0) return agent;
  return agent < params_.num_uavs ? groups_.slot_of[static_cast<std::size_t>(agent)] : params_.group_size;
}

bool MissionRun::take_reassignment() {
  if (!groups_changed_) return false;
  groups_changed_ = false;
  if (revision_step_ != state_.t) {
    ++revision_;
    revision_step_ = state_.t;
  }
  reassigns_.push_back({state_.t, revision_, groups_.target_of});
  return true;
}

bool MissionRun::on_status(const link::AgentStatusMsg& s) {
  if (s.uav_id < 0 || s.uav_id >= n_) return false;
  UavRecord& u = uavs_[s.uav_id];
  u.last_status = s;
  u.seen = true;
  if (u.report.empty() && s.detail.rfind(link::kGroundStationLostNote, 0) == 0) {
    u.report.assign(s.detail);  // within the reserved 200 bytes (AgentStatus.idl bound)
  }
  if (!u.rejoin_pending || s.state != link::Lifecycle::kActive || s.mission_id != mission_id_) {
    return false;
  }
  u.rejoin_pending = false;
  u.flags.alive = true;
  ++u.rejoins;
  u.rejoined_at_step = state_.t;
  u.lost_steps += static_cast<std::uint32_t>(std::max(0, state_.t - u.lost_at_step));
  return true;
}

void MissionRun::note_return(int uav) {
  if (uav < 0 || uav >= n_ || uavs_[uav].flags.alive) return;
  uavs_[uav].rejoin_pending = true;
}

void MissionRun::mark_lost(int uav) {
  if (uav < 0 || uav >= n_ || !uavs_[uav].flags.alive) return;
  uavs_[uav].flags.alive = false;
  uavs_[uav].lost_at_step = state_.t;
}

std::string MissionRun::check_places(const std::vector<world::Vec2>& places) const {
  const char* what = params_.mission == world::Mission::kNavigate ? "landmarks" : "obstacles";
  if (places.size() != state_.fixed.size()) {
    return std::to_string(places.size()) + " places given, the mission has " +
           std::to_string(state_.fixed.size()) + " " + what;
  }
  for (std::size_t i = 0; i < places.size(); ++i) {
    const world::Vec2& f = places[i];
    if (!world::finite(f)) return "place " + std::to_string(i + 1) + " is not finite";
    const double limit = place_limit(params_);
    if (std::fabs(f.x) > limit || std::fabs(f.y) > limit) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "place %zu (%g, %g) is outside the arena [-%g, %g] m", i + 1,
                    f.x, f.y, limit, limit);
      return buf;
    }
  }
  return "";
}

void MissionRun::replace_fixed(const std::vector<world::Vec2>& fixed) {
  const std::string why = check_places(fixed);
  if (!why.empty()) throw std::invalid_argument("replace: " + why);
  state_.fixed = fixed;
  // Navigate in groups: the members stay, the new landmarks are matched again (world/groups.hpp).
  if (world::navigate_groups(params_)) world::relandmark_groups(params_, state_, groups_);
  if (revision_step_ != state_.t) {  // one revision per step boundary (shared with a reassignment)
    ++revision_;
    revision_step_ = state_.t;
  }
  replaces_.push_back({state_.t, revision_, fixed});
}

void MissionRun::set_initial_fixed(const std::vector<world::Vec2>& fixed) {
  if (state_.t != 0 || revision_ != 0) {
    throw std::invalid_argument("set_initial_fixed: the mission has started");
  }
  const std::string why = check_places(fixed);
  if (!why.empty()) throw std::invalid_argument("initial places: " + why);
  state_.fixed = fixed;
  initial_fixed_ = fixed;
  // Navigate in groups: assigned on these places, as eval's rollout does.
  if (world::navigate_groups(params_)) groups_ = world::assign_groups(params_, state_);
}

void MissionRun::answer_command(bool ok, const std::string& reply) {
  ++commands_handled_;
  last_command_ok_ = ok;
  last_command_reply_.assign(reply, 0, std::min<std::size_t>(reply.size(), 200));
}

void MissionRun::advance() {
  if (scripted_targets_) {
    // eval --target flee: the oracle's fleeing rule on this step's state, before the step.
    trainer::oracle_actions(params_, state_, scripted_u_.data());
    for (int i = params_.num_uavs; i < n_; ++i) {
      u_[i] = scripted_u_[i];
      valid_[i] = true;
    }
  }
  for (int i = 0; i < n_; ++i) {
    if (!valid_[i]) {
      u_[i] = {0.0, 0.0};  // the failsafe action: zero acceleration
      ++uavs_[i].flags.failsafe_steps;
      if (uavs_[i].flags.alive && !answered_[i]) ++uavs_[i].flags.missed_deadlines;
    }
  }
  world::step(params_, state_, u_.data());
  record_rows();
  world::rewards(params_, state_, rewards_.data());
  const world::StepMetrics sm = world::metrics(params_, state_);
  metrics_.add(state_.t, sm, rewards_.data());
  if (sm.captures > 0) capture_steps_.push_back(state_.t);
  // The step boundary: a struck target's group moves on (eval's rollout does the same).
  if (params_.group_size > 0 && world::reassign_struck(params_, state_, groups_)) groups_changed_ = true;
  for (int i = 0; i < n_; ++i) {
    answered_[i] = false;
    valid_[i] = false;
    awaited_[i] = uavs_[i].flags.alive;
  }
}

void MissionRun::record_rows() {
  for (int i = 0; i < n_; ++i) {
    TrajectoryRow r;
    r.step = state_.t;
    r.uav = i;
    r.p = state_.p[i];
    r.v = state_.v[i];
    r.u = state_.t == 0 ? world::Vec2{} : u_[i];
    rows_.push_back(r);
  }
}

void MissionRun::fill_status(link::Outcome outcome, std::uint64_t stamp_ns,
                             link::MissionStatusMsg& s) const {
  s.stamp_ns = stamp_ns;
  s.mission_id = mission_id_;
  s.step = state_.t;
  s.outcome = outcome;
  s.return_sum = 0.0;
  for (double r : metrics_.returns) s.return_sum += r;
  s.literature_return = metrics_.R;
  s.landmarks_occupied = metrics_.landmarks_occupied;
  s.uav_collisions = metrics_.collisions;
  s.captures = metrics_.captures;
  s.rejected_unknown = rejected_unknown_;
  s.revision = revision_;
  s.commands_handled = commands_handled_;
  s.last_command_ok = last_command_ok_;
  s.last_command_reply = last_command_reply_;  // within the capacity reserved by the caller
  s.uavs.resize(uavs_.size());  // no allocation when the capacity is there
  for (std::size_t i = 0; i < uavs_.size(); ++i) s.uavs[i] = uavs_[i].flags;
}

bool MissionRun::goal_met() const {
  return goal_ ? goal_() : world::episode_success(params_, metrics_);
}

bool MissionRun::succeeded() const {
  if (!goal_) return world::mission_success(params_, metrics_, spawn_floor_, success_);
  return goal_() &&
         world::counted_collisions(metrics_, spawn_floor_, success_) <= success_.max_collisions &&
         world::counted_obstacle_contacts(metrics_, spawn_floor_, success_) <=
             success_.max_obstacle_contacts;
}

namespace {

// "3 collisions (1 unavoidable: overlapping at spawn; at most 0 avoidable)"
std::string count_phrase(int n, int unavoidable, int limit, bool avoidable_only, const char* what) {
  std::string s = std::to_string(n) + " " + what + (n == 1 ? "" : "s") + " (";
  if (unavoidable > 0) s += std::to_string(unavoidable) + " unavoidable: overlapping at spawn; ";
  s += "at most " + std::to_string(limit) + (avoidable_only ? " avoidable)" : ")");
  return s;
}

}  // namespace

std::string MissionRun::verdict() const {
  // An aborted mission did not run to its end: its goal is not judged, whatever it shows.
  std::string s = aborted_at_ >= 0 ? "aborted at step " + std::to_string(aborted_at_)
                  : goal_met()     ? "goal met"
                                   : "goal not met";
  const int unavoidable = std::min(metrics_.collisions, spawn_floor_.uav_steps);
  s += ", " + count_phrase(metrics_.collisions, unavoidable, success_.max_collisions,
                           success_.avoidable_only, "collision");
  if (params_.mission == world::Mission::kRoundup) {
    const int unavoidable_obstacle = std::min(metrics_.obstacle_contacts, spawn_floor_.obstacle_steps);
    s += ", " + count_phrase(metrics_.obstacle_contacts, unavoidable_obstacle,
                             success_.max_obstacle_contacts, success_.avoidable_only,
                             "obstacle contact");
  }
  return s;
}

std::uint32_t MissionRun::total_shield_interventions() const {
  std::uint32_t n = 0;
  for (const UavRecord& u : uavs_) n += u.shield_interventions;
  return n;
}

std::uint32_t MissionRun::total_missed() const {
  std::uint32_t n = 0;
  for (const UavRecord& u : uavs_) n += u.flags.missed_deadlines;
  return n;
}

}  // namespace swarm::groundstation
