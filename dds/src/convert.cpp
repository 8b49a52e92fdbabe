// Generated <-> plain message conversions. to_msg() checks the IDL's bounds, so a message
// that would not fit is an error rather than a silent truncation. from_msg() copies what
// arrived, enum values as they are: swarm/link/validate.hpp judges it afterwards.
#include <string>

#include "swarm/dds/participant.hpp"
#include "swarm/link/validate.hpp"

namespace swarm::dds {

namespace {

constexpr auto kMaxPlaces = static_cast<std::size_t>(link::kMaxPlaces);
constexpr auto kMaxUavs = static_cast<std::size_t>(link::kMaxUavs);

// A received enum value, unknown ones included (link::check refuses those); values past
// int's range map to -1, which is unknown too.
template <typename E>
E raw_enum(std::uint32_t v) {
  return static_cast<E>(v > 0x7fffffffu ? -1 : static_cast<int>(v));
}

msg::UavRole role_to_msg(world::Role r) {
  switch (r) {
    case world::Role::kUav: return msg::ROLE_UAV;
    case world::Role::kPursuer: return msg::ROLE_PURSUER;
    case world::Role::kTarget: return msg::ROLE_TARGET;
  }
  return msg::ROLE_UAV;
}

}  // namespace

void to_msg(const link::StepStatesMsg& in, msg::StepStates& out) {
  if (in.uavs.size() > kMaxUavs) throw DdsError("step states of more than 128 UAVs");
  out.stamp_ns(in.stamp_ns);
  out.mission_id(in.mission_id);
  out.revision(in.revision);
  out.step(in.step);
  out.uavs().resize(in.uavs.size());  // no allocation once the sample has held a step
  for (std::size_t i = 0; i < in.uavs.size(); ++i) {
    const link::StateMsg& s = in.uavs[i];
    msg::UavState& m = out.uavs()[i];
    m.uav_id(static_cast<std::uint16_t>(s.uav_id));
    m.px(s.p.x);
    m.py(s.p.y);
    m.vx(s.v.x);
    m.vy(s.v.y);
  }
}

void from_msg(const msg::StepStates& in, link::StepStatesMsg& out) {
  out.stamp_ns = in.stamp_ns();
  out.mission_id = in.mission_id();
  out.revision = in.revision();
  out.step = in.step();
  out.uavs.resize(in.uavs().size());
  for (std::size_t i = 0; i < in.uavs().size(); ++i) {
    const msg::UavState& m = in.uavs()[i];
    out.uavs[i] = {m.uav_id(), {m.px(), m.py()}, {m.vx(), m.vy()}};
  }
}

void to_msg(const link::ActionMsg& in, msg::ActionCommand& out) {
  out.stamp_ns(in.stamp_ns);
  out.uav_id(static_cast<std::uint16_t>(in.uav_id));
  out.mission_id(in.mission_id);
  out.revision(in.revision);
  out.step(in.step);
  out.ax(in.ax);
  out.ay(in.ay);
  out.failsafe(in.failsafe);
  out.shielded(in.shielded);
}

void from_msg(const msg::ActionCommand& in, link::ActionMsg& out) {
  out.stamp_ns = in.stamp_ns();
  out.uav_id = in.uav_id();
  out.mission_id = in.mission_id();
  out.revision = in.revision();
  out.step = in.step();
  out.ax = in.ax();
  out.ay = in.ay();
  out.failsafe = in.failsafe();
  out.shielded = in.shielded();
}

void to_msg(const link::MissionInfo& in, msg::Mission& out) {
  if (in.fixed.size() > kMaxPlaces) throw DdsError("mission has more than " + std::to_string(kMaxPlaces) + " landmarks/obstacles");
  if (in.uavs.size() > kMaxUavs) throw DdsError("mission has more than 128 UAVs");
  out.stamp_ns(in.stamp_ns);
  out.mission_id(in.mission_id);
  out.revision(in.revision);
  out.command(static_cast<msg::MissionCommand>(in.command));
  out.kind(in.kind == world::Mission::kNavigate ? msg::MISSION_NAVIGATE : msg::MISSION_ROUNDUP);
  out.num_uavs(static_cast<std::uint16_t>(in.num_uavs));
  out.num_targets(static_cast<std::uint16_t>(in.num_targets));
  out.places().clear();
  for (const world::Vec2& f : in.fixed) {
    msg::Point2 pt;
    pt.x(f.x);
    pt.y(f.y);
    out.places().push_back(pt);
  }
  out.uavs().clear();
  for (const link::Assignment& a : in.uavs) {
    msg::UavAssignment m;
    m.uav_id(static_cast<std::uint16_t>(a.uav_id));
    m.role(role_to_msg(a.role));
    m.model_checksum(a.model_checksum);
    m.group(static_cast<std::int16_t>(a.group));
    m.target(static_cast<std::int16_t>(a.target));
    out.uavs().push_back(m);
  }
  out.dt(in.dt);
  out.step_limit(in.step_limit);
  out.state_timeout(in.state_timeout);
  out.shield_enabled(in.shield_enabled);
  out.shield_margin(in.shield_margin);
  out.shield_horizon(static_cast<std::uint16_t>(in.shield_horizon));
  out.shield_contacts(in.shield_contacts);
  out.shield_crowd(in.shield_crowd);
  out.group_size(static_cast<std::uint16_t>(in.group_size));
  const bool local = in.observation.kind == world::ObservationKind::kLocal;
  out.observation_kind(local ? std::uint8_t{1} : std::uint8_t{0});
  out.observation_neighbours(static_cast<std::uint16_t>(in.observation.neighbours));
  out.observation_landmarks(static_cast<std::uint16_t>(in.observation.landmarks));
  out.observation_range(in.observation.range);
}

void from_msg(const msg::Mission& in, link::MissionInfo& out) {
  out.stamp_ns = in.stamp_ns();
  out.mission_id = in.mission_id();
  out.revision = in.revision();
  out.command = raw_enum<link::Command>(in.command());
  out.kind = raw_enum<world::Mission>(in.kind());
  out.num_uavs = in.num_uavs();
  out.num_targets = in.num_targets();
  out.fixed.clear();
  for (const msg::Point2& pt : in.places()) out.fixed.push_back({pt.x(), pt.y()});
  out.uavs.clear();
  for (const msg::UavAssignment& m : in.uavs()) {
    link::Assignment a;
    a.uav_id = m.uav_id();
    a.role = raw_enum<world::Role>(m.role());
    a.model_checksum = m.model_checksum().to_string();
    a.group = m.group();
    a.target = m.target();
    out.uavs.push_back(a);
  }
  out.dt = in.dt();
  out.step_limit = in.step_limit();
  out.state_timeout = in.state_timeout();
  // Checked by the receiver (swarm::shield::validate in onboard::Agent::accept).
  out.shield_enabled = in.shield_enabled();
  out.shield_margin = in.shield_margin();
  out.shield_horizon = in.shield_horizon();
  out.shield_contacts = in.shield_contacts();
  out.shield_crowd = in.shield_crowd();
  out.group_size = in.group_size();  // checked by link::check
  // Any octet arrives: the kind's raw value is kept for link::check to refuse.
  out.observation.kind = raw_enum<world::ObservationKind>(in.observation_kind());
  out.observation.neighbours = in.observation_neighbours();
  out.observation.landmarks = in.observation_landmarks();
  out.observation.range = in.observation_range();
}

void to_msg(const link::AgentStatusMsg& in, msg::AgentStatus& out) {
  out.stamp_ns(in.stamp_ns);
  out.uav_id(static_cast<std::uint16_t>(in.uav_id));
  out.mission_id(in.mission_id);
  out.state(static_cast<msg::Lifecycle>(in.state));
  out.model_checksum(in.model_checksum);
  out.role(in.role);
  out.last_step(in.last_step);
  out.inference_us(in.inference_us);
  out.failsafe_count(in.failsafe_count);
  out.shield_interventions(in.shield_interventions);
  // string<200>: fixed_string truncates, which is acceptable for a human-readable detail.
  out.detail(in.detail);
}

void from_msg(const msg::AgentStatus& in, link::AgentStatusMsg& out) {
  out.stamp_ns = in.stamp_ns();
  out.uav_id = in.uav_id();
  out.mission_id = in.mission_id();
  out.state = raw_enum<link::Lifecycle>(in.state());
  // assign(): the strings keep their capacity, so a reused message does not allocate.
  out.model_checksum.assign(in.model_checksum().c_str());
  out.role.assign(in.role().c_str());
  out.last_step = in.last_step();
  out.inference_us = in.inference_us();
  out.failsafe_count = in.failsafe_count();
  out.shield_interventions = in.shield_interventions();
  out.detail.assign(in.detail().c_str());
}

void to_msg(const link::MissionStatusMsg& in, msg::MissionStatus& out) {
  if (in.uavs.size() > kMaxUavs) throw DdsError("mission status has more than 128 UAVs");
  out.stamp_ns(in.stamp_ns);
  out.mission_id(in.mission_id);
  out.step(in.step);
  out.outcome(static_cast<msg::Outcome>(in.outcome));
  out.return_sum(in.return_sum);
  out.literature_return(in.literature_return);
  out.landmarks_occupied(in.landmarks_occupied);
  out.uav_collisions(in.uav_collisions);
  out.captures(in.captures);
  out.rejected_unknown(in.rejected_unknown);
  out.revision(in.revision);
  out.commands_handled(in.commands_handled);
  out.last_command_ok(in.last_command_ok);
  out.last_command_reply(in.last_command_reply);  // string<200>: truncated, human-readable
  out.uavs().resize(in.uavs.size());
  for (std::size_t i = 0; i < in.uavs.size(); ++i) {
    const link::UavFlags& f = in.uavs[i];
    msg::UavFlags& m = out.uavs()[i];
    m.uav_id(static_cast<std::uint16_t>(f.uav_id));
    m.alive(f.alive);
    m.failsafe_steps(f.failsafe_steps);
    m.missed_deadlines(f.missed_deadlines);
    m.rejected_actions(f.rejected_actions);
  }
}

void from_msg(const msg::MissionStatus& in, link::MissionStatusMsg& out) {
  out.stamp_ns = in.stamp_ns();
  out.mission_id = in.mission_id();
  out.step = in.step();
  out.outcome = raw_enum<link::Outcome>(in.outcome());
  out.return_sum = in.return_sum();
  out.literature_return = in.literature_return();
  out.landmarks_occupied = in.landmarks_occupied();
  out.uav_collisions = in.uav_collisions();
  out.captures = in.captures();
  out.rejected_unknown = in.rejected_unknown();
  out.revision = in.revision();
  out.commands_handled = in.commands_handled();
  out.last_command_ok = in.last_command_ok();
  out.last_command_reply.assign(in.last_command_reply().c_str());
  out.uavs.resize(in.uavs().size());
  for (std::size_t i = 0; i < in.uavs().size(); ++i) {
    const msg::UavFlags& m = in.uavs()[i];
    link::UavFlags& f = out.uavs[i];
    f.uav_id = m.uav_id();
    f.alive = m.alive();
    f.failsafe_steps = m.failsafe_steps();
    f.missed_deadlines = m.missed_deadlines();
    f.rejected_actions = m.rejected_actions();
  }
}

}  // namespace swarm::dds
