// Several targets: strikes in the world, and the groups-of-three assignment
// (swarm/world/groups.hpp) that swarm-trainer eval and the ground station share.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "swarm/world/config.hpp"
#include "swarm/world/episode.hpp"
#include "swarm/world/groups.hpp"
#include "swarm/world/rng.hpp"
#include "swarm/world/world.hpp"

namespace sw = swarm::world;

namespace {

sw::MissionParams roundup(int targets, bool strike, int group_size) {
  sw::MissionParams p = sw::default_params(sw::Mission::kRoundup);
  p.num_targets = targets;
  p.num_uavs = 3 * targets;
  p.strike = strike;
  p.group_size = group_size;
  p.episode_length = 100;
  sw::validate(p);
  return p;
}

// Every map giving each target exactly 3 pursuers, by brute force over all k^n maps.
double brute_force_best(const sw::MissionParams& p, const sw::State& s) {
  const int n = p.num_uavs, k = p.num_targets;
  int maps = 1;
  for (int i = 0; i < n; ++i) maps *= k;
  double best = std::numeric_limits<double>::infinity();
  for (int code = 0; code < maps; ++code) {
    std::vector<int> count(k, 0);
    double total = 0.0;
    int c = code;
    for (int i = 0; i < n; ++i, c /= k) {
      ++count[c % k];
      total += sw::norm(s.p[i] - s.p[n + c % k]);
    }
    if (std::all_of(count.begin(), count.end(), [](int x) { return x == 3; })) best = std::min(best, total);
  }
  return best;
}

double total_of(const sw::MissionParams& p, const sw::State& s, const sw::Groups& g) {
  double t = 0.0;
  for (int i = 0; i < p.num_uavs; ++i) t += sw::norm(s.p[i] - s.p[sw::target_of_pursuer(g, i)]);
  return t;
}

sw::Vec2 random_u(sw::Rng& rng) { return {rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)}; }

}  // namespace

TEST(Groups, KnownOptimumByConstruction) {
  const sw::MissionParams p = roundup(2, false, 3);
  sw::Rng rng(1);
  sw::State s = sw::reset(p, rng);
  s.p[6] = {-1.0, 0.0};  // target 0
  s.p[7] = {1.0, 0.0};   // target 1
  // Even pursuers beside target 1, odd ones beside target 0.
  for (int i = 0; i < 6; ++i) s.p[i] = {(i % 2 == 0 ? 0.9 : -0.9), 0.05 * i};
  const sw::Groups g = sw::assign_groups(p, s);
  EXPECT_EQ(g.group_of, (std::vector<int>{1, 0, 1, 0, 1, 0}));
  EXPECT_EQ(g.slot_of, (std::vector<int>{0, 0, 1, 1, 2, 2}));
  EXPECT_EQ(g.target_of, (std::vector<int>{6, 7}));
  EXPECT_EQ(g.members, (std::vector<int>{1, 3, 5, 0, 2, 4}));
}

TEST(Groups, MatchesBruteForceOnRandomStates) {
  for (int k = 1; k <= 3; ++k) {
    const sw::MissionParams p = roundup(k, false, 3);
    for (std::uint64_t e = 0; e < 40; ++e) {
      sw::Rng rng(sw::episode_seed(7, e));
      const sw::State s = sw::reset(p, rng);
      const sw::Groups g = sw::assign_groups(p, s);
      EXPECT_DOUBLE_EQ(total_of(p, s, g), brute_force_best(p, s)) << "k=" << k << " episode " << e;
      for (int grp = 0; grp < k; ++grp) {
        EXPECT_EQ(std::count(g.group_of.begin(), g.group_of.end(), grp), 3);
      }
    }
  }
}

