// The scripted oracle: the Hungarian assignment is optimal, the PD controller settles
// without overshoot, and the policies do their missions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "swarm/trainer/oracle.hpp"
#include "swarm/world/world.hpp"

namespace swarm::trainer {
namespace {

using world::Vec2;

double brute_force_cost(const std::vector<double>& cost, int rows, int cols) {
  // Permute the larger side; the first min(rows, cols) entries pair with the smaller side.
  const bool by_row = rows <= cols;
  std::vector<int> perm(by_row ? cols : rows);
  std::iota(perm.begin(), perm.end(), 0);
  double best = 1e300;
  do {
    double total = 0.0;
    for (int k = 0; k < std::min(rows, cols); ++k) {
      total += by_row ? cost[k * cols + perm[k]] : cost[perm[k] * cols + k];
    }
    best = std::min(best, total);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

double assignment_cost(const std::vector<double>& cost, int rows, int cols,
                       const std::vector<int>& a) {
  EXPECT_EQ(static_cast<int>(a.size()), rows);
  std::vector<int> used(cols, 0);
  double total = 0.0;
  int assigned = 0;
  for (int r = 0; r < rows; ++r) {
    if (a[r] < 0) continue;
    EXPECT_LT(a[r], cols);
    EXPECT_EQ(used[a[r]]++, 0) << "column used twice";
    total += cost[r * cols + a[r]];
    ++assigned;
  }
  EXPECT_EQ(assigned, std::min(rows, cols));
  return total;
}

TEST(Oracle, HungarianMatchesBruteForce) {
  world::Rng rng(42);
  int cases = 0;
  for (int rows = 1; rows <= 6; ++rows) {
    for (int cols = 1; cols <= 6; ++cols) {
      for (int trial = 0; trial < 20; ++trial) {
        std::vector<double> cost(rows * cols);
        // Some trials with few distinct values, to exercise ties.
        for (double& c : cost) c = trial % 4 == 0 ? double(rng.below(3)) : rng.uniform(0, 3);
        const std::vector<int> a = min_cost_assignment(cost, rows, cols);
        EXPECT_NEAR(assignment_cost(cost, rows, cols, a), brute_force_cost(cost, rows, cols), 1e-9)
            << rows << "x" << cols << " trial " << trial;
        ++cases;
      }
    }
  }
  EXPECT_EQ(cases, 720);
}

TEST(Oracle, HungarianKnownCase) {
  // Greedy takes (0,0)=1 and then (1,1)=100; the optimum crosses over: 2 + 3.
  const std::vector<double> cost = {1, 2, 3, 100};
  EXPECT_EQ(min_cost_assignment(cost, 2, 2), (std::vector<int>{1, 0}));
}

TEST(Oracle, HungarianLargeIsPermutationAndBeatsGreedy) {
  world::Rng rng(7);
  const int n = 100;
  std::vector<Vec2> a(n), b(n);
  for (auto& x : a) x = {rng.uniform(-1, 1), rng.uniform(-1, 1)};
  for (auto& x : b) x = {rng.uniform(-1, 1), rng.uniform(-1, 1)};
  std::vector<double> cost(n * n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) cost[i * n + j] = world::norm(a[i] - b[j]);
  }
  const double optimum = assignment_cost(cost, n, n, min_cost_assignment(cost, n, n));
  // Greedy: each row takes its nearest free column.
  std::vector<int> used(n, 0);
  double greedy = 0.0;
  for (int i = 0; i < n; ++i) {
    int best = -1;
    for (int j = 0; j < n; ++j) {
      if (!used[j] && (best < 0 || cost[i * n + j] < cost[i * n + best])) best = j;
    }
    used[best] = 1;
    greedy += cost[i * n + best];
  }
  EXPECT_LT(optimum, greedy);
  // No improving swap of two rows' columns exists (a necessary condition of optimality).
  const std::vector<int> asg = min_cost_assignment(cost, n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      EXPECT_LE(cost[i * n + asg[i]] + cost[j * n + asg[j]],
                cost[i * n + asg[j]] + cost[j * n + asg[i]] + 1e-12);
    }
  }
}

TEST(Oracle, RectangularAssignsMinCount) {
  const std::vector<double> cost = {5, 1, 4, 2, 3, 9};  // 3 rows x 2 cols
  const std::vector<int> a = min_cost_assignment(cost, 3, 2);
  EXPECT_DOUBLE_EQ(assignment_cost(cost, 3, 2, a), 4.0);  // row 0 -> col 1, row 2 -> col 0
  EXPECT_EQ(a, (std::vector<int>{1, -1, 0}));
}

// One UAV, one landmark, standard physics: the PD controller settles within 25 steps and
// never passes the landmark by more than 1 cm along the approach direction.
TEST(Oracle, NavigateSettlesWithoutOvershoot) {
  world::MissionParams p = world::default_params(world::Mission::kNavigate);
  p.num_uavs = 1;
  p.num_landmarks = 1;
  const std::vector<Vec2> starts = {{-1, -1}, {1, 1}, {0.5, -0.2}, {-1, 0.9}, {0.05, 0.0}};
  for (const Vec2 start : starts) {
    world::State s;
    s.p = {start};
    s.v = {Vec2{}};
    s.fixed = {Vec2{0.4, 0.3}};
    const Vec2 dir0 = s.fixed[0] - start;
    const double d0 = world::norm(dir0);
    double worst_overshoot = 0.0;
    int settled_at = -1;
    for (int t = 1; t <= p.episode_length; ++t) {
      Vec2 u[1];
      oracle_actions(p, s, u);
      ASSERT_LE(std::fabs(u[0].x), 1.0);
      ASSERT_LE(std::fabs(u[0].y), 1.0);
      world::step(p, s, u);
      const Vec2 e = s.fixed[0] - s.p[0];
      const double along = (e.x * dir0.x + e.y * dir0.y) / d0;  // > 0 before the landmark
      worst_overshoot = std::max(worst_overshoot, -along);
      if (settled_at < 0 && world::norm(e) < 0.02) settled_at = t;
    }
    EXPECT_LT(worst_overshoot, 0.01) << "start " << start.x << "," << start.y;
    EXPECT_GT(settled_at, 0) << "start " << start.x << "," << start.y;
    EXPECT_LE(settled_at, 18) << "start " << start.x << "," << start.y;  // measured <= 15
    EXPECT_LT(world::norm(s.fixed[0] - s.p[0]), 0.01);
  }
}

struct NavigateStats {
  double success_rate = 0.0;
  double mean_occupied = 0.0;
  double mean_return = 0.0;  // literature-scale R
};

NavigateStats run_navigate(int num, int episodes, int length = 25) {
  world::MissionParams p = world::default_params(world::Mission::kNavigate);
  p.num_uavs = num;
  p.num_landmarks = num;
  p.episode_length = length;
  NavigateStats st;
  std::vector<Vec2> u(num);
  for (int e = 0; e < episodes; ++e) {
    world::Rng rng(1000 + e);
    world::State s = world::reset(p, rng);
    world::StepMetrics m;
    double ret = 0.0;
    for (int t = 0; t < p.episode_length; ++t) {
      oracle_actions(p, s, u.data());
      for (const Vec2& a : u) {
        EXPECT_LE(std::max(std::fabs(a.x), std::fabs(a.y)), 1.0);
      }
      world::step(p, s, u.data());
      m = world::metrics(p, s);
      ret += m.literature_reward;
    }
    st.success_rate += m.landmarks_occupied == num;
    st.mean_occupied += m.landmarks_occupied;
    st.mean_return += ret;
  }
  st.success_rate /= episodes;
  st.mean_occupied /= episodes;
  st.mean_return /= episodes;
  return st;
}

TEST(Oracle, NavigateOccupiesAllLandmarks) {
  const NavigateStats st = run_navigate(3, 100);
  RecordProperty("success_rate", std::to_string(st.success_rate));
  std::printf("navigate N=3 oracle: success %.2f, occupied %.2f, R %.1f\n", st.success_rate,
              st.mean_occupied, st.mean_return);
  // Measured 0.96 (seeds 1000..1099, deterministic). The misses are landmarks so close
  // together that two colliding UAVs cannot both sit within occupy_radius of theirs.
  EXPECT_GT(st.success_rate, 0.9);
  EXPECT_GT(st.mean_return, -120.0);  // well above MAPPO's published -120
}

TEST(Oracle, NavigateScalesToManyUavs) {
  const NavigateStats st = run_navigate(10, 10);
  std::printf("navigate N=10 oracle: success %.2f, occupied %.2f\n", st.success_rate,
              st.mean_occupied);
  // Measured 7.2 of 10 at 25 steps (seeds 1000..1009): 10 UAVs of radius 0.15 crowd
  // the 2 m x 2 m arena and jostle; landmarks closer than about 0.1 m cannot both be held.
  EXPECT_GT(st.mean_occupied, 6.5);
}

TEST(Oracle, HungarianHundredAgentsStep) {
  // The oracle handles N = 100 UAVs and landmarks (only the assignment is checked here;
  // 100 UAVs of radius 0.15 do not fit on the landmarks of a 2 m arena).
  world::MissionParams p = world::default_params(world::Mission::kNavigate);
  p.num_uavs = 100;
  p.num_landmarks = 100;
  world::Rng rng(3);
  world::State s = world::reset(p, rng);
  std::vector<Vec2> u(100);
  for (int t = 0; t < 5; ++t) {
    oracle_actions(p, s, u.data());
    for (const Vec2& a : u) ASSERT_LE(std::max(std::fabs(a.x), std::fabs(a.y)), 1.0);
    world::step(p, s, u.data());
  }
}

TEST(Oracle, NavigateUnequalCounts) {
  for (int landmarks : {1, 5}) {
    world::MissionParams p = world::default_params(world::Mission::kNavigate);
    p.num_landmarks = landmarks;
    world::Rng rng(9);
    world::State s = world::reset(p, rng);
    std::vector<Vec2> u(3);
    for (int t = 0; t < 25; ++t) {
      oracle_actions(p, s, u.data());
      world::step(p, s, u.data());
    }
    EXPECT_EQ(world::metrics(p, s).landmarks_occupied, std::min(3, landmarks));
  }
}

TEST(Oracle, RoundupPursuersCatchTheTarget) {
  const world::MissionParams p = world::default_params(world::Mission::kRoundup);
  const int n = world::num_agents(p);
  double captures = 0.0;
  double captures_static_target = 0.0;
  const int episodes = 100;
  std::vector<Vec2> u(n);
  for (int e = 0; e < episodes; ++e) {
    for (int variant = 0; variant < 2; ++variant) {
      world::Rng rng(500 + e);
      world::State s = world::reset(p, rng);
      for (int t = 0; t < p.episode_length; ++t) {
        oracle_actions(p, s, u.data());
        for (const Vec2& a : u) {
          ASSERT_TRUE(world::finite(a));
          ASSERT_LE(std::max(std::fabs(a.x), std::fabs(a.y)), 1.0);
        }
        if (variant == 1) u[n - 1] = Vec2{};
        world::step(p, s, u.data());
        (variant == 0 ? captures : captures_static_target) += world::metrics(p, s).captures;
      }
    }
  }
  captures /= episodes;
  captures_static_target /= episodes;
  std::printf("roundup oracle: captures/episode %.2f (fleeing target), %.2f (still target)\n",
              captures, captures_static_target);
  EXPECT_GT(captures_static_target, captures);  // fleeing helps the target
  EXPECT_GT(captures, 1.5);                     // measured 2.57
}

}  // namespace
}  // namespace swarm::trainer
