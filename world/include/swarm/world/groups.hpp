// Roundup with several targets: the pursuers fly in groups of MissionParams::group_size
// (three: "three UAVs round up a target"), one target per group, each pursuer observing only
// its own group, so the trained 3-pursuer actor flies any number of targets. The one copy
// of the assignment, shared by `swarm-trainer eval` and the ground station (no DDS here),
// so an offline evaluation and a lockstep mission assign alike, bit for bit.
//
// Initial assignment (assign_groups): the pursuer -> target map that gives every target
// exactly group_size pursuers with the least total distance (sum over pursuers of
// |p_pursuer - p_target| at the reset state). Exact: every such map is enumerated
// (k <= kMaxGroupTargets targets: 20 maps for 6 pursuers and 2 targets, 1,680 for 9 and
// 3), pursuers in index order choosing targets in index order, with branch-and-bound; a
// map replaces the best only when strictly shorter, so of equal totals the first in that
// lexicographic order wins (ties are deterministic). Group g chases target g at first.
//
// Reassignment (reassign_struck), at a step boundary: a group whose target has been
// struck takes the remaining target with the least total distance from its members (the
// lowest target index on a tie); the groups themselves never change, so each pursuer keeps
// its slot (and its actor). With no target left a group keeps its struck one.
//
// Navigate and reconnaissance in groups (group_size g > 0, N = g x k UAVs and N landmarks):
// each group gets g UAVs and g landmarks, and each UAV observes only its group (the world of
// a g-UAV navigate mission), so the trained g-UAV navigate actors fly any k. Assignment
// (assign_groups, at the reset state, after a reconnaissance plan replaced the landmarks):
// 1. the UAV -> landmark matching with the least total distance (exact: a dynamic program
//    over the sets of landmarks taken, UAVs in index order; of equal totals the one whose
//    choices, UAV by UAV, take the lowest landmark index wins);
// 2. the landmarks partitioned into k groups of g with the least sum of within-group
//    pairwise distances (every partition enumerated: 10 for 6 landmarks, 280 for 9, 15,400
//    for 12; group g holds the lowest landmark not in an earlier group; a partition replaces
//    the best only when strictly smaller, so ties go to the first in that order);
// 3. each UAV joins the group of its matched landmark (slots by agent index, the group's
//    landmarks by landmark index).
// New landmarks (a replace, a reconnaissance re-plan; relandmark_groups): the groups keep
// their members (each UAV its slot and actor); the matching of step 1 is made again on the
// current positions (lost UAVs where they are parked), and each group's landmarks become
// those matched to its members.
#pragma once

#include <vector>

#include "swarm/world/world.hpp"

namespace swarm::world {

struct Groups {
  int size = 0;                    // pursuers per group (0: no groups)
  std::vector<int> group_of;       // per pursuer: its group
  std::vector<int> slot_of;        // per pursuer: its rank in its group (by agent index)
  std::vector<int> target_of;      // per group: the agent index of its target
  std::vector<int> members;        // group g's pursuers: members[g * size .. + size), ascending
  int revision = 0;                // +1 per reassignment that changed a target
  // Navigate in groups (target_of is empty there):
  std::vector<int> landmark_of;    // per UAV: its matched landmark
  std::vector<int> landmarks;      // group g's landmarks: landmarks[g * size .. + size), ascending
};

// A navigate mission in groups (group_size > 0); otherwise roundup's groups or none.
inline bool navigate_groups(const MissionParams& p) {
  return p.mission == Mission::kNavigate && p.group_size > 0;
}
int num_groups(const MissionParams& p);  // num_uavs / group_size (0 without groups)

// The least-total-distance assignment above (p.group_size > 0: roundup or navigate).
Groups assign_groups(const MissionParams& p, const State& s);
// Navigate: the least-total-distance UAV -> landmark matching (step 1 above), per UAV.
std::vector<int> match_landmarks(const MissionParams& p, const State& s);
// Navigate: groups from each UAV's group and matched landmark (e.g. as received). Throws
// std::invalid_argument unless every group has group_size UAVs and every landmark is
// matched to exactly one UAV.
Groups navigate_groups_from_map(const MissionParams& p, const std::vector<int>& group_of,
                                const std::vector<int>& landmark_of);
// Navigate: new landmarks in s.fixed; the members stay, the landmarks are matched again (as
// above). Returns true when a UAV's landmark changed (then revision is incremented).
bool relandmark_groups(const MissionParams& p, const State& s, Groups& g);
// From the pursuer -> target-index map (target j = agent num_uavs + j), e.g. as received.
// Throws std::invalid_argument when a target does not get exactly group_size pursuers.
Groups groups_from_map(const MissionParams& p, const std::vector<int>& target_index_of_pursuer);
// Moves the groups of struck targets (world::struck) to remaining ones, as above. Returns
// true when a group's target changed (then revision is incremented).
bool reassign_struck(const MissionParams& p, const State& s, Groups& g);
// The target agent of pursuer `agent`.
inline int target_of_pursuer(const Groups& g, int agent) { return g.target_of[g.group_of[agent]]; }
// The first group (lowest index) chasing target `target` (agent index), -1 when none.
int group_chasing(const Groups& g, int target);

// The world of one group: group_size pursuers and one target, the rest as p (strike, group_size
// off); navigate: group_size UAVs and group_size landmarks.
MissionParams group_params(const MissionParams& p);
// The observation of pursuer `agent` in its group's world (obs_dim(group_params(p), slot)
// floats): exactly what agent `slot` of a group_size-pursuer, one-target world sees when its
// pursuers are the group's (in slot order) and its target the group's. Navigate: what UAV
// `slot` of a group_size-UAV navigate world sees when its UAVs are the group's (slot order)
// and its landmarks the group's (in landmark index order).
void observe_group(const MissionParams& p, const Groups& g, int agent, const AgentsView& view, float* out);
// The observation of target `target` in the world of the first group chasing it
// (obs_dim(group_params(p), group_size) floats); a target nobody chases sees group 0.
void observe_target_group(const MissionParams& p, const Groups& g, int target, const AgentsView& view,
                          float* out);
int group_obs_dim(const MissionParams& p, int agent);

}  // namespace swarm::world
