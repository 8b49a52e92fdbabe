// One mission as the ground station simulates it, without DDS: the world (reset by the
// episode contract's seed rule, world/episode.hpp, so lockstep runs equal
// `swarm-trainer eval`), the validation
// of incoming actions, per-UAV accounting (alive, failsafe, missed deadlines, rejected
// actions), the metrics of the episode and the recorded trajectory.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "swarm/link/messages.hpp"
#include "swarm/shield/shield.hpp"
#include "swarm/world/config.hpp"
#include "swarm/world/episode.hpp"
#include "swarm/world/groups.hpp"
#include "swarm/world/world.hpp"

namespace swarm::groundstation {

enum class Verdict {
  kAccepted,
  kUnknownUav,   // uav_id not in the mission: counted, never applied
  kInvalid,      // NaN/inf, outside [-1, 1], or computed with another mission revision's
                 // places: counted, never applied; failsafe this step
  kIgnored,      // another mission or another step: late or duplicate, harmless
};

struct UavRecord {
  link::UavFlags flags;
  world::Role role = world::Role::kUav;
  int lost_at_step = -1;           // step at which liveliness was lost (-1 = never)
  link::AgentStatusMsg last_status;
  bool seen = false;               // any status received
  // Rejoin (docs/runtime.md): a lost UAV whose writer came back (or a new one was bound)
  // is awaited again once its status says it flies this mission.
  bool rejoin_pending = false;
  int rejoins = 0;
  int rejoined_at_step = -1;       // last rejoin (-1 = never)
  std::uint32_t lost_steps = 0;    // steps missed while lost, summed over its past losses
                                   // (MissionRun::lost_steps adds the current one)
  std::string report;              // the UAV's report of a lost ground station ("" = none)
  double back_flying_s = -1.0;     // s, last rejoin: its return to its first actor action
  std::uint32_t shield_interventions = 0;  // accepted actions flagged `shielded`
  int last_shielded_step = -1;     // the last step whose accepted action was shielded
  std::string required_checksum;   // model the UAV must fly ("" = any; docs/deploy.md)
  bool scripted = false;           // a target the ground station flies itself (--target flee)
};

// Groups (world/groups.hpp): after the world step `step` struck a target, its group was
// reassigned; the UAVs fly revision `revision`'s groups from step `step` on.
struct ReassignRecord {
  int step = 0;
  std::uint32_t revision = 0;
  std::vector<int> target_of;  // per group: its target's agent index
};

// One row of trajectory.csv: the state after `step` and the u applied in it (0 at step 0).
struct TrajectoryRow {
  int step = 0;
  int uav = 0;
  world::Vec2 p, v, u;
};

// A replace of the landmarks/obstacles: flown from `step` on with `revision`'s places.
struct ReplaceRecord {
  int step = 0;
  std::uint32_t revision = 0;
  std::vector<world::Vec2> places;  // m
};

// A replace the ground station refused (wrong count, outside the arena, one already
// pending): the step it arrived at and why; the mission flew on with its places.
struct RefusedReplaceRecord {
  int step = 0;
  std::string reason;
};

// Places a replace may use: within this many m of the origin on each axis (the arena the
// SVG and the live map draw) for MPE's 1 m spawn square, and 1.5 times the spawn half-width
// of a larger world (navigate12.yaml to navigate100.yaml: issue 19), see place_limit().
constexpr double kPlaceLimit = 1.5;
inline double place_limit(const world::MissionParams& p) {
  const double spawn = p.agent_spawn > p.landmark_spawn ? p.agent_spawn : p.landmark_spawn;
  return spawn * kPlaceLimit > kPlaceLimit ? spawn * kPlaceLimit : kPlaceLimit;
}

class MissionRun {
 public:
  // Configure: resets the world and preallocates everything the loop needs.
  MissionRun(const world::MissionParams& params, std::uint64_t seed, std::uint32_t mission_id,
             int steps);

  const world::MissionParams& params() const { return params_; }
  const world::State& state() const { return state_; }
  int num_agents() const { return n_; }
  int steps() const { return steps_; }
  int step() const { return state_.t; }
  std::uint32_t mission_id() const { return mission_id_; }
  std::uint64_t seed() const { return seed_; }

  // The success rule and the shield settings sent to the UAVs (defaults: at most 0
  // collisions, shield off). Call before mission_info().
  void set_rules(const world::SuccessRule& success, const shield::Params& shield);
  const world::SuccessRule& success_rule() const { return success_; }
  const shield::Params& shield_params() const { return shield_; }

