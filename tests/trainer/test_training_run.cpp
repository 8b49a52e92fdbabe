// A short real training run on navigate (about 10 s on 2 cores): its model files load with
// policy::load_actor and its evaluated return beats the random policy by a clear margin.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "swarm/policy/actor.hpp"
#include "swarm/trainer/rollout.hpp"
#include "swarm/trainer/train.hpp"

namespace st = swarm::trainer;
namespace sw = swarm::world;

namespace {

std::filesystem::path temp_dir(const std::string& tag) {
  auto d = std::filesystem::temp_directory_path() / ("swarm-trainer-" + tag + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace

TEST(TrainerTrainingRun, ShortNavigateRunBeatsRandomByMargin) {
  const auto dir = temp_dir("run");
  const std::string cfg = (dir / "navigate_short.yaml").string();
  {
    // openai/maddpg settings except a smaller batch, more frequent rounds and a shorter
    // warm-up, so that 2,000 episodes learn something.
    std::ofstream f(cfg);
    f << "mission: " << SWARM_SOURCE_DIR << "/config/missions/navigate.yaml\n"
      << "train:\n  algorithm: maddpg\n  batch_size: 256\n  update_every: 25\n  warmup: 5000\n"
      << "  noise_std: 0.3\n  episodes: 2000\n  seed: 1\n  checkpoint_every: 500\n";
  }
  const st::TrainConfig config = st::load_train_config(cfg);
  st::TrainOptions opt;
  opt.out_dir = (dir / "out").string();
  opt.quiet = true;
  opt.git_commit = "test";
  const st::TrainResult res = st::train(config, opt);
  EXPECT_EQ(res.env_steps, 2000 * 25);
  EXPECT_EQ(res.learning_rounds, (2000 * 25 - 5000) / 25 + 1);

  // One CSV row per episode plus the header.
  std::ifstream csv(opt.out_dir + "/train.csv");
  std::string line;
  int lines = 0;
  std::getline(csv, line);
  EXPECT_EQ(line, "episode,reward_0,reward_1,reward_2,R,uav_collisions,obstacle_contacts,captures,landmarks_occupied,wall_s");
  while (std::getline(csv, line)) ++lines;
  EXPECT_EQ(lines, 2000);

  std::vector<swarm::policy::Actor> actors;
  for (int i = 0; i < 3; ++i) {
    actors.push_back(swarm::policy::load_actor(swarm::policy::model_path(opt.out_dir, i)));
    const auto& m = actors.back().meta;
    EXPECT_EQ(m.mission, "navigate");
    EXPECT_EQ(m.role, "uav");
    EXPECT_EQ(m.agent_index, i);
    EXPECT_EQ(m.obs_dim, 18);
    EXPECT_EQ(m.obs_layout, "v2,p2,rel_landmarks6,rel_others4,comm4");
    EXPECT_EQ(m.algorithm, "maddpg");
    EXPECT_EQ(m.git_commit, "test");
    EXPECT_NE(m.train_config.find("batch_size: 256"), std::string::npos);
  }
  const sw::MissionParams params = st::params_from_meta(actors[0].meta, "agent0.actor");
  EXPECT_EQ(params.mission, sw::Mission::kNavigate);
  EXPECT_EQ(params.num_uavs, 3);

  st::JointPolicy learned(actors), random(st::PolicyKind::kRandom);
  const st::EvalSummary a = st::evaluate(params, learned, 77, 300);
  const st::EvalSummary r = st::evaluate(params, random, 77, 300);
  std::printf("short run: R actor %.1f +- %.1f, random %.1f +- %.1f, collisions %.2f vs %.2f\n", a.R.mean, a.R.ci95,
              r.R.mean, r.R.ci95, a.collisions.mean, r.collisions.mean);
  EXPECT_GE(a.R.mean, r.R.mean + 20.0);
  EXPECT_LT(a.d_per_step.mean, r.d_per_step.mean);
  std::filesystem::remove_all(dir);
}

TEST(TrainerTrainingRun, RolloutIsReproducibleAndDumpsAppliedActions) {
  sw::MissionParams p = sw::default_params(sw::Mission::kRoundup);
  std::vector<swarm::policy::Actor> actors;
  for (int i = 0; i < 4; ++i) {
    swarm::policy::ActorMeta meta;
    meta.mission = "roundup";
    meta.role = sw::to_string(sw::role_of(p, i));
    meta.agent_index = i;
    meta.num_agents = 4;
    meta.obs_dim = sw::obs_dim(p, i);
    actors.push_back(swarm::policy::make_actor(meta, {16, 16}, 100 + i));
  }
  st::JointPolicy pol(actors);
  std::vector<std::vector<double>> rows[2];
  for (auto& out : rows) {
    st::rollout_episode(p, pol, 5, 3, [&](int step, const sw::State& s, const sw::Vec2* u) {
      for (std::size_t i = 0; i < s.p.size(); ++i)
        out.push_back({double(step), s.p[i].x, s.p[i].y, s.v[i].x, s.v[i].y, u ? u[i].x : 0.0, u ? u[i].y : 0.0});
    });
  }
  ASSERT_EQ(rows[0].size(), 4u * 26u);  // reset state plus 25 steps, 4 agents
  EXPECT_EQ(rows[0], rows[1]);
  // Replaying the dumped u through the world gives the dumped states bit for bit.
  sw::Rng rng(sw::episode_seed(5, 3));
  sw::State s = sw::reset(p, rng);
  for (int t = 1; t <= 25; ++t) {
    sw::Vec2 u[4];
    for (int i = 0; i < 4; ++i) u[i] = {rows[0][t * 4 + i][5], rows[0][t * 4 + i][6]};
    sw::step(p, s, u);
    for (int i = 0; i < 4; ++i) {
      EXPECT_EQ(s.p[i].x, rows[0][t * 4 + i][1]);
      EXPECT_EQ(s.v[i].y, rows[0][t * 4 + i][4]);
    }
  }
  // A different episode is a different reset.
  const sw::EpisodeMetrics e3 = st::rollout_episode(p, pol, 5, 3);
  const sw::EpisodeMetrics e4 = st::rollout_episode(p, pol, 5, 4);
  EXPECT_NE(e3.returns[3], e4.returns[3]);
}

// train.shield: the mission's shield flies between the noisy actors and the world, so the
// training episodes collide far less than the same run without it (same seed: same resets,
// same noise stream), and the result counts the actions it changed.
TEST(TrainerTrainingRun, TrainingWithTheShieldFliesShieldedActions) {
  const auto dir = temp_dir("shield");
  auto run = [&](bool shield, long long* collisions) {
    const std::string cfg = (dir / (shield ? "on.yaml" : "off.yaml")).string();
    {
      std::ofstream f(cfg);
      f << "mission: " << SWARM_SOURCE_DIR << "/config/missions/navigate.yaml\n"
        << "train:\n  algorithm: maddpg\n  batch_size: 128\n  update_every: 25\n  warmup: 2000\n"
        << "  noise_std: 0.5\n  episodes: 300\n  seed: 3\n  shield: " << (shield ? "true" : "false") << "\n";
    }
    const st::TrainConfig config = st::load_train_config(cfg);
    EXPECT_EQ(config.shield.enabled, shield);
    EXPECT_DOUBLE_EQ(config.shield.margin, 0.1);  // navigate.yaml's shield section
    st::TrainOptions opt;
    opt.out_dir = (dir / (shield ? "on" : "off")).string();
    opt.quiet = true;
    opt.git_commit = "test";
    const st::TrainResult res = st::train(config, opt);
    std::ifstream csv(opt.out_dir + "/train.csv");
    std::string line;
    std::getline(csv, line);
    *collisions = 0;
    while (std::getline(csv, line)) {  // episode,reward_0..2,R,uav_collisions,...
      std::size_t at = 0;
      for (int k = 0; k < 5; ++k) at = line.find(',', at) + 1;
      *collisions += std::stoll(line.substr(at));
    }
    return res;
  };
  long long with = 0, without = 0;
  const st::TrainResult on = run(true, &with);
  const st::TrainResult off = run(false, &without);
  std::printf("training collisions: %lld with the shield, %lld without; %llu actions changed\n", with, without,
              static_cast<unsigned long long>(on.shield_interventions));
  EXPECT_EQ(off.shield_interventions, 0u);
  EXPECT_GT(on.shield_interventions, 0u);
  EXPECT_GT(without, 0);
  EXPECT_LT(with * 3, without);
  std::filesystem::remove_all(dir);
}
