// The episode contract (swarm/world/episode.hpp): the seed rule, the metric accumulator,
// the success rule, the trajectory CSV row; and the pieces the programs share with it
// (observation layout, SplitMix64, the file reader).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "swarm/world/config.hpp"
#include "swarm/world/episode.hpp"
#include "swarm/world/file.hpp"
#include "swarm/world/rng.hpp"
#include "swarm/world/world.hpp"

namespace sw = swarm::world;

namespace {

sw::StepMetrics step_metrics(int occupied, int captures, int collisions, double d, double lit) {
  sw::StepMetrics m;
  m.landmarks_occupied = occupied;
  m.captures = captures;
  m.uav_collisions = collisions;
  m.obstacle_contacts = collisions + 1;
  m.nearest_sum = d;
  m.literature_reward = lit;
  return m;
}

}  // namespace

TEST(EpisodeContract, SeedRulePutsTheRunSeedInTheHigh32Bits) {
  EXPECT_EQ(sw::episode_seed(0, 5), 5u);
  EXPECT_EQ(sw::episode_seed(1, 0), 4294967296u);
  EXPECT_EQ(sw::episode_seed(3, 7), 12884901895u);
  EXPECT_EQ(sw::episode_seed(2147483647, 4294967295u), 0x7fffffffffffffffULL);
  EXPECT_NE(sw::episode_seed(1, 0), sw::episode_seed(0, 1));
}

TEST(EpisodeContract, SeedRuleResetsAsTheTrainerDidBefore) {
  // Reset positions printed by `swarm-trainer eval --policy noop --seed 1 --episodes 2
  // --dump` before the rule moved into world: navigate, 3 UAVs, spawn 1 m.
  const sw::MissionParams p = sw::default_params(sw::Mission::kNavigate);
  sw::Rng rng0(sw::episode_seed(1, 0));
  const sw::State s0 = sw::reset(p, rng0);
  EXPECT_EQ(s0.p[0].x, 0.47598125651644696);
  EXPECT_EQ(s0.p[0].y, 0.71764919428870599);
  EXPECT_EQ(s0.p[1].x, 0.20710519828380924);
  sw::Rng rng1(sw::episode_seed(1, 1));
  EXPECT_EQ(sw::reset(p, rng1).p[0].x, -0.72734539924762842);
}

TEST(EpisodeContract, MetricsAddUpStepByStep) {
  sw::EpisodeMetrics m;
  m.start(2);
  EXPECT_EQ(m.d_per_step(), 0.0);
  const double r1[2] = {-1.0, 0.5};
  const double r2[2] = {-2.0, 0.25};
  m.add(1, step_metrics(2, 0, 1, 3.0, -10.0), r1);
  m.add(2, step_metrics(1, 2, 0, 1.0, -4.0), r2);
  m.add(3, step_metrics(3, 1, 2, 2.0, -1.0), r1);
  EXPECT_EQ(m.steps, 3);
  EXPECT_EQ(m.R, -15.0);
  EXPECT_EQ(m.d_sum, 6.0);
  EXPECT_EQ(m.d_per_step(), 2.0);
  EXPECT_EQ(m.collisions, 3);
  EXPECT_EQ(m.obstacle_contacts, 6);
  EXPECT_EQ(m.captures, 3);
  EXPECT_EQ(m.landmarks_occupied, 3);  // the last step's, not a sum
  EXPECT_EQ(m.first_capture_step, 2);
  ASSERT_EQ(m.returns.size(), 2u);
  EXPECT_EQ(m.returns[0], -4.0);
  EXPECT_EQ(m.returns[1], 1.25);
  // start() forgets the previous episode.
  m.start(3);
  EXPECT_EQ(m.steps, 0);
  EXPECT_EQ(m.R, 0.0);
  EXPECT_EQ(m.first_capture_step, -1);
  EXPECT_EQ(m.returns, std::vector<double>(3, 0.0));
}