  link::MissionInfo mission_info(link::Command command, double state_timeout) const;
  // Every UAV's state of the current step, in place: no allocation once out.uavs has room
  // for them.
  void fill_states(std::uint64_t stamp_ns, link::StepStatesMsg& out) const;

  // Validates an action for the current step and records it when valid.
  Verdict submit(const link::ActionMsg& a);
  // This UAV has answered the current step (valid or rejected).
  bool answered(int uav) const { return answered_[uav]; }
  // Every UAV alive at the start of the current step, or alive now, has answered it: a UAV
  // lost during a step is still awaited for that step (in lockstep until action_timeout),
  // so a liveliness lapse alone (a lossy or cut link) never changes a lockstep trajectory.
  bool all_answered() const;
  // A lost UAV's action for the current step was accepted (from its bound writer): it is
  // there, alive again, awaited from the next step on; counted as a rejoin. False when it
  // was not lost.
  bool answer_rejoins(int uav);

  // Records a UAV's status. Returns true when it completed a rejoin: the UAV was lost, came
  // back (note_return) and now flies this mission; it is alive again and awaited.
  bool on_status(const link::AgentStatusMsg& s);
  void mark_lost(int uav);
  // A lost UAV speaks again (its writer's liveliness is back, or a new writer was bound).
  void note_return(int uav);
  void note_flying_again(int uav, double seconds) { uavs_[uav].back_flying_s = seconds; }
  bool alive(int uav) const { return uavs_[uav].flags.alive; }
  int alive_count() const;
  // Steps UAV `uav` was lost: its past losses and, while it is still lost, the steps since
  // it was lost (a UAV lost for good counts every step it missed).
  std::uint32_t lost_steps(int uav) const;

  // Why `places` cannot replace this mission's landmarks/obstacles ("" = they can): the
  // count must match, every coordinate be finite and within place_limit(params).
  std::string check_places(const std::vector<world::Vec2>& places) const;
  // Replaces the landmarks/obstacles from the current step on (check_places must pass;
  // throws std::invalid_argument with its reason). Call it between steps (before
  // fill_states), so every state of a step carries the revision its world step is flown
  // with. Recorded in replaces().
  void replace_fixed(const std::vector<world::Vec2>& fixed);
  std::uint32_t revision() const { return revision_; }
  const std::vector<ReplaceRecord>& replaces() const { return replaces_; }
  // A replace refused with `reason` at the current step: recorded in refused_replaces().
  void note_refused_replace(const std::string& reason) {
    refused_replaces_.push_back({state_.t, reason});
  }
  const std::vector<RefusedReplaceRecord>& refused_replaces() const { return refused_replaces_; }

  // Roundup in groups (params.group_size > 0): the groups assigned at the reset state
  // (world::assign_groups, as swarm-trainer eval), sent in every mission sample.
  const world::Groups& groups() const { return groups_; }
  // After advance(): true once when the step struck a target and its group was reassigned
  // (world::reassign_struck); the revision then moves on (one revision per step boundary,
  // shared with a replace at the same boundary) and the caller publishes the mission.
  bool take_reassignment();
  const std::vector<ReassignRecord>& reassignments() const { return reassigns_; }
  // The ground station flies the targets itself with the scripted fleeing rule of
  // `swarm-trainer eval --target flee` (trainer::oracle_actions); they are not awaited.
  void set_scripted_targets();
  bool scripted_targets() const { return scripted_targets_; }
  // Agents flown by UAV processes (all but scripted targets).
  int flown_count() const;
  // The model file index (agent<i>.actor) agent `agent` flies: its own index, or in groups
  // its slot in its group (a target: group_size), as eval takes a 3-pursuer model folder.
  int model_index(int agent) const;
  // Places at the start (revision 0).
  const std::vector<world::Vec2>& initial_fixed() const { return initial_fixed_; }
  // Replaces the places the reset drew, before the mission starts (revision 0; e.g. the
  // reconnaissance points). Throws std::invalid_argument as replace_fixed does, or when
  // the mission has started.
  void set_initial_fixed(const std::vector<world::Vec2>& fixed);
  // The mission's own goal instead of the episode contract's (e.g. reconnaissance: the
  // covered fraction); the success rule's collision limits still apply. Before the start.
  void set_goal(std::function<bool()> goal) { goal_ = std::move(goal); }

