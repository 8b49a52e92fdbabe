// Navigate and reconnaissance in groups of three (swarm/world/groups.hpp): the assignment
// that swarm-trainer eval and the ground station share, and the group observation, which
// must be exactly what a 3-UAV navigate world shows.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "swarm/world/config.hpp"
#include "swarm/world/episode.hpp"
#include "swarm/world/groups.hpp"
#include "swarm/world/rng.hpp"
#include "swarm/world/world.hpp"

namespace sw = swarm::world;

namespace {

sw::MissionParams navigate(int uavs, int group_size) {
  sw::MissionParams p = sw::default_params(sw::Mission::kNavigate);
  p.num_uavs = uavs;
  p.num_landmarks = uavs;
  p.group_size = group_size;
  sw::validate(p);
  return p;
}

double matching_total(const sw::State& s, const std::vector<int>& landmark_of) {
  double t = 0.0;
  for (std::size_t i = 0; i < landmark_of.size(); ++i) t += sw::norm(s.p[i] - s.fixed[landmark_of[i]]);
  return t;
}

// The least total over every permutation, in the same summation order as a matching's total.
double brute_force_matching(const sw::State& s, int n) {
  std::vector<int> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  do best = std::min(best, matching_total(s, perm));
  while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

double within_groups(const sw::State& s, const sw::Groups& g) {
  double t = 0.0;
  const int k = static_cast<int>(g.landmarks.size()) / g.size;
  for (int grp = 0; grp < k; ++grp) {
    for (int a = 0; a < g.size; ++a) {
      for (int b = a + 1; b < g.size; ++b) {
        t += sw::norm(s.fixed[g.landmarks[grp * g.size + a]] - s.fixed[g.landmarks[grp * g.size + b]]);
      }
    }
  }
  return t;
}

// The least within-group sum over every labelling of the landmarks with groups of 3.
double brute_force_partition(const sw::State& s, int n) {
  const int k = n / 3;
  int codes = 1;
  for (int i = 0; i < n; ++i) codes *= k;
  double best = std::numeric_limits<double>::infinity();
  for (int code = 0; code < codes; ++code) {
    std::vector<int> group(n), count(k, 0);
    for (int i = 0, c = code; i < n; ++i, c /= k) ++count[group[i] = c % k];
    if (!std::all_of(count.begin(), count.end(), [](int x) { return x == 3; })) continue;
    double t = 0.0;
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b)
        if (group[a] == group[b]) t += sw::norm(s.fixed[a] - s.fixed[b]);
    best = std::min(best, t);
  }
  return best;
}

sw::Vec2 random_u(sw::Rng& rng) { return {rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)}; }

}  // namespace

TEST(NavigateGroups, MatchingAndPartitionAreOptimal) {
  for (int n : {3, 6, 9}) {
    const sw::MissionParams p = navigate(n, 3);
    for (std::uint64_t e = 0; e < (n == 9 ? 6u : 30u); ++e) {
      sw::Rng rng(sw::episode_seed(4, e));
      const sw::State s = sw::reset(p, rng);
      const sw::Groups g = sw::assign_groups(p, s);
      EXPECT_NEAR(matching_total(s, g.landmark_of), brute_force_matching(s, n), 1e-12) << "n=" << n << " e=" << e;
      EXPECT_NEAR(within_groups(s, g), brute_force_partition(s, n), 1e-12) << "n=" << n << " e=" << e;
      for (int i = 0; i < n; ++i) {
        // Each UAV is in the group of its matched landmark, at a slot by agent index.
        const int grp = g.group_of[i];
        const auto first = g.landmarks.begin() + grp * 3;
        EXPECT_NE(std::find(first, first + 3, g.landmark_of[i]), first + 3);
        EXPECT_EQ(g.members[grp * 3 + g.slot_of[i]], i);
      }
      for (int grp = 0; grp < n / 3; ++grp) {
        EXPECT_TRUE(std::is_sorted(g.members.begin() + grp * 3, g.members.begin() + grp * 3 + 3));
        EXPECT_TRUE(std::is_sorted(g.landmarks.begin() + grp * 3, g.landmarks.begin() + grp * 3 + 3));
      }
      EXPECT_TRUE(g.target_of.empty());
    }
  }
}