TEST(Groups, TiesGoToTheFirstMapInIndexOrder) {
  // Every pursuer on the y axis, the targets mirrored on the x axis: every map has the
  // same total, so pursuers 0..2 take target 0 (the first map in lexicographic order).
  const sw::MissionParams p = roundup(2, false, 3);
  sw::Rng rng(3);
  sw::State s = sw::reset(p, rng);
  s.p[6] = {-0.5, 0.0};
  s.p[7] = {0.5, 0.0};
  for (int i = 0; i < 6; ++i) s.p[i] = {0.0, 0.1 * (i - 3)};
  const sw::Groups g = sw::assign_groups(p, s);
  EXPECT_EQ(g.group_of, (std::vector<int>{0, 0, 0, 1, 1, 1}));
  const sw::Groups again = sw::assign_groups(p, s);
  EXPECT_EQ(again.group_of, g.group_of);
}

TEST(Groups, OneGroupObservesAsTheWholeWorld) {
  // k = 1: the group observation is bit for bit the MPE observation (the layout the
  // 3-pursuer actor was trained on).
  const sw::MissionParams p = roundup(1, false, 3);
  sw::MissionParams flat = p;
  flat.group_size = 0;
  for (std::uint64_t e = 0; e < 20; ++e) {
    sw::Rng rng(sw::episode_seed(2, e));
    sw::State s = sw::reset(p, rng);
    for (int t = 0; t < 5; ++t) {
      std::vector<sw::Vec2> u(4);
      for (auto& x : u) x = random_u(rng);
      sw::step(p, s, u.data());
    }
    const sw::Groups g = sw::assign_groups(p, s);
    const sw::AgentsView view{s.p.data(), s.v.data(), s.fixed.data()};
    for (int i = 0; i < 4; ++i) {
      ASSERT_EQ(sw::group_obs_dim(p, i), sw::obs_dim(flat, i));
      std::vector<float> a(sw::obs_dim(flat, i)), b(a.size());
      sw::observe(flat, i, view, a.data());
      if (i < 3) {
        sw::observe_group(p, g, i, view, b.data());
      } else {
        sw::observe_target_group(p, g, i, view, b.data());
      }
      EXPECT_EQ(a, b) << "agent " << i;
    }
  }
}

TEST(Groups, GroupObservationIsTheThreePursuerLayout) {
  const sw::MissionParams p = roundup(2, true, 3);
  sw::Rng rng(11);
  const sw::State s = sw::reset(p, rng);
  const sw::Groups g = sw::assign_groups(p, s);
  EXPECT_EQ(sw::group_obs_dim(p, 0), 16);  // v2 p2 obstacles4 others6 v_target2
  EXPECT_EQ(sw::group_obs_dim(p, 6), 14);
  const int a = g.members[3 + 1];  // group 1, slot 1
  std::vector<float> obs(16);
  sw::observe_group(p, g, a, sw::AgentsView{s.p.data(), s.v.data(), s.fixed.data()}, obs.data());
  const int mate0 = g.members[3], mate2 = g.members[5], t = g.target_of[1];
  EXPECT_EQ(obs[2], static_cast<float>(s.p[a].x));
  EXPECT_EQ(obs[8], static_cast<float>(s.p[mate0].x - s.p[a].x));
  EXPECT_EQ(obs[10], static_cast<float>(s.p[mate2].x - s.p[a].x));
  EXPECT_EQ(obs[12], static_cast<float>(s.p[t].x - s.p[a].x));
  EXPECT_EQ(obs[14], static_cast<float>(s.v[t].x));
}