  // The answer to an operator command, carried by every mission status from now on.
  void answer_command(bool ok, const std::string& reply);
  std::uint32_t commands_handled() const { return commands_handled_; }
  bool last_command_ok() const { return last_command_ok_; }
  const std::string& last_command_reply() const { return last_command_reply_; }
  // The last step's time from states out to every action in, us (-1: not all arrived).
  void note_step_us(double us) { last_step_us_ = us; }
  double last_step_us() const { return last_step_us_; }
  // Step at which an operator aborted the mission (-1 = not aborted).
  void mark_aborted() { aborted_at_ = state_.t; }
  int aborted_at() const { return aborted_at_; }
  // Steps (1-based, the step whose world step caught it) with at least one capture.
  const std::vector<int>& capture_steps() const { return capture_steps_; }

  // Steps the world with the recorded actions; a UAV without a valid action for this step
  // gets the failsafe action (zero), which is counted (missed deadline when it is alive
  // and did not answer at all). Never allocates.
  void advance();
  // The step limit, or (strike) every target struck: the episode ends as eval's does.
  bool finished() const { return state_.t >= steps_ || world::all_targets_struck(params_, state_); }

  // Fills `out` in place: once its `uavs` has room for every UAV (reserve in configure),
  // this never allocates, so the loop can publish a status every step.
  void fill_status(link::Outcome outcome, std::uint64_t stamp_ns,
                   link::MissionStatusMsg& out) const;
  // The episode contract's success rule (world::episode_success): navigate, every
  // landmark occupied at the last step; roundup, at least one capture.
  bool goal_met() const;
  // The goal met and the collisions within the success rule: the mission succeeded.
  bool succeeded() const;
  // One line for people: goal met or not (an aborted mission: "aborted at step N", no goal
  // verdict), collisions and contacts against the rule.
  std::string verdict() const;
  std::uint32_t total_shield_interventions() const;

  const std::vector<UavRecord>& uavs() const { return uavs_; }
  // The model checksum UAV `uav` must fly: sent in its assignment of the mission, and the
  // controller refuses to start while its status shows another one. Before mission_info().
  void require_checksum(int uav, const std::string& checksum) {
    uavs_.at(static_cast<std::size_t>(uav)).required_checksum = checksum;
  }
  const std::vector<TrajectoryRow>& trajectory() const { return rows_; }
  const world::EpisodeMetrics& metrics() const { return metrics_; }
  // The spawn pairs of the reset state and the overlap steps no controller can avoid.
  const world::SpawnFloor& spawn_floor() const { return spawn_floor_; }
  std::uint32_t rejected_unknown() const { return rejected_unknown_; }
  std::uint32_t total_missed() const;
  // An operator command that is not for this mission (or not a command): counted.
  void count_refused_command() { ++refused_commands_; }
  std::uint32_t refused_commands() const { return refused_commands_; }

 private:
  void record_rows();

  world::MissionParams params_;
  std::uint64_t seed_;
  std::uint32_t mission_id_;
  int n_;
  int steps_;
  std::uint32_t revision_ = 0;
  world::State state_;
  std::vector<world::Vec2> u_;
  std::vector<bool> answered_;
  std::vector<bool> valid_;
  std::vector<bool> awaited_;  // alive when the current step started
  std::vector<UavRecord> uavs_;
  std::vector<TrajectoryRow> rows_;
  std::vector<double> rewards_;
  world::EpisodeMetrics metrics_;
  std::uint32_t rejected_unknown_ = 0;
  world::SuccessRule success_;
  world::SpawnFloor spawn_floor_;
  shield::Params shield_;
  std::vector<ReplaceRecord> replaces_;
  std::vector<RefusedReplaceRecord> refused_replaces_;
  std::vector<world::Vec2> initial_fixed_;
  std::uint32_t commands_handled_ = 0;
  bool last_command_ok_ = true;
  std::string last_command_reply_;
  int aborted_at_ = -1;
  std::vector<int> capture_steps_;
  world::Groups groups_;
  bool groups_changed_ = false;
  int revision_step_ = -1;  // the step boundary of the last revision
  std::vector<ReassignRecord> reassigns_;
  bool scripted_targets_ = false;
  std::vector<world::Vec2> scripted_u_;
  double last_step_us_ = -1.0;
  std::uint32_t refused_commands_ = 0;
  std::function<bool()> goal_;  // empty: the episode contract's goal
};

}  // namespace swarm::groundstation
