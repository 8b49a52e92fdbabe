// The shield's `crowd` option (docs/shield.md) on six UAVs in the 2 m square of
// reconnaissance6.yaml: a pair overlapping at reset is kicked apart twice (the first step
// cannot move it, so the second sees the same overlap) and runs into a third UAV, which
// `contacts` alone (the kick of the first step only) does not keep clear of.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "alloc_counter.hpp"
#include "swarm/shield/floor.hpp"
#include "swarm/shield/shield.hpp"
#include "swarm/world/episode.hpp"

namespace sh = swarm::shield;
namespace sw = swarm::world;

namespace {

sw::MissionParams navigate6() {
  sw::MissionParams p = sw::default_params(sw::Mission::kNavigate);
  p.num_uavs = 6;
  p.num_landmarks = 6;
  return p;
}

// reconnaissance6.yaml's planned points (docs/results/recon/recon6_oracle.txt).
const std::vector<sw::Vec2> kPoints{{-0.717, 0.239}, {0.089, -0.090}, {0.645, 0.554},
                                    {0.622, -0.587}, {-0.170, 0.726}, {-0.562, -0.608}};

sh::Params shield_of(bool crowd) {
  sh::Params sp;
  sp.enabled = true;
  sp.margin = 0.15;  // reconnaissance6.yaml's
  sp.horizon = 6;
  sp.contacts = true;
  sp.crowd = crowd;
  return sp;
}

// UAV i flies to point i (proportional-derivative, clamped to the action box) for 30
// steps through the shield; returns the overlapping pairs summed over steps 2..30 (step 1
// cannot part a spawn pair: positions advance with the old, zero velocity).
int overlaps_after_first_step(const std::vector<sw::Vec2>& start, bool crowd, double* min_gap) {
  const sw::MissionParams p = navigate6();
  sw::State s;
  s.p = start;
  s.v.assign(start.size(), {});
  s.fixed = kPoints;
  s.force.assign(start.size(), {});
  sh::TeamShield shield(p, shield_of(crowd));
  std::vector<sw::Vec2> u(start.size());
  int overlaps = 0;
  *min_gap = 1e9;
  for (int t = 1; t <= 30; ++t) {
    for (std::size_t i = 0; i < u.size(); ++i) {
      const sw::Vec2 e = kPoints[i] - s.p[i];
      u[i] = {std::clamp(2.0 * e.x - 0.4 * s.v[i].x, -1.0, 1.0),
              std::clamp(2.0 * e.y - 0.4 * s.v[i].y, -1.0, 1.0)};
    }
    shield.apply(s, u.data());
    sw::step(p, s, u.data());
    if (t == 1) continue;
    for (std::size_t a = 0; a < u.size(); ++a) {
      for (std::size_t b = a + 1; b < u.size(); ++b) {
        const double gap = sw::norm(s.p[a] - s.p[b]) - 2.0 * p.uav.size;
        *min_gap = std::min(*min_gap, gap);
        overlaps += gap < 0.0 ? 1 : 0;
      }
    }
  }
  return overlaps;
}

// Reset states of a 6-UAV navigate world (world::reset, seed 7, episodes 23 and 12) with
// one pair overlapping (UAVs 1 and 2 at 0.11 m; 4 and 5 at 0.12 m), each pair parted
// after one step when alone (world::spawn_floor: 1 step).
const std::vector<sw::Vec2> kCascade{
    {0.38150983069462896, 0.064182675680551471},  {-0.19029785222530027, -0.60337232305475808},
    {-0.1818913539720064, -0.71490105128286574},  {-0.73220440795196762, -0.38737592454412639},
    {-0.27194415333949284, 0.33993226850755454},  {-0.19314758486318939, -0.038738916035988558}};
const std::vector<sw::Vec2> kCascade2{
    {-0.54522253847390401, -0.18578254979632036}, {-0.17656234720497377, -0.14035422352243665},
    {-0.80805765357020021, -0.82751205204923362}, {0.28904419689517136, 0.73256678806739428},
    {0.19176876198270687, -0.4500648416565971},   {0.068398767940116123, -0.38508605850217958}};

void expect_crowd_keeps_apart(const std::vector<sw::Vec2>& start) {
  sw::State s;
  s.p = start;
  s.v.assign(start.size(), {});
  s.fixed = kPoints;
  const sw::SpawnFloor floor = sw::spawn_floor(navigate6(), s);
  ASSERT_EQ(floor.uav_pairs, 1);
  ASSERT_EQ(floor.uav_steps, 1);  // so every overlap after step 1 is beyond the floor
  double gap_contacts = 0.0, gap_crowd = 0.0;
  EXPECT_GT(overlaps_after_first_step(start, false, &gap_contacts), 0)
      << "the case no longer needs crowd (min gap " << gap_contacts << " m)";
  EXPECT_EQ(overlaps_after_first_step(start, true, &gap_crowd), 0) << "min gap " << gap_crowd << " m";
}

}  // namespace

