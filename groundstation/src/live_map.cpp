#include "swarm/groundstation/live_map.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <random>

namespace swarm::groundstation {

namespace {

// Operator commands waiting for the loop; a page cannot flood it.
constexpr std::size_t kMaxQueuedCommands = 8;

// After an abort every live UAV holds the failsafe action until the mission ends, whatever
// its last status said: the page shows "aborted", not the "active" it last reported.
const char* uav_state(const UavRecord& u, bool failsafe_this_step, bool aborted) {
  if (!u.flags.alive) return "lost";
  if (aborted) return "aborted";
  if (!u.seen) return "waiting";
  const link::Lifecycle l = u.last_status.state;
  if (l == link::Lifecycle::kActive && failsafe_this_step) return "failsafe";
  return link::to_string(l);
}

}  // namespace

LiveMap::LiveMap(const MissionRun& run, const std::string& mode, double rate_hz) {
  const world::MissionParams& p = run.params();
  const bool navigate = p.mission == world::Mission::kNavigate;
  snap_.mission = world::to_string(p.mission);
  snap_.mission_id = run.mission_id();
  snap_.mode = mode;
  snap_.rate_hz = mode == "realtime" ? rate_hz : 0.0;
  snap_.steps = run.steps();
  snap_.fixed = run.state().fixed;
  snap_.initial_places = run.initial_fixed();
  snap_.covered.assign(navigate ? snap_.fixed.size() : 0, false);
  snap_.uav_size = p.uav.size;
  snap_.target_size = p.target.size;
  snap_.fixed_size = navigate ? p.landmark_size : p.obstacle_size;
  snap_.occupy_radius = navigate ? p.occupy_radius : 0.0;
  snap_.last_command_reply.reserve(200);
  snap_.uavs.resize(run.num_agents());
  trails_.resize(run.num_agents());
  for (auto& t : trails_) t.reserve(static_cast<std::size_t>(run.steps()) + 1);
  failsafe_seen_.assign(run.num_agents(), 0);
  commands_.reserve(kMaxQueuedCommands);
  publish(run, link::Outcome::kWaiting);
}

void LiveMap::set_recon(const ReconTracker* recon, const MissionRun& run) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    recon_ = recon;
    snap_.recon_area = recon != nullptr ? recon->spec().area : std::vector<world::Vec2>{};
    snap_.footprint_radius = recon != nullptr ? recon->spec().radius : 0.0;
  }
  publish(run, link::Outcome::kWaiting);
}

void LiveMap::publish(const MissionRun& run, link::Outcome outcome) {
  const world::State& s = run.state();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (recon_ != nullptr) {
      // A new plan (rare: a UAV lost or back) is the only copy that allocates.
      const std::vector<world::Vec2>& points = recon_->plans().back().points;
      if (snap_.recon_points != points) snap_.recon_points = points;
      snap_.planned_fraction = recon_->planned_fraction();
      snap_.covered_fraction = recon_->covered_fraction();
    }
    ++snap_.seq;
    snap_.step = run.step();
    snap_.outcome = link::to_string(outcome);
    const world::EpisodeMetrics& m = run.metrics();
    snap_.R = m.R;
    snap_.collisions = m.collisions;
    snap_.captures = m.captures;
    snap_.landmarks_occupied = m.landmarks_occupied;
    snap_.missed_deadlines = run.total_missed();
    snap_.step_us = run.last_step_us();
    snap_.revision = run.revision();
    snap_.fixed = s.fixed;  // same count: no allocation
    for (std::size_t k = 0; k < snap_.covered.size(); ++k) {
      bool near = false;
      for (int i = 0; i < run.num_agents() && !near; ++i) {
        near = world::norm(s.p[i] - s.fixed[k]) < snap_.occupy_radius;
      }
      snap_.covered[k] = near;
    }
    if (snap_.replaces.size() != run.replaces().size()) snap_.replaces = run.replaces();
    snap_.aborted_at = run.aborted_at();
    snap_.commands_handled = run.commands_handled();
    snap_.last_command_ok = run.last_command_ok();
    snap_.last_command_reply = run.last_command_reply();
    for (int i = 0; i < run.num_agents(); ++i) {
      const UavRecord& u = run.uavs()[i];
      MapUav& v = snap_.uavs[i];
      v.id = i;
      v.role = u.role;
      v.p = s.p[i];
      v.v = s.v[i];
      v.state = uav_state(u, u.flags.failsafe_steps > failsafe_seen_[i] && run.step() > 0,
                          run.aborted_at() >= 0);
      failsafe_seen_[i] = u.flags.failsafe_steps;
      v.failsafe_steps = u.flags.failsafe_steps;
      v.missed = u.flags.missed_deadlines;
      v.rejected = u.flags.rejected_actions;
      v.shield_interventions = u.shield_interventions;
      v.shield_last_step = u.last_shielded_step;
      v.shield_active = u.flags.alive && u.last_shielded_step >= 0 &&
                        run.step() - u.last_shielded_step < kShieldRecentSteps;
      std::vector<world::Vec2>& t = trails_[i];
      // One point per step (a repeated publish of the same step replaces it).
      if (static_cast<int>(t.size()) > run.step()) t.resize(static_cast<std::size_t>(run.step()));
      if (t.size() < t.capacity()) t.push_back(s.p[i]);
    }
  }
  cv_.notify_all();
}

void LiveMap::finish(const MissionRun& run, link::Outcome outcome, const std::string& error,
                     std::string trajectory_csv) {
  publish(run, outcome);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!error.empty()) {
      snap_.outcome = "error";
      snap_.error = error;
    }
    csv_ = std::move(trajectory_csv);
    finished_ = true;
    ++snap_.seq;
  }
  cv_.notify_all();
}