TEST(EpisodeContract, MetricsEqualARolledOutEpisode) {
  // The accumulator over a real episode equals the sums written out by hand.
  const sw::MissionParams p = sw::default_params(sw::Mission::kRoundup);
  const int n = sw::num_agents(p);
  sw::Rng rng(sw::episode_seed(4, 2));
  sw::State s = sw::reset(p, rng);
  std::vector<sw::Vec2> u(n);
  std::vector<double> r(n), returns(n, 0.0);
  sw::EpisodeMetrics m;
  m.start(n);
  double R = 0.0;
  int captures = 0;
  for (int t = 1; t <= p.episode_length; ++t) {
    for (auto& a : u) a = {rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)};
    sw::step(p, s, u.data());
    sw::rewards(p, s, r.data());
    const sw::StepMetrics sm = sw::metrics(p, s);
    m.add(t, sm, r.data());
    R += sm.literature_reward;
    captures += sm.captures;
    for (int i = 0; i < n; ++i) returns[i] += r[i];
  }
  EXPECT_EQ(m.steps, p.episode_length);
  EXPECT_EQ(m.R, R);
  EXPECT_EQ(m.captures, captures);
  EXPECT_EQ(m.returns, returns);
}

TEST(EpisodeContract, NavigateSucceedsWhenEveryLandmarkIsOccupiedAtTheLastStep) {
  const sw::MissionParams p = sw::default_params(sw::Mission::kNavigate);  // 3 landmarks
  const double r[3] = {0.0, 0.0, 0.0};
  sw::EpisodeMetrics m;
  m.start(3);
  EXPECT_FALSE(sw::episode_success(p, m)) << "no step flown";
  m.add(1, step_metrics(3, 0, 0, 0.0, 0.0), r);
  EXPECT_TRUE(sw::episode_success(p, m));
  m.add(2, step_metrics(2, 0, 0, 0.0, 0.0), r);
  EXPECT_FALSE(sw::episode_success(p, m)) << "occupied earlier, not at the last step";
  m.add(3, step_metrics(3, 5, 4, 0.0, 0.0), r);
  EXPECT_TRUE(sw::episode_success(p, m)) << "captures and collisions do not count";
}

TEST(EpisodeContract, RoundupSucceedsWithAnyCapture) {
  const sw::MissionParams p = sw::default_params(sw::Mission::kRoundup);
  const int n = sw::num_agents(p);
  const std::vector<double> r(n, 0.0);
  sw::EpisodeMetrics m;
  m.start(n);
  m.add(1, step_metrics(0, 0, 0, 0.0, 0.0), r.data());
  EXPECT_FALSE(sw::episode_success(p, m));
  m.add(2, step_metrics(0, 1, 0, 0.0, 0.0), r.data());
  m.add(3, step_metrics(0, 0, 0, 0.0, 0.0), r.data());
  EXPECT_TRUE(sw::episode_success(p, m)) << "a capture at any step";
}

TEST(EpisodeContract, MissionSuccessIsTheGoalWithinTheCollisionLimits) {
  const sw::MissionParams p = sw::default_params(sw::Mission::kRoundup);
  const int n = sw::num_agents(p);
  const std::vector<double> r(n, 0.0);
  sw::SuccessRule rule;  // at most 0 collisions, 0 obstacle contacts
  sw::EpisodeMetrics m;
  m.start(n);
  m.add(1, step_metrics(0, 1, 0, 0.0, 0.0), r.data());  // a capture, 1 obstacle contact
  EXPECT_TRUE(sw::episode_success(p, m));
  EXPECT_FALSE(sw::mission_success(p, m, rule)) << "an obstacle contact beyond the rule";
  rule.max_obstacle_contacts = 1;
  EXPECT_TRUE(sw::mission_success(p, m, rule));
  m.add(2, step_metrics(0, 0, 1, 0.0, 0.0), r.data());  // a collision, 2 more contacts
  rule.max_obstacle_contacts = 3;
  EXPECT_FALSE(sw::mission_success(p, m, rule)) << "a collision beyond the rule";
  rule.max_collisions = 1;
  EXPECT_TRUE(sw::mission_success(p, m, rule));
  sw::EpisodeMetrics none;
  none.start(n);
  none.add(1, step_metrics(0, 0, 0, 0.0, 0.0), r.data());
  EXPECT_FALSE(sw::mission_success(p, none, sw::SuccessRule{})) << "no capture: goal not met";
}

TEST(EpisodeContract, TrajectoryRowIsTheDumpFormat) {
  EXPECT_STREQ(sw::kTrajectoryCsvHeader, "episode,step,uav,x,y,vx,vy,ax,ay\n");
  // A row of `swarm-trainer eval --dump` written before the row moved into world.
  EXPECT_EQ(sw::trajectory_row(0, 0, 0, {0.47598125651644696, 0.71764919428870599}, {0, 0}, {0, 0}),
            "0,0,0,0.47598125651644696,0.71764919428870599,0,0,0,0\n");
  EXPECT_EQ(sw::trajectory_row(12, 25, 3, {0.1, -2.5}, {1e-300, -0.0}, {1.0, -1.0}),
            "12,25,3,0.10000000000000001,-2.5,1e-300,-0,1,-1\n");
}

