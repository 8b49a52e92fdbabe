// The onboard agent without DDS: the loaded model, the mission it accepted, the UAV
// states it received (one sample per step with every UAV's state), and the action for
// each step (the actor's, or the failsafe zero action when the input is stale or
// non-finite). The DDS adapter (onboard_node.hpp) feeds it messages and publishes what it
// returns.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "swarm/link/messages.hpp"
#include "swarm/policy/actor.hpp"
#include "swarm/shield/shield.hpp"
#include "swarm/world/groups.hpp"
#include "swarm/world/world.hpp"

namespace swarm::onboard {

class Agent {
 public:
  // Configure: loads and verifies the model file. Throws policy::ModelError naming the
  // file and what is wrong.
  Agent(int uav_id, const std::string& model_path);
  // The same from a model file's bytes (a model deployed over the air); `what` names it
  // in errors.
  Agent(int uav_id, const std::vector<std::uint8_t>& bytes, const std::string& what);

  int uav_id() const { return uav_id_; }
  const std::string& checksum() const { return checksum_; }
  const policy::ActorMeta& meta() const { return actor_.meta; }

  // Whether the mission assigns this UAV at all.
  bool assigned(const link::MissionInfo& m) const;
  // Accepts a start (or replace) of a mission that assigns this UAV. Returns "" when the
  // model fits; otherwise the reason (wrong mission, role, dims or checksum).
  // Allocates the state buffers (configure phase).
  std::string accept(const link::MissionInfo& m);
  // "" when the model fits mission `m` (assigned, kind, role, obs dims; not the checksum),
  // else why. Changes nothing. A per-UAV actor fits a navigate mission of the N it was
  // trained for; a shared actor (policy::is_shared) one of any N without groups that
  // observes what it was trained on (the refusal names both observations).
  std::string fit(const link::MissionInfo& m) const;
  // What a loaded model is, for the checks of a replacement (fits_like); never changes
  // after construction, so a copy can be judged against off the flight thread.
  struct Shape {
    std::string mission;  // ActorMeta::mission
    std::string role;     // ActorMeta::role
    int agent_index = 0;
    int obs_dim = 0;
    world::Observation observation;  // a shared actor's (policy::shared_observation)
  };
  Shape shape() const;
  // "" when this model can replace a model of shape `other` for a UAV without a mission
  // (same mission kind, role and obs dims; shared actors: the same observation), else why.
  std::string fits_like(const Shape& other) const;
  std::string fits_like(const Agent& other) const { return fits_like(other.shape()); }
  // "" when a per-UAV model's agent index is the one this UAV flies in mission `m` (its
  // uav id; in groups its slot, a target the index after the group's pursuers), else why.
  // A shared model (policy::is_shared) has no per-UAV index: always "".
  std::string index_refusal(const link::MissionInfo& m) const;
  // "" when `m` requires no model checksum of this UAV or this model's, else why.
  std::string checksum_refusal(const link::MissionInfo& m) const;
  bool has_mission() const { return has_mission_; }
  const link::MissionInfo& mission() const { return mission_; }

  // Records a step's states (ignored when they belong to another mission or an older
  // step than the newest taken). Never allocates.
  void on_states(const link::StepStatesMsg& s);
  // The newest step whose sample carried this UAV's own state, -1 when none yet.
  int own_step() const { return has_mission_ ? own_step_ : -1; }
  // True when the newest sample is of `step` and had every agent's state exactly once,
  // and this agent has the places of its mission revision (a replace may reach it after
  // the first states flown with it: then it waits, see OnboardNode).
  bool complete(int step) const;
  // Whether the places of mission revision `revision` are known.
  bool has_revision(std::uint32_t revision) const { return places_of(revision) != nullptr; }

  // The action for `step`: the actor's, passed through the collision shield when the
  // mission enables it, when every state of that step is there and finite, else the
  // failsafe action. The observation uses the places of the revision the
  // step's states carry, never newer or older ones. Never allocates; never throws.
  link::ActionMsg act(int step);

  std::uint32_t failsafe_count() const { return failsafe_count_; }
  // Actions the shield changed in this mission.
  std::uint32_t shield_interventions() const { return shield_.interventions(); }
  // The observation of the last act() that reached the actor (for tests and tools).
  const std::vector<float>& last_observation() const { return obs_; }
  double last_inference_us() const { return last_inference_us_; }

 private:
  int uav_id_;
  policy::Actor actor_;
  std::unique_ptr<policy::ActorRunner> runner_;
  std::string checksum_;
  world::Observation trained_observation_;  // a shared actor's (policy::shared_observation)

  bool has_mission_ = false;
  link::MissionInfo mission_;
  world::MissionParams params_;
  // The newest sample taken: its step (-1 = none), revision, and every agent's state.
  int step_ = -1;
  std::uint32_t revision_ = 0;
  bool all_present_ = false;    // every agent's entry exactly once
  int own_step_ = -1;           // newest step whose sample had this UAV's entry
  std::vector<world::Vec2> p_;  // m
  std::vector<world::Vec2> v_;  // m/s
  std::vector<char> seen_;      // scratch for on_states: entry of agent i seen
  std::vector<float> obs_;
  // Places of the last few mission revisions: a replace can arrive while the states of
  // the step before it (flown with the old places) are still being answered.
  struct Places {
    std::uint32_t revision = 0;
    bool known = false;
    std::vector<world::Vec2> fixed;  // m
    world::Groups groups;            // roundup in groups: who chases which target
  };
  static constexpr std::size_t kRevisions = 4;
  const Places* places_of(std::uint32_t revision) const;
  std::array<Places, kRevisions> places_;
  std::uint32_t failsafe_count_ = 0;
  double last_inference_us_ = 0.0;
  shield::Shield shield_;  // configured in accept(); its buffers are sized there
};

}  // namespace swarm::onboard
