// The collision shield: takes the actor's action and one UAV's view of the world (its own
// position and velocity, the others' positions, the mission's fixed places) and returns
// the nearest action that keeps every other UAV (and, in roundup, every obstacle) at least
// the sum of the radii plus a margin away over a short horizon. The prediction uses the
// world's own dynamics (dt, damping, accel, speed cap) for this UAV, its action held
// constant, and the others coasting (no force) with velocities estimated from the previous
// view, because a UAV's observation does not carry the other UAVs' velocities; with
// `contacts`, the others also get the contact forces of the positions seen.
// A roundup pursuer is not shielded against the target it must catch; the target itself
// is not shielded (it is not one of ours). Deterministic; configure allocates, filter()
// never allocates nor throws. See docs/shield.md.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "swarm/world/config.hpp"
#include "swarm/world/world.hpp"

namespace swarm::shield {

// The mission file's top-level `shield:` section.
struct Params {
  bool enabled = false;  // off by default: old mission files fly as before
  double margin = 0.1;   // m, kept beyond the sum of the two radii
  int horizon = 6;       // steps predicted; the action affects positions from step 2 on
  // Predict the world's contact forces too: the push that overlapping agents get (a spawn
  // overlap bounces both apart at full speed), on the others and on this UAV. Off by
  // default: the missions tuned without it fly as before (docs/shield.md).
  bool contacts = false;
  // Crowds (several UAVs, a spawn pair bouncing into a third): implies `contacts` and adds
  // (1) the contact forces over the whole horizon, not only the first step: the others
  // push each other at every predicted step, and this UAV's second step gets the push of
  // the positions after the first (right after reset those are the positions seen, so a
  // spawn pair is kicked twice); (2) when no candidate is safe, the one whose first
  // predicted contact (the radii touching, margin aside) comes latest, then the shallowest
  // contact there, instead of the most clearance over the horizon; (3) in that search the
  // worst threat, when it is a UAV of ours (its shield runs the same rule), is taken to
  // escape by the mirror of this UAV's action, so both share the escape instead of each
  // taking the other as coasting. Off by default (reconnaissance6.yaml: true;
  // docs/shield.md).
  bool crowd = false;
  bool predicts_contacts() const { return contacts || crowd; }
};
constexpr int kMaxHorizon = 50;

// Reads the `shield:` map (null node: the defaults). Throws world::ConfigError naming
// file:line: shield.key: problem.
Params parse_params(const YAML::Node& node, const std::string& file);
// Checks ranges; throws std::invalid_argument naming the field.
void validate(const Params& p);
// The settings a mission flies, in one line that swarm-trainer eval and swarm-groundstation
// both print (issue 23): "shield on (margin 0.1 m, horizon 6 steps, contacts off, crowd
// off); success: the goal with at most 0 avoidable collisions, 0 obstacle contacts".
std::string describe(const Params& shield, const world::SuccessRule& success);

// Whether the shield acts for this agent: navigate UAVs and roundup pursuers.
bool shielded(const world::MissionParams& p, int agent);

class Shield {
 public:
  Shield() = default;
  // Configure: sizes every buffer for this mission (may allocate and throw).
  Shield(const world::MissionParams& world, int agent, const Params& params);

  // A new episode or mission: forgets the previous view and zeroes the count.
  void reset();
  // The action to fly at `step` (the view's step: 0 right after reset). `u` is the actor's
  // action; it is returned unchanged (bit for bit) when it is safe, when the shield is off
  // and for agents that are not shielded. A changed action has float-exact components, so
  // it survives the float ActionCommand unchanged. Never allocates, never throws.
  world::Vec2 filter(int step, const world::AgentsView& view, world::Vec2 u);

  bool last_changed() const { return last_changed_; }
  // Actions changed since reset().
  std::uint32_t interventions() const { return interventions_; }
  // Minimum predicted clearance (m, distance minus radii minus margin) of the action flown
  // by the last filter() call; +inf when there is nothing to avoid.
  double last_clearance() const { return last_clearance_; }
  const Params& params() const { return params_; }

