// The simulated world: MPE2 / PettingZoo v3 particle physics for the two missions
// (specification: shared spec world.md). Plain data plus free functions; the caller
// owns the loop and the RNG. Shared by the trainer, the ground station and the
// onboard process (observation building). No DDS here.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "swarm/world/rng.hpp"
#include "swarm/world/vec2.hpp"

namespace swarm::world {

enum class Mission { kNavigate, kRoundup };
// kAlloc: the paper's collaborative allocation (section 5.1), navigate only; docs/world.md.
enum class RewardScheme { kStandard, kPaper, kAlloc };
// Navigate: every agent is a kUav. Roundup: agents 0..P-1 are kPursuer, then kTarget.
enum class Role { kUav, kPursuer, kTarget };

const char* to_string(Mission m);
const char* to_string(RewardScheme r);
const char* to_string(Role r);
// Throw std::invalid_argument on an unknown name.
Mission mission_from_string(const std::string& s);
RewardScheme reward_scheme_from_string(const std::string& s);
Role role_from_string(const std::string& s);

// Physical parameters of one kind of agent. Sizes in m (radius), accel in m/s^2 per unit
// action, max_speed in m/s (0 = no cap).
struct AgentKind {
  double size = 0.15;
  double accel = 5.0;
  double max_speed = 0.0;
};

// What each UAV observes (docs/world.md "Local observation"). kFull: MPE's observation of
// every other agent and every landmark (spec section 6), whose size grows with N. kLocal: a
// fixed-size observation that any swarm size fits: own velocity and position, then the
// `neighbours` nearest other UAVs (slot: present, relative position, relative velocity) and
// the `landmarks` nearest landmarks (slot: present, relative position), each sorted by
// distance (ties: lower index first); a slot with nobody within `range` m is all zeros.
// Navigate without groups only. Mission file: `observation: {kind: local, neighbours: k,
// landmarks: m, range: r}` at the top level; absent = full (the golden episodes, every
// model trained before it).
enum class ObservationKind { kFull, kLocal };
struct Observation {
  ObservationKind kind = ObservationKind::kFull;
  int neighbours = 0;  // k, local only
  int landmarks = 0;   // m, local only
  double range = 0.0;  // m, local only
  bool operator==(const Observation& o) const {
    return kind == o.kind && neighbours == o.neighbours && landmarks == o.landmarks && range == o.range;
  }
  bool operator!=(const Observation& o) const { return !(*this == o); }
};
// Slots of each kind a local observation may have.
constexpr int kMaxLocalSlots = 16;
constexpr int kLocalNeighbourSlot = 5;  // present, dx, dy, dvx, dvy
constexpr int kLocalLandmarkSlot = 3;   // present, dx, dy
// "full", or "local k=4 m=4 range=2" (messages and model summaries).
std::string to_string(const Observation& o);

// Every parameter of a mission. Defaults are the standard MPE values (spec section 1, 2).
struct MissionParams {
  Mission mission = Mission::kNavigate;
  int num_uavs = 3;        // navigate: agents; roundup: pursuers
  int num_landmarks = 3;   // navigate only
  int num_targets = 1;     // roundup only
  int num_obstacles = 2;   // roundup only
  AgentKind uav{0.15, 5.0, 0.0};
  AgentKind target{0.05, 4.0, 1.3};
  double landmark_size = 0.05;   // m; navigate landmarks never collide
  double obstacle_size = 0.2;    // m; roundup obstacles collide and are immovable
  double occupy_radius = 0.1;    // m; a landmark is occupied when its nearest UAV is closer
  double dt = 0.1;               // s
  double damping = 0.25;         // fraction of velocity lost per step
  double contact_force = 100.0;  // N
  double contact_margin = 0.001; // m
  double agent_spawn = 1.0;      // agents spawn in U[-a, a]^2
  double landmark_spawn = 1.0;   // navigate landmarks spawn in U[-a, a]^2
  double obstacle_spawn = 0.9;   // roundup obstacles spawn in U[-a, a]^2
  // m between any two agents' centres at reset; 0 (MPE, the golden episodes): agents spawn
  // independently and may overlap. > 0: each agent is redrawn until it is this far from the
  // ones before it (docs/world.md "Spawn separation"). Model files carry it only when > 0.
  double spawn_separation = 0.0;
  int episode_length = 25;       // steps, then truncation
  RewardScheme reward = RewardScheme::kStandard;
  // m added to the sum of radii when the `alloc` reward penalises two UAVs for being too
  // close (a safety margin in training; the metrics always count strict overlap).
  double reward_margin = 0.0;
  // alloc: the penalty grows linearly across the margin (0 at 2 x uav.size + reward_margin,
  // -10 at 2 x uav.size) instead of a full -10 inside it; overlap is always -10.
  bool reward_margin_ramp = false;
  // Roundup, several targets (docs/world.md "Strikes and groups"). strike: a capture ends
  // that target (the paper's "suicidal destruction"): from the step after it is struck it
  // no longer moves, collides, scores or counts as captured. Off (the MPE world, the
  // golden episodes) by default.
  bool strike = false;
  // 0: every agent observes the whole world (MPE). g > 0: the pursuers fly in groups of g,
  // one target each (num_uavs = g x num_targets), each observing only its own group
  // (observe_group, swarm/world/groups.hpp), so a g-pursuer actor flies any k.
  int group_size = 0;
  // What each agent observes (above).
  Observation observation;
};

// Roundup pursuers get these parameters when a mission file does not say otherwise.
MissionParams default_params(Mission m);
// Throws std::invalid_argument naming the field when a value is out of range.
void validate(const MissionParams& p);

int num_agents(const MissionParams& p);          // navigate: N; roundup: P + T
int num_fixed(const MissionParams& p);           // landmarks (navigate) or obstacles (roundup)
Role role_of(const MissionParams& p, int agent);
const AgentKind& kind_of(const MissionParams& p, int agent);
int obs_dim(const MissionParams& p, int agent);  // spec section 6
// The same layout in words, as a model file records it: "v2,p2,rel_landmarks6,rel_others4,
// comm4" (navigate N=3); roundup "v2,p2,rel_obstacles<2F>,rel_others<2(N-1)>[,v_targets<2k>]";
// local "v2,p2,neighbours<k>x5,landmarks<m>x3" (the same for every N).
std::string obs_layout(const MissionParams& p, int agent);
constexpr int kActDim = 2;

// The world state. Agents in index order; `fixed` holds the landmarks (navigate) or the
// obstacles (roundup), which never move.
struct State {
  std::vector<Vec2> p;      // m
  std::vector<Vec2> v;      // m/s
  std::vector<Vec2> fixed;  // m
  int t = 0;                // steps taken since reset
  // Roundup with strike: per target (agent num_uavs + j), the step that struck it (0 = not
  // struck). Sized by reset(); always 0 without strike.
  std::vector<int> struck_at;
  std::vector<Vec2> force;  // scratch for step(), sized by reset() so step() never allocates
};

State reset(const MissionParams& p, Rng& rng);

// One step of the world. `u` holds num_agents actions in [-1,1]^2. A non-finite component
// is replaced by 0 and components are clamped to [-1,1]; the count of such repairs is
// returned so callers can report it (the ground station rejects them before this).
int step(const MissionParams& p, State& s, const Vec2* u);

// What one agent knows when it builds its observation: its own index, every agent's
// position and velocity as that agent last learned them (index order, its own included),
// and the fixed entities of the mission. The world passes its own state; the onboard
// process passes the states it received over DDS. `out` has obs_dim(p, agent) floats.
struct AgentsView {
  const Vec2* p;
  const Vec2* v;
  const Vec2* fixed;
};
void observe(const MissionParams& p, int agent, const AgentsView& view, float* out);
// Convenience: all agents' observations from the world state, concatenated in agent order.
void observe_all(const MissionParams& p, const State& s, std::vector<float>& out);

// Rewards after a step, one per agent, under the mission's reward scheme (spec section 7
// for kStandard; the paper's Eq. 3, 5, 7 for kPaper; section 5.1's allocation for kAlloc;
// see docs/world.md). Not for a real-time loop: kAlloc keeps per-thread scratch that
// grows on the first call with a given number of UAVs and landmarks.
void rewards(const MissionParams& p, const State& s, RewardScheme scheme, double* out);
inline void rewards(const MissionParams& p, const State& s, double* out) {
  rewards(p, s, p.reward, out);
}

// Per-step metrics, computed from the positions after a step.
struct StepMetrics {
  int uav_collisions = 0;     // overlapping UAV-UAV pairs (roundup: pursuer pairs)
  int obstacle_contacts = 0;  // overlapping (agent, obstacle) pairs
  int captures = 0;           // overlapping (pursuer, target) pairs
  int landmarks_occupied = 0; // landmarks whose nearest UAV is closer than occupy_radius
  double nearest_sum = 0.0;   // D_t: sum over landmarks of the nearest UAV's distance, m
  double literature_reward = 0.0;  // this step's share of the literature-scale return R
  int strikes = 0;            // roundup with strike: targets struck in this step
};
StepMetrics metrics(const MissionParams& p, const State& s);

// Roundup with strike: target `target` (agent index) was struck in a step before the
// state's current one (then it no longer moves, collides or scores). Always false without
// strike, so the MPE world is unchanged.
inline bool struck_before(const MissionParams& p, const State& s, int target) {
  if (!p.strike) return false;
  const int at = s.struck_at[static_cast<std::size_t>(target - p.num_uavs)];
  return at > 0 && at < s.t;
}
// Struck at any step up to the state's (inclusive).
inline bool struck(const MissionParams& p, const State& s, int target) {
  return p.strike && s.struck_at[static_cast<std::size_t>(target - p.num_uavs)] > 0;
}
int targets_struck(const MissionParams& p, const State& s);
// Roundup with strike: every target is struck, so the episode ends here (before
// episode_length; eval and the ground station stop alike).
inline bool all_targets_struck(const MissionParams& p, const State& s) {
  return p.strike && targets_struck(p, s) == p.num_targets;
}

// Maps an MPE continuous action [noop, left, right, down, up] to the project's u (spec 3).
Vec2 mpe_action_to_u(const double* a5);

}  // namespace swarm::world
