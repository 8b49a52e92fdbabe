// Evaluation rollouts: how `swarm-trainer eval` plays an episode. The episode contract it
// shares with the ground station (seed rule, metrics, success, trajectory CSV row) is in
// swarm/world/episode.hpp, so a lockstep mission over DDS equals `eval` bit for bit.
//
// Seeding rule: episode e (0-based) of a run with seed S resets the world with
//   world::Rng rng(world::episode_seed(S, e));  state = world::reset(params, rng);
// and the `random` policy then draws from that same rng, agent by agent, u.x before u.y.
//
// Actor step rule: for each agent i in index order, world::observe(params, i, view of the
// current state, obs) -> policy::ActorRunner::run(obs, a) (float) -> u_i = {double(a[0]),
// double(a[1])}; then world::step(params, state, u) once for all agents.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "swarm/policy/actor.hpp"
#include "swarm/shield/shield.hpp"
#include "swarm/world/config.hpp"
#include "swarm/world/episode.hpp"
#include "swarm/world/groups.hpp"
#include "swarm/world/rng.hpp"
#include "swarm/world/world.hpp"

namespace swarm::trainer {

enum class PolicyKind { kActor, kRandom, kNoop, kOracle };
const char* to_string(PolicyKind k);
PolicyKind policy_kind_from_string(const std::string& s);  // throws std::invalid_argument

// One agent's action from an actor, by the actor step rule. obs_scratch: obs_dim floats.
world::Vec2 actor_action(const world::MissionParams& p, int agent, const world::AgentsView& view,
                         policy::ActorRunner& runner, float* obs_scratch);

// The same on the agent's group observation (world::observe_group; a target:
// world::observe_target_group), for a mission in groups.
world::Vec2 group_action(const world::MissionParams& p, const world::Groups& g, int agent, const world::AgentsView& view,
                         policy::ActorRunner& runner, float* obs_scratch);

// Chooses every agent's u for a state.
class JointPolicy {
 public:
  explicit JointPolicy(PolicyKind kind);
  // kActor: one actor per agent, in agent order. A mission in groups (group_size g > 0)
  // takes the g + 1 actors of a g-pursuer, one-target world instead: a pursuer flies the
  // actor of its slot in its group, a target the last one, each on its group observation.
  // Navigate in groups: the g actors of a g-UAV navigate world, UAV `slot` of a group the
  // slot's actor.
  explicit JointPolicy(const std::vector<policy::Actor>& actors);
  PolicyKind kind() const { return kind_; }
  // `groups`: the mission's groups (required when p.group_size > 0 and actors fly).
  void act(const world::MissionParams& p, const world::State& s, world::Rng& rng, world::Vec2* u,
           const world::Groups* groups = nullptr);

  // Roundup: who flies the targets, whatever flies the pursuers. kOwn: the policy above
  // (the target trained alongside the pursuers); kFlee: the scripted fleeing target of the
  // oracle; kModels: other actors (cross-play), one per target in agent order.
  enum class Target { kOwn, kFlee, kModels };
  void set_target_flee();
  // In groups: one actor (a g-pursuer world's target) flies every target.
  void set_target_models(const std::vector<policy::Actor>& targets);
  Target target() const { return target_; }

 private:
  void act_own(const world::MissionParams& p, const world::State& s, world::Rng& rng, world::Vec2* u,
               const world::Groups* groups);
  void override_targets(const world::MissionParams& p, const world::State& s, world::Vec2* u,
                        const world::Groups* groups);

