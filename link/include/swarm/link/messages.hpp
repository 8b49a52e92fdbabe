// Plain C++ mirrors of the DDS messages (idl/swarm/msg/*.idl), so the core libraries of
// the onboard process and the ground station never include Fast DDS. The DDS adapters
// convert between these and the generated types (dds::to_msg / dds::from_msg, declared in
// swarm/dds/participant.hpp, defined in dds/src/convert.cpp). Units as in the IDL.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "swarm/world/vec2.hpp"
#include "swarm/world/groups.hpp"
#include "swarm/world/world.hpp"

namespace swarm::link {

enum class Command { kStart, kAbort, kReplace };
enum class Lifecycle { kConfiguring, kReady, kActive, kFailsafe, kError };
enum class Outcome { kWaiting, kRunning, kSucceeded, kFailed, kAborted };

// How an onboard process's status detail starts when it reports, to the next ground
// station, that the previous one was lost mid-mission (docs/runtime.md, "Ground station
// lost"); the ground station records such a report per UAV.
inline constexpr const char* kGroundStationLostNote = "previous ground station lost";

const char* to_string(Command c);
const char* to_string(Lifecycle l);
const char* to_string(Outcome o);

struct Assignment {
  int uav_id = 0;  // = agent index
  world::Role role = world::Role::kUav;
  std::string model_checksum;  // "" = any model of the right role and dims
  int group = -1;   // in groups: this pursuer's (navigate: UAV's) group (-1 = none)
  int target = -1;  // roundup in groups: the agent index of its group's target; navigate in
                    // groups: the index in `fixed` of this UAV's matched landmark (-1 = none)
};

struct MissionInfo {
  std::uint64_t stamp_ns = 0;
  std::uint32_t mission_id = 0;
  std::uint32_t revision = 0;
  Command command = Command::kStart;
  world::Mission kind = world::Mission::kNavigate;
  int num_uavs = 0;
  int num_targets = 0;
  std::vector<world::Vec2> fixed;  // m; landmarks or obstacles
  std::vector<Assignment> uavs;
  double dt = 0.1;     // s
  int step_limit = 0;  // steps
  double state_timeout = 1.0;  // s, see Mission.idl
  bool shield_enabled = false;  // the collision shield (Mission.idl, docs/shield.md)
  double shield_margin = 0.1;   // m
  int shield_horizon = 6;       // steps
  bool shield_contacts = false; // the shield predicts contact forces (shield::Params::contacts)
  bool shield_crowd = false;    // shield::Params::crowd
  int group_size = 0;           // pursuers (navigate: UAVs) per group (0 = no groups; Mission.idl)
  world::Observation observation;  // what each UAV observes (Mission.idl observation_*)
};

// One UAV's state (UavState.idl).
struct StateMsg {
  int uav_id = 0;
  world::Vec2 p;  // m
  world::Vec2 v;  // m/s
};

// Every UAV's state of one step, one sample per step (StepStates.idl).
struct StepStatesMsg {
  std::uint64_t stamp_ns = 0;
  std::uint32_t mission_id = 0;
  std::uint32_t revision = 0;  // mission revision of this step (see StepStates.idl)
  int step = 0;
  std::vector<StateMsg> uavs;
};

struct ActionMsg {
  std::uint64_t stamp_ns = 0;
  int uav_id = 0;
  std::uint32_t mission_id = 0;
  std::uint32_t revision = 0;  // mission revision whose places the observation used
  int step = 0;
  float ax = 0.0f;  // normalised, [-1, 1]
  float ay = 0.0f;
  bool failsafe = false;
  bool shielded = false;  // the collision shield changed the actor's action
};

struct AgentStatusMsg {
  std::uint64_t stamp_ns = 0;
  int uav_id = 0;
  std::uint32_t mission_id = 0;
  Lifecycle state = Lifecycle::kConfiguring;
  std::string model_checksum;
  std::string role;
  int last_step = -1;
  double inference_us = 0.0;
  std::uint32_t failsafe_count = 0;
  std::uint32_t shield_interventions = 0;
  std::string detail;
};

struct UavFlags {
  int uav_id = 0;
  bool alive = true;
  std::uint32_t failsafe_steps = 0;
  std::uint32_t missed_deadlines = 0;
  std::uint32_t rejected_actions = 0;
};

struct MissionStatusMsg {
  std::uint64_t stamp_ns = 0;
  std::uint32_t mission_id = 0;
  int step = 0;
  Outcome outcome = Outcome::kWaiting;
  double return_sum = 0.0;
  double literature_return = 0.0;
  int landmarks_occupied = 0;
  int uav_collisions = 0;
  int captures = 0;
  std::uint32_t rejected_unknown = 0;
  std::uint32_t revision = 0;          // mission revision in force
  std::uint32_t commands_handled = 0;  // operator commands answered so far
  bool last_command_ok = true;
  std::string last_command_reply;      // what the last command did, or why it was refused
  std::vector<UavFlags> uavs;
};

// World parameters an onboard process needs for observe(): the standard ones of the
// mission kind with the counts and the observation from the mission message.
world::MissionParams params_of(const MissionInfo& m);
// The groups a mission in groups assigns (world/groups.hpp), from its assignments (a mission
// that passed link::check). Throws std::invalid_argument when they are inconsistent.
world::Groups groups_of(const MissionInfo& m);

}  // namespace swarm::link