 private:
  struct Obstacle {
    int index;      // agent index, or fixed-entity index when fixed
    bool fixed;
    double radius;   // m, the obstacle's radius + own radius + margin
    double radius2;  // m^2, radius squared
    double accel;    // m/s^2 per unit action (agents; 0 for fixed ones)
  };
  // Minimum clearance of candidate c over the horizon; with stop_if_unsafe it returns -1
  // at the first intrusion found (and otherwise +inf). `worst` (may be null) gets the
  // obstacle it was against. It returns as soon as the minimum is below `floor`.
  double clearance(world::Vec2 c, bool stop_if_unsafe, int* worst,
                   double floor = -std::numeric_limits<double>::infinity()) const;
  // The first predicted step (0-based, as in predicted_) at which candidate c touches an
  // obstacle (the radii alone, without the margin); horizon when it never does.
  // `gap` gets the deepest gap at that step (< 0; untouched when it never does).
  int first_contact(world::Vec2 c, double* gap) const;
  // Walks candidate c's own predicted trajectory (c held constant): visit(h, p) gets this
  // UAV's position after step h + 2 for h = 0 .. horizon - 1 and stops the walk by returning
  // true. Returns the h it stopped at (horizon when it never did).
  template <class Visit>
  int walk_own(world::Vec2 c, Visit&& visit) const;
  // This UAV at p minus obstacle o at predicted step h, with the mirrored escape of the
  // obstacle taken to mirror candidate c (crowd).
  world::Vec2 offset(std::size_t o, int h, world::Vec2 p, world::Vec2 c) const;
  void remember(int step, const world::AgentsView& view);
  // The world's contact force (m/s^2, mass 1) on agent j at positions p (every agent's).
  world::Vec2 contact_on(int j, const world::Vec2* p, const world::Vec2* fixed) const;
  // crowd: predicts every other agent jointly (their contacts on each other at
  // every step) into predicted_, and own_contact_dv2_.
  void predict_jointly(const world::AgentsView& view, bool have_prev);

  world::MissionParams world_;
  Params params_;
  int agent_ = 0;
  bool active_ = false;
  double own_speed_cap_ = 0.0;
  double accel_ = 0.0;
  std::vector<Obstacle> obstacles_;
  std::vector<world::Vec2> predicted_;  // obstacles x horizon: positions at steps 2..H+1
  std::vector<double> gain_;             // horizon: displacement per unit action / accel (crowd)
  int recip_ = -1;                      // crowd: the obstacle taken to mirror the candidate
  std::vector<world::Vec2> offsets_;    // candidate actions relative to the actor's
  std::vector<world::Vec2> prev_p_;     // every agent's position in the previous view
  int prev_step_ = -1;
  world::Vec2 p1_, v0_;                 // own position after step 1, own velocity now
  world::Vec2 own_contact_dv_;          // own velocity change from contacts in the next step
  world::Vec2 own_contact_dv2_;         // crowd: the same in the step after it
  std::vector<world::Vec2> jq_, jv_, jf_;  // crowd: every agent's predicted state, force
  bool last_changed_ = false;
  std::uint32_t interventions_ = 0;
  double last_clearance_ = 0.0;
};

// One shield per agent, for the simulator's loop (swarm-trainer eval): every agent sees
// the world state.
class TeamShield {
 public:
  TeamShield(const world::MissionParams& world, const Params& params);
  void reset();
  // Filters u[i] for every agent from the state after `step` steps; returns how many
  // actions changed. Never allocates.
  int apply(const world::State& s, world::Vec2* u);
  bool enabled() const { return params_.enabled; }
  std::uint32_t interventions() const;

 private:
  Params params_;
  std::vector<Shield> shields_;
};

}  // namespace swarm::shield