TEST(NavigateGroups, KnownAssignmentByConstruction) {
  const sw::MissionParams p = navigate(6, 3);
  sw::Rng rng(1);
  sw::State s = sw::reset(p, rng);
  // Landmarks 0, 2, 4 on the right, 1, 3, 5 on the left; UAV i just below landmark 5 - i.
  s.fixed = {{0.8, 0.0}, {-0.8, 0.0}, {0.8, 0.5}, {-0.8, 0.5}, {0.8, -0.5}, {-0.8, -0.5}};
  for (int i = 0; i < 6; ++i) s.p[i] = s.fixed[5 - i] + sw::Vec2{0.0, -0.05};
  const sw::Groups g = sw::assign_groups(p, s);
  EXPECT_EQ(g.landmark_of, (std::vector<int>{5, 4, 3, 2, 1, 0}));
  EXPECT_EQ(g.landmarks, (std::vector<int>{0, 2, 4, 1, 3, 5}));  // group 0 holds landmark 0
  EXPECT_EQ(g.group_of, (std::vector<int>{1, 0, 1, 0, 1, 0}));
  EXPECT_EQ(g.members, (std::vector<int>{1, 3, 5, 0, 2, 4}));
  EXPECT_EQ(g.slot_of, (std::vector<int>{0, 0, 1, 1, 2, 2}));
  EXPECT_EQ(sw::num_groups(p), 2);
}

TEST(NavigateGroups, TiesAreDeterministic) {
  // Every UAV at the origin, every landmark exactly 5 m away: every matching has the same
  // total, so UAV i takes landmark i (each UAV the lowest free one), and again the same.
  const sw::MissionParams p = navigate(6, 3);
  sw::Rng rng(2);
  sw::State s = sw::reset(p, rng);
  s.fixed = {{5, 0}, {0, 5}, {-5, 0}, {0, -5}, {3, 4}, {-3, -4}};
  for (auto& q : s.p) q = {0.0, 0.0};
  const sw::Groups g = sw::assign_groups(p, s);
  EXPECT_EQ(g.landmark_of, (std::vector<int>{0, 1, 2, 3, 4, 5}));
  const sw::Groups again = sw::assign_groups(p, s);
  EXPECT_EQ(again.landmarks, g.landmarks);
  EXPECT_EQ(again.group_of, g.group_of);
  EXPECT_EQ(g.landmarks[0], 0);  // group 0 holds the lowest landmark
}

TEST(NavigateGroups, OneGroupObservesAsTheWholeWorld) {
  const sw::MissionParams p = navigate(3, 3);
  sw::MissionParams flat = p;
  flat.group_size = 0;
  for (std::uint64_t e = 0; e < 20; ++e) {
    sw::Rng rng(sw::episode_seed(5, e));
    sw::State s = sw::reset(p, rng);
    for (int t = 0; t < 4; ++t) {
      std::vector<sw::Vec2> u(3);
      for (auto& x : u) x = random_u(rng);
      sw::step(p, s, u.data());
    }
    const sw::Groups g = sw::assign_groups(p, s);
    const sw::AgentsView view{s.p.data(), s.v.data(), s.fixed.data()};
    for (int i = 0; i < 3; ++i) {
      ASSERT_EQ(sw::group_obs_dim(p, i), sw::obs_dim(flat, i));
      std::vector<float> a(sw::obs_dim(flat, i)), b(a.size());
      sw::observe(flat, i, view, a.data());
      sw::observe_group(p, g, i, view, b.data());
      EXPECT_EQ(a, b) << "uav " << i;
    }
  }
}

TEST(NavigateGroups, GroupObservationIsAThreeUavWorlds) {
  // Six and nine UAVs: each UAV sees bit for bit what UAV `slot` of a 3-UAV navigate world
  // sees, built from its group's UAVs (slot order) and landmarks (index order).
  const sw::MissionParams three = navigate(3, 0);
  for (int n : {6, 9}) {
    const sw::MissionParams p = navigate(n, 3);
    for (std::uint64_t e = 0; e < 10; ++e) {
      sw::Rng rng(sw::episode_seed(6, e));
      sw::State s = sw::reset(p, rng);
      const sw::Groups g = sw::assign_groups(p, s);
      std::vector<sw::Vec2> u(n);
      for (auto& x : u) x = random_u(rng);
      sw::step(p, s, u.data());
      const sw::AgentsView view{s.p.data(), s.v.data(), s.fixed.data()};
      ASSERT_EQ(sw::group_obs_dim(p, 0), 18);  // v2 p2 landmarks6 others4 comm4
      for (int i = 0; i < n; ++i) {
        const int grp = g.group_of[i];
        sw::State w;
        for (int m = 0; m < 3; ++m) {
          w.p.push_back(s.p[g.members[grp * 3 + m]]);
          w.v.push_back(s.v[g.members[grp * 3 + m]]);
          w.fixed.push_back(s.fixed[g.landmarks[grp * 3 + m]]);
        }
        std::vector<float> a(18), b(18);
        sw::observe(three, g.slot_of[i], sw::AgentsView{w.p.data(), w.v.data(), w.fixed.data()}, a.data());
        sw::observe_group(p, g, i, view, b.data());
        EXPECT_EQ(a, b) << "n=" << n << " uav " << i;
        // Own position, then a landmark of its group relative to it.
        EXPECT_EQ(b[2], static_cast<float>(s.p[i].x));
        EXPECT_EQ(b[4], static_cast<float>(s.fixed[g.landmarks[grp * 3]].x - s.p[i].x));
      }
    }
  }
}