MapSnapshot LiveMap::snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return snap_;
}

std::vector<std::vector<world::Vec2>> LiveMap::trails() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return trails_;
}

std::string LiveMap::trajectory_csv() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return csv_;
}

bool LiveMap::finished() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return finished_;
}

std::uint64_t LiveMap::wait_newer(std::uint64_t seq,
                                  std::chrono::steady_clock::time_point until) const {
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait_until(lock, until, [&] { return snap_.seq > seq || closed_; });
  return snap_.seq;
}

void LiveMap::close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
  }
  cv_.notify_all();
}

bool LiveMap::closed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return closed_;
}

bool LiveMap::push_command(const link::MissionInfo& c) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (finished_ || commands_.size() >= kMaxQueuedCommands) return false;
    commands_.push_back(c);
    commands_.back().mission_id = snap_.mission_id;  // the page's commands are for this mission
  }
  if (wake) wake();
  return true;
}

void LiveMap::take_commands(std::vector<link::MissionInfo>& out) {
  std::lock_guard<std::mutex> lock(mutex_);
  // Only into the room the inbox has (its capacity is fixed); the rest waits for the next.
  std::size_t k = 0;
  for (; k < commands_.size() && out.size() < out.capacity(); ++k) {
    out.push_back(std::move(commands_[k]));
  }
  commands_.erase(commands_.begin(), commands_.begin() + static_cast<std::ptrdiff_t>(k));
}

std::string LiveMap::to_json(const MapSnapshot& s,
                             const std::vector<std::vector<world::Vec2>>* trails) {
  using nlohmann::json;
  auto xy = [](world::Vec2 p) {
    // JSON has no NaN: a non-finite coordinate (never expected) is sent as null.
    return std::isfinite(p.x) && std::isfinite(p.y) ? json::array({p.x, p.y}) : json();
  };
  json j;
  j["seq"] = s.seq;
  j["mission"] = s.mission;
  j["mission_id"] = s.mission_id;
  j["mode"] = s.mode;
  j["rate_hz"] = s.rate_hz;
  j["step"] = s.step;
  j["steps"] = s.steps;
  j["outcome"] = s.outcome;
  if (!s.error.empty()) j["error"] = s.error;
  j["R"] = std::isfinite(s.R) ? json(s.R) : json();
  j["collisions"] = s.collisions;
  j["captures"] = s.captures;
  j["landmarks_occupied"] = s.landmarks_occupied;
  j["missed_deadlines"] = s.missed_deadlines;
  j["step_us"] = s.step_us;
  j["revision"] = s.revision;
  json fixed = json::array();
  for (std::size_t k = 0; k < s.fixed.size(); ++k) {
    json f = {{"p", xy(s.fixed[k])}};
    if (k < s.covered.size()) f["covered"] = static_cast<bool>(s.covered[k]);
    fixed.push_back(f);
  }
  j["fixed"] = fixed;
  json initial = json::array();
  for (const world::Vec2& q : s.initial_places) initial.push_back(xy(q));
  j["initial_places"] = initial;
  json replaces = json::array();
  for (const ReplaceRecord& r : s.replaces) {
    json places = json::array();
    for (const world::Vec2& q : r.places) places.push_back(xy(q));
    replaces.push_back({{"step", r.step}, {"revision", r.revision}, {"places", places}});
  }
  j["replaces"] = replaces;
  j["aborted_at"] = s.aborted_at;
  j["commands_handled"] = s.commands_handled;
  j["last_command_ok"] = s.last_command_ok;
  j["last_command_reply"] = s.last_command_reply;
  json uavs = json::array();
  for (const MapUav& u : s.uavs) {
    json x = {{"id", u.id},
              {"role", world::to_string(u.role)},
              {"p", xy(u.p)},
              {"v", xy(u.v)},
              {"heading", std::atan2(u.v.y, u.v.x)},
              {"state", u.state},
              {"failsafe_steps", u.failsafe_steps},
              {"missed", u.missed},
              {"rejected", u.rejected},
              {"shield_interventions", u.shield_interventions},
              {"shield_last_step", u.shield_last_step},
              {"shield_active", u.shield_active}};
    if (trails && static_cast<std::size_t>(u.id) < trails->size()) {
      json t = json::array();
      for (const world::Vec2& q : (*trails)[u.id]) t.push_back(xy(q));
      x["trail"] = t;
    }
    uavs.push_back(x);
  }
  j["uavs"] = uavs;
  if (!s.recon_area.empty()) {
    json area = json::array(), points = json::array();
    for (const world::Vec2& q : s.recon_area) area.push_back(xy(q));
    for (const world::Vec2& q : s.recon_points) points.push_back(xy(q));
    j["reconnaissance"] = {{"area", area},
                           {"footprint_radius", s.footprint_radius},
                           {"points", points},
                           {"planned_fraction", s.planned_fraction},
                           {"covered_fraction", s.covered_fraction}};
  }
  j["sizes"] = {{"uav", s.uav_size},
                {"target", s.target_size},
                {"fixed", s.fixed_size},
                {"occupy_radius", s.occupy_radius}};
  // Replacement characters for any invalid UTF-8 in a reply (it came from a command).
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string make_token(int bytes) {
  std::random_device rd;
  std::string out;
  char buf[3];
  for (int i = 0; i < bytes; ++i) {
    std::snprintf(buf, sizeof buf, "%02x", static_cast<unsigned>(rd() & 0xFFu));
    out += buf;
  }
  return out;
}

}  // namespace swarm::groundstation