TEST(Groups, ReassignmentAfterAStrike) {
  const sw::MissionParams p = roundup(3, true, 3);
  sw::Rng rng(5);
  sw::State s = sw::reset(p, rng);
  s.p[9] = {-1.0, 0.0};
  s.p[10] = {0.0, 1.0};
  s.p[11] = {1.0, 0.0};
  for (int i = 0; i < 9; ++i) s.p[i] = {-1.0 + (i / 3) * 1.0, (i / 3 == 1 ? 0.9 : 0.0) + 0.01 * i};
  sw::Groups g = sw::assign_groups(p, s);
  ASSERT_EQ(g.target_of, (std::vector<int>{9, 10, 11}));
  EXPECT_FALSE(sw::reassign_struck(p, s, g));
  // Target 9 struck: group 0 (near x = -1) goes to the nearer of 10 and 11 for its members.
  s.t = 4;
  s.struck_at[0] = 4;
  EXPECT_TRUE(sw::reassign_struck(p, s, g));
  EXPECT_EQ(g.target_of, (std::vector<int>{10, 10, 11}));
  EXPECT_EQ(g.revision, 1);
  EXPECT_EQ(g.group_of, (std::vector<int>{0, 0, 0, 1, 1, 1, 2, 2, 2}));  // groups stay
  EXPECT_FALSE(sw::reassign_struck(p, s, g));
  EXPECT_EQ(sw::group_chasing(g, 10), 0);
  // Then 10 struck too: both its groups go to 11; then none is left and nothing moves.
  s.struck_at[1] = 6;
  s.t = 6;
  EXPECT_TRUE(sw::reassign_struck(p, s, g));
  EXPECT_EQ(g.target_of, (std::vector<int>{11, 11, 11}));
  s.struck_at[2] = 7;
  EXPECT_FALSE(sw::reassign_struck(p, s, g));
  EXPECT_EQ(g.target_of, (std::vector<int>{11, 11, 11}));
}

TEST(Groups, MapFromTheWireIsChecked) {
  const sw::MissionParams p = roundup(2, false, 3);
  EXPECT_THROW(sw::groups_from_map(p, {0, 0, 0, 0, 1, 1}), std::invalid_argument);
  EXPECT_THROW(sw::groups_from_map(p, {0, 0, 0, 1, 1}), std::invalid_argument);
  EXPECT_THROW(sw::groups_from_map(p, {0, 0, 0, 1, 1, 2}), std::invalid_argument);
  EXPECT_EQ(sw::groups_from_map(p, {1, 0, 1, 0, 1, 0}).members, (std::vector<int>{1, 3, 5, 0, 2, 4}));
}

TEST(Strike, OffLeavesTheWorldAsMpe) {
  // Same actions, strike and groups off versus group_size 3 with strike off: identical
  // bits (groups are not physics); and k = 1 with strike flies identically up to the strike.
  const sw::MissionParams mpe = roundup(1, false, 0);
  const sw::MissionParams grouped = roundup(1, false, 3);
  const sw::MissionParams strike = roundup(1, true, 3);
  int strikes_seen = 0;
  for (std::uint64_t e = 0; e < 30; ++e) {
    sw::Rng r0(sw::episode_seed(9, e)), r1(sw::episode_seed(9, e)), r2(sw::episode_seed(9, e));
    sw::State a = sw::reset(mpe, r0), b = sw::reset(grouped, r1), c = sw::reset(strike, r2);
    sw::Rng ur(e);
    bool struck = false;
    sw::Vec2 frozen{};
    for (int t = 1; t <= 100; ++t) {
      std::vector<sw::Vec2> u(4);
      for (auto& x : u) x = random_u(ur);
      u[0] = {5.0 * (a.p[3].x - a.p[0].x), 5.0 * (a.p[3].y - a.p[0].y)};  // chase (clamped by step)
      sw::step(mpe, a, u.data());
      sw::step(grouped, b, u.data());
      sw::step(strike, c, u.data());
      ASSERT_EQ(a.p, b.p);
      ASSERT_EQ(a.v, b.v);
      const sw::StepMetrics ma = sw::metrics(mpe, a), mc = sw::metrics(strike, c);
      if (!struck) {
        ASSERT_EQ(a.p, c.p) << "episode " << e << " step " << t;
        ASSERT_EQ(ma.captures, mc.captures);
        EXPECT_EQ(mc.strikes, ma.captures > 0 ? 1 : 0);
        EXPECT_EQ(ma.strikes, 0);
        if (mc.strikes > 0) {
          struck = true;
          ++strikes_seen;
          EXPECT_EQ(c.struck_at[0], t);
          EXPECT_EQ(c.v[3], (sw::Vec2{0.0, 0.0}));
          frozen = c.p[3];
        }
      } else {
        EXPECT_EQ(c.p[3], frozen);  // out of the world: it stays where it was struck
        EXPECT_EQ(mc.captures, 0);  // a struck target counts no more
        EXPECT_EQ(mc.strikes, 0);
        double r[4];
        sw::rewards(strike, c, r);
        EXPECT_EQ(r[3], 0.0);
      }
    }
  }
  EXPECT_GT(strikes_seen, 0);
}