TEST(NavigateGroups, NewLandmarksKeepTheMembers) {
  const sw::MissionParams p = navigate(6, 3);
  sw::Rng rng(8);
  sw::State s = sw::reset(p, rng);
  sw::Groups g = sw::assign_groups(p, s);
  const std::vector<int> members = g.members, slots = g.slot_of;
  EXPECT_FALSE(sw::relandmark_groups(p, s, g));  // the same landmarks: the same matching
  EXPECT_EQ(g.revision, 0);
  // Reverse the landmarks: every UAV's matched landmark is now at index 5 - l.
  std::reverse(s.fixed.begin(), s.fixed.end());
  const std::vector<int> before = g.landmark_of;
  EXPECT_TRUE(sw::relandmark_groups(p, s, g));
  EXPECT_EQ(g.revision, 1);
  EXPECT_EQ(g.members, members);
  EXPECT_EQ(g.slot_of, slots);
  EXPECT_EQ(g.landmark_of, sw::match_landmarks(p, s));
  for (int i = 0; i < 6; ++i) EXPECT_EQ(g.landmark_of[i], 5 - before[i]);
  for (int grp = 0; grp < 2; ++grp) {
    for (int m = 0; m < 3; ++m) {
      const int l = g.landmarks[grp * 3 + m];
      EXPECT_EQ(g.group_of[std::find(g.landmark_of.begin(), g.landmark_of.end(), l) - g.landmark_of.begin()], grp);
    }
  }
}

TEST(NavigateGroups, MapFromTheWireIsChecked) {
  const sw::MissionParams p = navigate(6, 3);
  EXPECT_THROW(sw::navigate_groups_from_map(p, {0, 0, 0, 0, 1, 1}, {0, 1, 2, 3, 4, 5}), std::invalid_argument);
  EXPECT_THROW(sw::navigate_groups_from_map(p, {0, 0, 0, 1, 1, 1}, {0, 1, 2, 3, 4, 4}), std::invalid_argument);
  EXPECT_THROW(sw::navigate_groups_from_map(p, {0, 0, 0, 1, 1, 2}, {0, 1, 2, 3, 4, 5}), std::invalid_argument);
  EXPECT_THROW(sw::navigate_groups_from_map(p, {0, 0, 0, 1, 1, 1}, {0, 1, 2, 3, 4, 6}), std::invalid_argument);
  EXPECT_THROW(sw::navigate_groups_from_map(p, {0, 0, 0, 1, 1}, {0, 1, 2, 3, 4}), std::invalid_argument);
  const sw::Groups g = sw::navigate_groups_from_map(p, {1, 0, 1, 0, 1, 0}, {5, 4, 3, 2, 1, 0});
  EXPECT_EQ(g.members, (std::vector<int>{1, 3, 5, 0, 2, 4}));
  EXPECT_EQ(g.landmarks, (std::vector<int>{0, 2, 4, 1, 3, 5}));
}

TEST(NavigateGroups, MissionFileAndLimits) {
  const sw::MissionFile f =
      sw::load_mission_file(SWARM_SOURCE_DIR "/config/missions/reconnaissance6_groups.yaml");
  EXPECT_EQ(f.params.num_uavs, 6);
  EXPECT_EQ(f.params.num_landmarks, 6);
  EXPECT_EQ(f.params.group_size, 3);
  const sw::MissionFile back = sw::parse_mission(YAML::Load(sw::mission_yaml(f.params, "round trip")), "text");
  EXPECT_EQ(back.params.group_size, 3);
  EXPECT_EQ(sw::mission_yaml(sw::default_params(sw::Mission::kNavigate), "").find("group_size"), std::string::npos);
  auto parse = [](const char* world) {
    return sw::parse_mission(YAML::Load(std::string("mission: navigate\nworld: ") + world), "test.yaml");
  };
  EXPECT_EQ(parse("{uavs: 9, group_size: 3}").params.group_size, 3);
  EXPECT_THROW(parse("{uavs: 5, group_size: 3}"), sw::ConfigError);
  EXPECT_THROW(parse("{uavs: 6, landmarks: 3, group_size: 3}"), sw::ConfigError);
  EXPECT_THROW(parse("{uavs: 15, group_size: 3}"), sw::ConfigError);
  try {
    parse("{uavs: 4, group_size: 3}");
    FAIL() << "4 UAVs in groups of 3 accepted";
  } catch (const sw::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("group_size"), std::string::npos) << e.what();
  }
  sw::MissionParams bad = f.params;
  bad.num_landmarks = 5;
  EXPECT_THROW(sw::validate(bad), std::invalid_argument);
}