TEST(EpisodeContract, TrajectoryRowReadsBackToTheSameBits) {
  sw::Rng rng(99);
  for (int k = 0; k < 200; ++k) {
    const sw::Vec2 p{rng.uniform(-1e3, 1e3), rng.normal() * 1e-7};
    const sw::Vec2 v{rng.normal(), -rng.uniform()};
    const sw::Vec2 u{rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)};
    const std::string row = sw::trajectory_row(k, k + 1, k % 7, p, v, u);
    ASSERT_EQ(row.back(), '\n');
    int e = 0, t = 0, i = 0, used = 0;
    double x[6];
    ASSERT_EQ(std::sscanf(row.c_str(), "%d,%d,%d,%lf,%lf,%lf,%lf,%lf,%lf%n", &e, &t, &i, &x[0],
                          &x[1], &x[2], &x[3], &x[4], &x[5], &used),
              9)
        << row;
    EXPECT_EQ(static_cast<std::size_t>(used) + 1, row.size()) << row;
    EXPECT_EQ(e, k);
    EXPECT_EQ(t, k + 1);
    EXPECT_EQ(i, k % 7);
    EXPECT_EQ(x[0], p.x);
    EXPECT_EQ(x[1], p.y);
    EXPECT_EQ(x[2], v.x);
    EXPECT_EQ(x[3], v.y);
    EXPECT_EQ(x[4], u.x);
    EXPECT_EQ(x[5], u.y);
  }
}

TEST(EpisodeContract, ObservationLayoutNamesObsDimFloats) {
  EXPECT_EQ(sw::obs_layout(sw::default_params(sw::Mission::kNavigate), 0),
            "v2,p2,rel_landmarks6,rel_others4,comm4");
  sw::MissionParams two = sw::default_params(sw::Mission::kRoundup);
  two.num_targets = 2;  // 3 pursuers, 2 targets, 2 obstacles
  EXPECT_EQ(sw::obs_layout(two, 0), "v2,p2,rel_obstacles4,rel_others8,v_targets4");
  EXPECT_EQ(sw::obs_layout(two, 3), "v2,p2,rel_obstacles4,rel_others8,v_targets2");
  // The numbers in the layout add up to obs_dim for every agent of several missions.
  sw::MissionParams big = sw::default_params(sw::Mission::kNavigate);
  big.num_uavs = 7;
  big.num_landmarks = 4;
  for (const sw::MissionParams& p : {sw::default_params(sw::Mission::kNavigate), big,
                                     sw::default_params(sw::Mission::kRoundup), two}) {
    for (int i = 0; i < sw::num_agents(p); ++i) {
      const std::string layout = sw::obs_layout(p, i);
      int sum = 0;
      const std::regex number("[0-9]+");
      for (auto it = std::sregex_iterator(layout.begin(), layout.end(), number);
           it != std::sregex_iterator(); ++it)
        sum += std::stoi(it->str());
      EXPECT_EQ(sum, sw::obs_dim(p, i)) << layout;
    }
  }
}

TEST(EpisodeContract, SplitMix64IsTheReferenceGenerator) {
  // The first outputs of SplitMix64 from state 0 (Vigna's reference splitmix64.c).
  std::uint64_t x = 0;
  EXPECT_EQ(sw::splitmix64(x), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(sw::splitmix64(x), 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(sw::splitmix64(x), 0x06c45d188009454fULL);
}

TEST(EpisodeContract, ReadFileReturnsEveryByteOrNamesTheFile) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("swarm_read_file_" + std::to_string(::getpid())))
          .string();
  const std::string bytes("a\0b\r\n\xff", 6);
  {
    std::ofstream out(path, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  EXPECT_EQ(sw::read_file(path), bytes);
  std::filesystem::remove(path);
  try {
    sw::read_file(path);
    FAIL() << "no error for a missing file";
  } catch (const sw::FileError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": cannot open", 0), 0u) << e.what();
  }
  EXPECT_THROW(sw::read_file(std::filesystem::temp_directory_path().string()), sw::FileError);
}
