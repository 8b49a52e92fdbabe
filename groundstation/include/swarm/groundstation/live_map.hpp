// What the live map shows, handed from the mission loop to the HTTP thread (map_server.hpp)
// without the loop ever waiting on a browser: the loop copies a snapshot of the mission into
// a bounded buffer (the latest snapshot plus every UAV's trail, sized at configure) under a
// mutex that readers hold only for a copy; the HTTP thread takes copies and writes the JSON.
// Operator commands from the page travel the other way through a small bounded queue.
// No DDS, no HTTP here.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "swarm/groundstation/mission_run.hpp"
#include "swarm/groundstation/recon.hpp"
#include "swarm/link/messages.hpp"

namespace swarm::groundstation {

struct MapUav {
  int id = 0;
  world::Role role = world::Role::kUav;
  world::Vec2 p, v;  // m, m/s
  std::string state;  // active | failsafe | lost | aborted | waiting | ready | configuring | error
  std::uint32_t failsafe_steps = 0;
  std::uint32_t missed = 0;
  std::uint32_t rejected = 0;
  std::uint32_t shield_interventions = 0;  // the UAV's actions the shield changed so far
  int shield_last_step = -1;               // the last step it changed one (-1: never)
  bool shield_active = false;              // it changed one within kShieldRecentSteps
};

// "shield active" on the map: the shield changed the UAV's action within this many steps.
constexpr int kShieldRecentSteps = 10;

struct MapSnapshot {
  std::uint64_t seq = 0;  // +1 per publish
  std::string mission;    // navigate | roundup (reconnaissance flies as navigate)
  std::uint32_t mission_id = 0;
  std::string mode;       // lockstep | realtime
  double rate_hz = 0.0;   // realtime only
  int step = 0;
  int steps = 0;
  std::string outcome = "waiting";  // waiting | running | succeeded | failed | aborted | error
  std::string error;
  double R = 0.0;
  int collisions = 0;
  int captures = 0;
  int landmarks_occupied = 0;
  std::uint32_t missed_deadlines = 0;
  double step_us = -1.0;  // the last step's states-out to actions-in time (-1: not all in)
  std::uint32_t revision = 0;
  std::vector<world::Vec2> fixed;  // landmarks (navigate) or obstacles (roundup), m
  std::vector<world::Vec2> initial_places;  // revision 0's
  std::vector<bool> covered;       // navigate: each landmark occupied now
  std::vector<ReplaceRecord> replaces;
  int aborted_at = -1;
  std::uint32_t commands_handled = 0;
  bool last_command_ok = true;
  std::string last_command_reply;
  std::vector<MapUav> uavs;
  // Reconnaissance (set_recon; empty area otherwise): the area, each live UAV's detection
  // footprint (a disc of footprint_radius around it), the latest plan's points and the
  // fractions (docs/missions.md).
  std::vector<world::Vec2> recon_area;  // m, polygon
  double footprint_radius = 0.0;        // m
  std::vector<world::Vec2> recon_points;
  double planned_fraction = 0.0, covered_fraction = 0.0;
  // Sizes for drawing, m.
  double uav_size = 0.0, target_size = 0.0, fixed_size = 0.0, occupy_radius = 0.0;
};

class LiveMap {
 public:
  // Sizes every buffer for `run` (call at configure, on the mission thread).
  LiveMap(const MissionRun& run, const std::string& mode, double rate_hz);
  // Reconnaissance: the tracker whose area, footprints, plan and fractions every publish
  // copies (configure, on the mission thread; it must outlive the mission).
  void set_recon(const ReconTracker* recon, const MissionRun& run);

  // Mission thread: copies the mission's state in. Never waits on a reader beyond its copy.
  void publish(const MissionRun& run, link::Outcome outcome);
  // Mission thread, once at the end: the final outcome, any error, and trajectory.csv's text
  // for the page's replay.
  void finish(const MissionRun& run, link::Outcome outcome, const std::string& error,
              std::string trajectory_csv);

  // HTTP thread: the latest snapshot; with `trails`, every UAV's positions so far.
  MapSnapshot snapshot() const;
  std::vector<std::vector<world::Vec2>> trails() const;
  std::string trajectory_csv() const;
  bool finished() const;
  // Waits until a snapshot newer than `seq` is out, `until` passes or close(); returns the
  // latest seq.
  std::uint64_t wait_newer(std::uint64_t seq, std::chrono::steady_clock::time_point until) const;
  void close();  // wakes every waiter for good (the server is stopping)
  bool closed() const;

  // HTTP thread: queues an operator command (bounded: false when full). Then `wake` is
  // called so the loop takes it at once.
  bool push_command(const link::MissionInfo& c);
  std::function<void()> wake;
  // Mission thread (Hooks::commands): moves queued commands into `out`, within its
  // capacity (the inbox's fixed room); the rest stay queued for the next poll.
  void take_commands(std::vector<link::MissionInfo>& out);

  // JSON of a snapshot (and the trails when given), as the page reads it.
  static std::string to_json(const MapSnapshot& s,
                             const std::vector<std::vector<world::Vec2>>* trails = nullptr);

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable cv_;
  MapSnapshot snap_;
  std::vector<std::vector<world::Vec2>> trails_;
  std::vector<std::uint32_t> failsafe_seen_;
  const ReconTracker* recon_ = nullptr;  // failsafe_steps at the previous publish
  std::string csv_;
  bool finished_ = false;
  bool closed_ = false;
  std::vector<link::MissionInfo> commands_;
};

// A random hex token of `bytes` bytes (std::random_device) for the page's operator actions.
std::string make_token(int bytes = 16);

}  // namespace swarm::groundstation