TEST(Strike, StruckTargetStaysAndEpisodeCountsAllStruck) {
  const sw::MissionParams p = roundup(2, true, 3);
  sw::Rng rng(21);
  sw::State s = sw::reset(p, rng);
  // Pursuer 0 on target 0 (agent 6): struck in the first step.
  s.p[0] = s.p[6];
  std::vector<sw::Vec2> u(8, sw::Vec2{1.0, 1.0});
  sw::EpisodeMetrics m;
  m.start(8);
  std::vector<double> r(8);
  sw::step(p, s, u.data());
  sw::rewards(p, s, r.data());
  m.add(1, sw::metrics(p, s), r.data());
  EXPECT_EQ(s.struck_at[0], 1);
  EXPECT_EQ(sw::targets_struck(p, s), 1);
  const sw::Vec2 at = s.p[6];
  for (int t = 2; t <= 5; ++t) {
    sw::step(p, s, u.data());
    EXPECT_EQ(s.p[6], at);
    sw::rewards(p, s, r.data());
    m.add(t, sw::metrics(p, s), r.data());
  }
  EXPECT_EQ(m.targets_struck, 1);
  EXPECT_EQ(m.last_strike_step, 1);
  EXPECT_FALSE(sw::all_struck(p, m));
  EXPECT_FALSE(sw::episode_success(p, m));
  s.p[1] = s.p[7];
  sw::step(p, s, u.data());
  sw::rewards(p, s, r.data());
  m.add(6, sw::metrics(p, s), r.data());
  EXPECT_EQ(m.targets_struck, 2);
  EXPECT_EQ(m.last_strike_step, 6);
  EXPECT_TRUE(sw::all_struck(p, m));
  EXPECT_TRUE(sw::episode_success(p, m));
}

TEST(Strike, MissionFilesAndTheirRoundTrip) {
  const sw::MissionFile f = sw::load_mission_file(SWARM_SOURCE_DIR "/config/missions/roundup_2targets.yaml");
  EXPECT_EQ(f.params.num_uavs, 6);
  EXPECT_EQ(f.params.num_targets, 2);
  EXPECT_EQ(f.params.group_size, 3);
  EXPECT_TRUE(f.params.strike);
  EXPECT_EQ(f.params.episode_length, 100);
  const sw::MissionFile one = sw::load_mission_file(SWARM_SOURCE_DIR "/config/missions/roundup_1target.yaml");
  EXPECT_EQ(one.params.num_uavs, 3);
  EXPECT_EQ(one.params.episode_length, 100);
  const sw::MissionFile back = sw::parse_mission(YAML::Load(sw::mission_yaml(f.params, "round trip")), "text");
  EXPECT_EQ(back.params.group_size, 3);
  EXPECT_TRUE(back.params.strike);
  // The plain roundup writes neither key (older model files stay byte for byte).
  const std::string plain = sw::mission_yaml(sw::default_params(sw::Mission::kRoundup), "");
  EXPECT_EQ(plain.find("strike"), std::string::npos);
  EXPECT_EQ(plain.find("group_size"), std::string::npos);
  sw::MissionParams bad = f.params;
  bad.num_uavs = 5;
  EXPECT_THROW(sw::validate(bad), std::invalid_argument);
}