  PolicyKind kind_;
  std::vector<policy::ActorRunner> runners_;
  std::vector<float> obs_;
  Target target_ = Target::kOwn;
  std::vector<policy::ActorRunner> target_runners_;
  std::vector<world::Vec2> scripted_;  // scratch: the oracle's joint action
};

// What one episode gave: the episode contract's metrics (world::EpisodeMetrics, the same
// accumulator as the ground station's) and what the shield and the spawn add to them.
struct EpisodeStats : world::EpisodeMetrics {
  // Overlapping pairs in the reset state: they overlap at step 1 whatever anyone does
  // (positions advance with the old, zero velocity), the floor no controller can beat.
  int spawn_overlaps = 0;            // UAV-UAV (roundup: pursuer) pairs
  int spawn_obstacle_overlaps = 0;   // (pursuer, obstacle) pairs
  int shield_interventions = 0;      // actions the shield changed, summed over agents and steps
  // Overlap steps of those spawn pairs until they first separate (counted in collisions /
  // obstacle_contacts too): a deep spawn overlap takes more than one step to clear under
  // the speed cap, whatever anyone does.
  int spawn_contact_steps = 0;
  int spawn_obstacle_contact_steps = 0;
  // The floor of those steps: the fewest any controller can fly (world::spawn_floor).
  world::SpawnFloor floor;
  int reassignments = 0;  // groups: step boundaries at which a struck target's group moved
};

// The groups a mission's episode flies in, as the ground station keeps them: assigned at
// the reset state (world::assign_groups), then after every step with a strike the struck
// targets' groups are reassigned (world::reassign_struck) before the next step's actions.

// Called with step 0 and the reset state (u = nullptr), then after each step t = 1..T with
// the state after the step and the u that was applied.
using StepSink = std::function<void(int step, const world::State& s, const world::Vec2* u)>;

// Plays episode `episode` of a run with seed `seed`; returns what its steps added up to
// (returns under params.reward). With a shield, every step's actions pass through
// shield->apply() (after the policy, before world::step); the shield is reset at the start
// of the episode. `places` (reconnaissance: the planned points) replace the landmarks the
// reset drew, before the first step (the agents' reset is the same).
EpisodeStats rollout_episode(const world::MissionParams& p, JointPolicy& policy, std::uint64_t seed,
                             std::uint64_t episode, const StepSink& sink = {},
                             shield::TeamShield* shield = nullptr,
                             const std::vector<world::Vec2>* places = nullptr);

struct Stat {
  double mean = 0.0;
  double ci95 = 0.0;  // half-width, 1.96 * sample sd / sqrt(n)
};
Stat stat_of(const std::vector<double>& xs);

struct EvalSummary {
  std::string mission, policy;
  // The success rule came from a mission file (the one the ground station flies); false:
  // from the world stored in the models, which keeps no `success:` section.
  bool rule_of_mission_file = true;
  std::string target = "own";  // roundup: own | flee | models (eval --target, --target-models)
  std::string target_models;   // the folder of --target-models
  std::uint64_t seed = 0;
  int episodes = 0;
  int episode_length = 0;  // steps per episode
  Stat R, d_per_step, collisions, obstacle_contacts, landmarks_occupied, captures, first_capture_step;
  // Avoidable = per episode, collisions (contacts) minus the pairs that overlapped at spawn.
  Stat spawn_overlaps, spawn_obstacle_overlaps, avoidable_collisions, avoidable_obstacle_contacts;
  Stat shield_interventions;
  // The same with the whole first contact of the spawn pairs taken out (collisions minus
  // spawn_contact_steps).
  Stat spawn_contact_steps, spawn_obstacle_contact_steps, collisions_beyond_spawn_contact,
      obstacle_contacts_beyond_spawn_contact;
  // And with the spawn floor taken out (collisions minus world::spawn_floor's steps): what
  // a controller could have avoided; `success: count: avoidable` counts these.
  Stat spawn_floor_steps, spawn_obstacle_floor_steps, collisions_beyond_floor, obstacle_contacts_beyond_floor;
  double success_rate = 0.0;       // the goal met (collisions not considered)
  double safe_success_rate = 0.0;  // the goal met within the success rule's collision limits
  int episodes_with_capture = 0;
  // Roundup with strike (several targets): targets struck per episode, the rate of
  // episodes with every target struck, and the step of the last strike in those episodes.
  Stat targets_struck, last_strike_step, reassignments;
  double all_struck_rate = 0.0;
  int episodes_all_struck = 0;
  shield::Params shield;
  world::SuccessRule success;
};

// Whether an episode met the mission's goal within the success rule.
bool safe_success(const world::MissionParams& p, const EpisodeStats& st, const world::SuccessRule& rule);

// Plays episodes 0..n-1. dump_csv (may be null) receives the trajectory rows
// `episode,step,uav,x,y,vx,vy,ax,ay` (%.17g; ax, ay = the u applied in that step, 0 at step 0).
// The shield is off by default: then the results are those of the actions alone.
EvalSummary evaluate(const world::MissionParams& p, JointPolicy& policy, std::uint64_t seed, int n,
                     std::FILE* dump_csv = nullptr, const shield::Params& shield = {},
                     const world::SuccessRule& success = {});
void write_dump_header(std::FILE* f);
std::string summary_json(const EvalSummary& s);
std::string summary_table(const EvalSummary& s);

// The world a model was trained in: its mission_config text (format version 2: the
// effective world; version 1: the mission file as read, to which the training config's
// reward and episode_length overrides are applied here, as the trainer applied them).
world::MissionParams params_from_meta(const policy::ActorMeta& meta, const std::string& what);
// The whole mission (params, success rule, shield section) stored in a model file.
world::MissionFile mission_from_meta(const policy::ActorMeta& meta, const std::string& what);

}  // namespace swarm::trainer
