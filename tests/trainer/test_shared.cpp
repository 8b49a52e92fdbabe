// The shared actor (issue 19): its permutation-invariant critic, its staged config, a short
// real curriculum that learns, and a stopped run that resumes to the same actor bit for bit.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "swarm/policy/actor.hpp"
#include "swarm/trainer/rollout.hpp"
#include "swarm/trainer/shared.hpp"
#include "swarm/world/config.hpp"

namespace st = swarm::trainer;
namespace sw = swarm::world;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir(const std::string& tag) {
  auto d = fs::temp_directory_path() / ("swarm-shared-" + tag + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string mission(const std::string& name) { return std::string(SWARM_SOURCE_DIR) + "/config/missions/" + name; }

// A small staged config: N = 3 then N = 6, small batches so a few hundred episodes learn.
std::string write_config(const fs::path& dir, int e3, int e6, const std::string& extra = "") {
  const std::string path = (dir / "staged.yaml").string();
  std::ofstream f(path);
  f << "stages:\n  - {mission: " << mission("navigate_local.yaml") << ", episodes: " << e3 << "}\n"
    << "  - {mission: " << mission("navigate6_local.yaml") << ", episodes: " << e6 << "}\n"
    << "train:\n  algorithm: improved\n  reward: alloc\n  actor_hidden: [32, 32]\n  critic_hidden: [64, 64]\n"
    << "  critic_embed: 16\n  batch_size: 128\n  buffer_size: 100000\n  update_every: 20\n  warmup: 600\n"
    << "  noise_std: 0.3\n  noise_decay: 0.999\n  noise_min: 0.05\n  seed: 3\n  checkpoint_every: 15\n" << extra;
  return path;
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// train.csv without its wall_s column (the time differs between runs).
std::string csv_without_time(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream out;
  for (std::string line; std::getline(in, line);) out << line.substr(0, line.rfind(',')) << "\n";
  return out.str();
}

}  // namespace

TEST(SharedLearner, CriticIsInvariantToTheOrderOfTheAgents) {
  st::TrainConfig c;
  c.algorithm = st::Algorithm::kImproved;
  c.batch_size = 8;
  c.critic_hidden = {16, 16};
  c.actor_hidden = {8};
  const int n = 4, d = 9;
  st::SharedLearner learner(c, d, 6, 11);
  learner.set_agents(n);
  const int joint = (c.batch_size + n - 1) / n;
  st::Matrix batch(learner.batch_rows(), joint);
  sw::Rng rng(5);
  for (Eigen::Index j = 0; j < batch.cols(); ++j)
    for (Eigen::Index i = 0; i < batch.rows(); ++i) batch(i, j) = static_cast<float>(rng.uniform(-1, 1));
  const double loss = learner.critic_loss(batch);
  // The same transitions with the agents listed in another order (obs, action, reward and
  // next obs blocks permuted alike).
  const int perm[n] = {2, 0, 3, 1};
  st::Matrix permuted = batch;
  const int blocks[4][2] = {{0, d}, {n * d, 2}, {n * (d + 2), 1}, {n * (d + 3), d}};  // offset, width
  for (const auto& b : blocks)
    for (int i = 0; i < n; ++i) permuted.middleRows(b[0] + i * b[1], b[1]) = batch.middleRows(b[0] + perm[i] * b[1], b[1]);
  EXPECT_NEAR(learner.critic_loss(permuted), loss, 1e-5 * std::abs(loss));
  // A changed action of another agent changes agent 0's value: the critic is centralised.
  st::Matrix other = batch;
  other(n * d + 2, 0) += 0.5f;
  EXPECT_NE(learner.critic_loss(other), loss);
}

TEST(SharedLearner, CriticStepsLowerTheLossOnAFixedBatch) {
  st::TrainConfig c;
  c.batch_size = 64;
  c.lr_critic = 1e-3;
  c.critic_hidden = {32, 32};
  st::SharedLearner learner(c, 7, 8, 3);
  learner.set_agents(3);
  st::Matrix batch(learner.batch_rows(), (64 + 2) / 3);
  sw::Rng rng(9);
  for (Eigen::Index j = 0; j < batch.cols(); ++j)
    for (Eigen::Index i = 0; i < batch.rows(); ++i) batch(i, j) = static_cast<float>(rng.uniform(-1, 1));
  const double first = learner.critic_step(batch);
  double last = first;
  for (int k = 0; k < 200; ++k) last = learner.critic_step(batch);
  EXPECT_LT(last, 0.5 * first);
}

TEST(SharedConfigFile, StagesAndTheirErrors) {
  const auto dir = temp_dir("cfg");
  const st::SharedConfig c = st::load_shared_config(write_config(dir, 30, 20));
  ASSERT_EQ(c.stages.size(), 2u);
  EXPECT_EQ(c.stages[1].params.num_uavs, 6);
  EXPECT_EQ(c.stages[1].params.reward, sw::RewardScheme::kAlloc);  // train.reward applies to every stage
  EXPECT_EQ(c.total_episodes(), 50);
  EXPECT_EQ(c.critic_embed, 16);
  EXPECT_TRUE(st::is_staged_config(write_config(dir, 30, 20)));
  auto error_of = [&](const std::string& text) {
    const std::string path = (dir / "bad.yaml").string();
    std::ofstream(path) << text;
    try {
      st::load_shared_config(path);
    } catch (const sw::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_of("stages:\n  - {mission: " + mission("navigate.yaml") + ", episodes: 5}\n").find("full observation"),
            std::string::npos);
  EXPECT_NE(error_of("stages:\n  - {mission: " + mission("navigate_local.yaml") + "}\n").find("stages[0].episodes: missing"),
            std::string::npos);
  EXPECT_NE(error_of("stages: []\n").find("stages"), std::string::npos);
  EXPECT_NE(error_of("stages:\n  - {mission: " + mission("navigate_local.yaml") + ", episodes: 5}\ntrain: {shield: true}\n")
                .find("shield"),
            std::string::npos);
}

TEST(SharedTraining, ShortCurriculumLearnsAndFliesAnyN) {
  const auto dir = temp_dir("learn");
  const st::SharedConfig c = st::load_shared_config(write_config(dir, 1500, 100));
  st::SharedTrainOptions o;
  o.out_dir = (dir / "out").string();
  o.quiet = true;
  o.git_commit = "test";
  const st::SharedTrainResult r = st::train_shared(c, o);
  EXPECT_FALSE(r.stopped);
  EXPECT_EQ(r.episodes, 1600);
  EXPECT_FALSE(fs::exists(o.out_dir + "/checkpoint.bin"));  // complete: nothing to resume
  const swarm::policy::Actor actor = swarm::policy::load_actor(swarm::policy::shared_model_path(o.out_dir));
  EXPECT_EQ(actor.meta.role, "shared");
  EXPECT_EQ(actor.meta.num_agents, 6);
  EXPECT_TRUE(fs::exists(o.out_dir + "/stage0/shared.actor"));
  // The one actor flies 3 and 12 UAVs; at N = 3 it beats random and no-op by a margin.
  for (const char* name : {"navigate_local.yaml", "navigate12.yaml"}) {
    const sw::MissionFile m = sw::load_mission_file(mission(name));
    st::JointPolicy learned(std::vector<swarm::policy::Actor>(static_cast<std::size_t>(m.params.num_uavs), actor));
    st::JointPolicy random(st::PolicyKind::kRandom), noop(st::PolicyKind::kNoop);
    const st::EvalSummary a = st::evaluate(m.params, learned, 7, 100);
    const st::EvalSummary b = st::evaluate(m.params, random, 7, 100);
    const st::EvalSummary z = st::evaluate(m.params, noop, 7, 100);
    EXPECT_GT(a.R.mean, b.R.mean + 0.2 * std::abs(b.R.mean)) << name;
    EXPECT_GT(a.landmarks_occupied.mean, z.landmarks_occupied.mean + 0.1 * m.params.num_uavs) << name;
  }
}

TEST(SharedTraining, MixedStageFliesItsMissionsInTurnAndResumes) {
  const auto dir = temp_dir("mixed");
  const std::string cfg_path = (dir / "mixed.yaml").string();
  {
    std::ofstream f(cfg_path);
    f << "stages:\n  - {mission: " << mission("navigate_local.yaml") << ", episodes: 20}\n"
      << "  - {missions: [" << mission("navigate6_local.yaml") << ", " << mission("navigate_local.yaml")
      << "], episodes: 30}\n"
      << "train:\n  algorithm: improved\n  reward: alloc\n  actor_hidden: [16]\n  critic_hidden: [32]\n"
      << "  critic_embed: 8\n  batch_size: 64\n  buffer_size: 20000\n  update_every: 20\n  warmup: 300\n"
      << "  seed: 5\n  checkpoint_every: 7\n";
  }
  const st::SharedConfig c = st::load_shared_config(cfg_path);
  ASSERT_EQ(c.stages[1].mix.size(), 2u);
  st::SharedTrainOptions o;
  o.quiet = true;
  o.git_commit = "test";
  o.out_dir = (dir / "whole").string();
  st::train_shared(c, o);
  // Stage 1 alternates 6 and 3 UAVs (train.csv's uavs column).
  std::ifstream csv(o.out_dir + "/train.csv");
  std::string line;
  std::getline(csv, line);
  std::vector<int> uavs;
  while (std::getline(csv, line)) {
    std::stringstream ss(line);
    std::string cell;
    for (int k = 0; k < 3; ++k) std::getline(ss, cell, ',');
    uavs.push_back(std::stoi(cell));
  }
  ASSERT_EQ(uavs.size(), 50u);
  EXPECT_EQ(uavs[19], 3);
  for (int e = 20; e < 50; ++e) EXPECT_EQ(uavs[static_cast<std::size_t>(e)], (e - 20) % 2 == 0 ? 6 : 3) << e;
  const std::string want = read_bytes(swarm::policy::shared_model_path(o.out_dir));
  st::SharedTrainOptions s = o;
  s.out_dir = (dir / "stopped").string();
  s.stop_after = 37;  // inside the mixed stage, both buffers filled
  EXPECT_TRUE(st::train_shared(c, s).stopped);
  s.stop_after = 0;
  s.resume = true;
  st::train_shared(c, s);
  EXPECT_EQ(read_bytes(swarm::policy::shared_model_path(s.out_dir)), want);
}

TEST(SharedTraining, StoppedRunResumesToTheSameActorBitForBit) {
  const auto dir = temp_dir("resume");
  const std::string cfg_path = write_config(dir, 60, 30);
  const st::SharedConfig c = st::load_shared_config(cfg_path);
  st::SharedTrainOptions o;
  o.quiet = true;
  o.git_commit = "test";
  o.out_dir = (dir / "whole").string();
  st::train_shared(c, o);
  const std::string want = read_bytes(swarm::policy::shared_model_path(o.out_dir));
  ASSERT_FALSE(want.empty());
  // Stopped inside stage 0 (between checkpoints), at the stage boundary, and inside stage 1;
  // twice in one run too.
  for (const std::vector<int>& stops : std::vector<std::vector<int>>{{37}, {60}, {71}, {20, 66}}) {
    st::SharedTrainOptions s = o;
    s.out_dir = (dir / ("stop" + std::to_string(stops[0]) + "_" + std::to_string(stops.size()))).string();
    for (int at : stops) {
      s.stop_after = at;
      const st::SharedTrainResult r = st::train_shared(c, s);
      EXPECT_TRUE(r.stopped);
      EXPECT_EQ(r.episodes, at);
      EXPECT_TRUE(fs::exists(s.out_dir + "/checkpoint.bin"));
      s.resume = true;
    }
    s.stop_after = 0;
    const st::SharedTrainResult r = st::train_shared(c, s);
    EXPECT_FALSE(r.stopped);
    EXPECT_EQ(r.episodes, 90);
    EXPECT_EQ(read_bytes(swarm::policy::shared_model_path(s.out_dir)), want) << "stopped at " << stops[0];
    EXPECT_EQ(csv_without_time(s.out_dir + "/train.csv"), csv_without_time(o.out_dir + "/train.csv"));
  }
  // A checkpoint is refused for another config.
  st::SharedConfig other = st::load_shared_config(write_config(dir, 61, 30));
  st::SharedTrainOptions s = o;
  s.out_dir = (dir / "other").string();
  s.stop_after = 10;
  st::train_shared(c, s);
  s.resume = true;
  s.stop_after = 0;
  EXPECT_THROW(st::train_shared(other, s), std::runtime_error);
}