TEST(ShieldCrowd, SpawnPairKickedIntoAThirdUavIsKeptApart) { expect_crowd_keeps_apart(kCascade); }

TEST(ShieldCrowd, SecondSpawnCascadeIsKeptApart) { expect_crowd_keeps_apart(kCascade2); }

TEST(ShieldCrowd, DeterministicAndAllocationFree) {
  const sw::MissionParams p = navigate6();
  sw::State s;
  s.p = kCascade;
  s.v.assign(6, {0.3, -0.2});
  s.fixed = kPoints;
  const sw::AgentsView view{s.p.data(), s.v.data(), s.fixed.data()};
  sh::Shield a(p, 1, shield_of(true)), b(p, 1, shield_of(true));
  const sw::Vec2 first = a.filter(0, view, {0.0, 1.0});
  EXPECT_TRUE(a.last_changed());  // UAV 1 overlaps UAV 2: nothing is safe
  swarm::test::start_counting_allocations();
  for (int step = 1; step < 100; ++step) {
    s.p[2].y += 0.001;  // a moving neighbour: the joint prediction and the escape search run
    a.filter(step, view, {0.0, 1.0});
  }
  const std::size_t allocations = swarm::test::stop_counting_allocations();
  EXPECT_EQ(allocations, 0u);
  s.p = kCascade;  // the same view again (same buffer: the copy keeps its storage)
  EXPECT_EQ(b.filter(0, view, {0.0, 1.0}), first);
}

TEST(ShieldCrowd, OffByDefaultAndImpliesContacts) {
  sh::Params sp;
  EXPECT_FALSE(sp.crowd);
  EXPECT_FALSE(sp.predicts_contacts());
  sp.crowd = true;
  EXPECT_TRUE(sp.predicts_contacts());
}

// shield::crowd_floor on a pair deep in contact with a third UAV just beyond it, in line:
// UAV 1 is kicked into UAV 2 at 2 m/s, faster than any pair of actions can part them in
// one step. world::spawn_floor (the pairs alone) counts 1 step; the crowd floor adds the
// overlap of 1 and 2 after step 2, and no actions of theirs in a grid over the action box
// avoid it (the others' actions cannot change their positions after step 2).
TEST(ShieldCrowd, CrowdFloorCountsAKickNoActionsAvoid) {
  sw::MissionParams p = sw::default_params(sw::Mission::kNavigate);
  p.num_uavs = 3;
  p.num_landmarks = 3;
  sw::State s;
  s.p = {{0.0, 0.0}, {0.1, 0.0}, {0.42, 0.02}};
  s.v.assign(3, {});
  s.fixed = s.p;
  s.force.assign(3, {});
  EXPECT_EQ(sw::spawn_floor(p, s).uav_steps, 1);
  const int floor = sh::crowd_floor(p, s);
  EXPECT_GE(floor, 2);
  int parted = 0;
  for (int i = -4; i <= 4; ++i) {
    for (int j = -4; j <= 4; ++j) {
      for (int k = -4; k <= 4; ++k) {
        for (int l = -4; l <= 4; ++l) {
          sw::State z = s;
          const std::vector<sw::Vec2> u{{0.0, 0.0}, {i / 4.0, j / 4.0}, {k / 4.0, l / 4.0}};
          sw::step(p, z, u.data());
          sw::step(p, z, u.data());
          parted += sw::norm(z.p[1] - z.p[2]) >= 2.0 * p.uav.size ? 1 : 0;
        }
      }
    }
  }
  EXPECT_EQ(parted, 0);
  // A pair alone: the crowd floor is the spawn floor.
  s.p = {{0.0, 0.0}, {0.2, 0.0}, {1.0, 1.0}};
  EXPECT_EQ(sh::crowd_floor(p, s), sw::spawn_floor(p, s).uav_steps);
  // With a speed cap the bound does not hold: the spawn floor alone.
  p.uav.max_speed = 1.0;
  s.p = {{0.0, 0.0}, {0.1, 0.0}, {0.42, 0.02}};
  EXPECT_EQ(sh::crowd_floor(p, s), sw::spawn_floor(p, s).uav_steps);
}
