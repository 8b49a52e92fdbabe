// The committed training configs load, and config errors name file, key and line.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "swarm/trainer/config.hpp"
#include "swarm/trainer/train.hpp"

namespace st = swarm::trainer;

namespace {
std::string config_path(const std::string& name) {
  return std::string(SWARM_SOURCE_DIR) + "/config/train/" + name;
}
}  // namespace

TEST(TrainerConfig, CommittedConfigsLoad) {
  for (const char* mission : {"navigate", "roundup"}) {
    for (const char* algo : {"maddpg", "improved", "ddpg"}) {
      const std::string name = std::string(mission) + "_" + algo + ".yaml";
      st::TrainConfig c;
      ASSERT_NO_THROW(c = st::load_train_config(config_path(name))) << name;
      EXPECT_EQ(std::string(st::to_string(c.algorithm)), algo);
      EXPECT_EQ(std::string(swarm::world::to_string(c.params.mission)), mission);
      EXPECT_FALSE(c.config_text.empty());
      EXPECT_FALSE(c.mission_text.empty());
    }
  }
  const st::TrainConfig m = st::load_train_config(config_path("navigate_maddpg.yaml"));
  EXPECT_EQ(m.batch_size, 1024);
  EXPECT_EQ(m.buffer_size, 1000000);
  EXPECT_DOUBLE_EQ(m.gamma, 0.95);
  EXPECT_DOUBLE_EQ(m.tau, 0.01);
  EXPECT_DOUBLE_EQ(m.lr_actor, 1e-2);
  EXPECT_EQ(m.update_every, 100);
  EXPECT_EQ(m.actor_hidden, (std::vector<int>{64, 64}));
  EXPECT_EQ(m.params.episode_length, 25);
  EXPECT_EQ(m.params.reward, swarm::world::RewardScheme::kStandard);
  const st::TrainConfig imp = st::load_train_config(config_path("navigate_improved.yaml"));
  EXPECT_EQ(imp.actor_hidden, (std::vector<int>{128, 128}));
  EXPECT_EQ(imp.critic_hidden, (std::vector<int>{128, 128}));
  EXPECT_EQ(imp.params.reward, swarm::world::RewardScheme::kPaper);
}

TEST(TrainerConfig, UnknownKeyIsAnErrorWithFileKeyAndLine) {
  const auto dir = std::filesystem::temp_directory_path() / ("swarm-cfg-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "bad.yaml").string();
  {
    std::ofstream f(path);
    f << "mission: " << SWARM_SOURCE_DIR << "/config/missions/navigate.yaml\n"
      << "train:\n  algorithm: maddpg\n  batch_sise: 12\n";
  }
  try {
    st::load_train_config(path);
    FAIL() << "no error for an unknown key";
  } catch (const swarm::world::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find("batch_sise"), std::string::npos) << what;
    EXPECT_NE(what.find(":4"), std::string::npos) << what;  // line 4
  }
  {
    std::ofstream f(path);
    f << "mission: " << SWARM_SOURCE_DIR << "/config/missions/navigate.yaml\n"
      << "train:\n  gamma: 1.5\n";
  }
  EXPECT_THROW(st::load_train_config(path), swarm::world::ConfigError);
  {  // alloc with a margin is read; alloc in roundup is refused, naming the key
    std::ofstream f(path);
    f << "mission: " << SWARM_SOURCE_DIR << "/config/missions/navigate.yaml\n"
      << "train:\n  reward: alloc\n  reward_margin: 0.05\n";
  }
  const st::TrainConfig alloc = st::load_train_config(path);
  EXPECT_EQ(alloc.params.reward, swarm::world::RewardScheme::kAlloc);
  EXPECT_DOUBLE_EQ(alloc.params.reward_margin, 0.05);
  {
    std::ofstream f(path);
    f << "mission: " << SWARM_SOURCE_DIR << "/config/missions/roundup.yaml\n"
      << "train:\n  reward: alloc\n";
  }
  try {
    st::load_train_config(path);
    FAIL() << "alloc accepted in roundup";
  } catch (const swarm::world::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("reward"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(TrainerTeamReward, MixesWithinTeamsOnly) {
  const auto p = swarm::world::default_params(swarm::world::Mission::kRoundup);
  const double r[4] = {1.0, 2.0, 4.0, -8.0};  // three pursuers, then the target
  float out[4];
  swarm::trainer::mix_team_rewards(p, 0.0, r, out);
  EXPECT_FLOAT_EQ(out[1], 2.0f);
  swarm::trainer::mix_team_rewards(p, 1.0, r, out);
  for (int i = 0; i < 3; ++i) EXPECT_FLOAT_EQ(out[i], 7.0f);
  EXPECT_FLOAT_EQ(out[3], -8.0f);  // alone in its team
  swarm::trainer::mix_team_rewards(p, 0.5, r, out);
  EXPECT_FLOAT_EQ(out[0], 0.5f * 1.0f + 0.5f * 7.0f);
}

namespace {
// The error loading a training config with `train_lines` under `train:` gives ("" if none).
std::string train_error(const std::string& name, const std::string& train_lines,
                        const std::string& mission = "navigate.yaml") {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("swarm-trainer-strict-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / (name + ".yaml")).string();
  {
    std::ofstream f(path);
    f << "mission: " << SWARM_SOURCE_DIR << "/config/missions/" << mission << "\ntrain:\n"
      << train_lines;
  }
  std::string what;
  try {
    st::load_train_config(path);
  } catch (const swarm::world::ConfigError& e) {
    what = e.what();
  }
  std::filesystem::remove_all(dir);
  return what;
}
bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
}  // namespace

TEST(TrainerConfig, DuplicateNullAndComplexKeysAreErrors) {
  const std::string dup = train_error("dup", "  episodes: 1000\n  episodes: 3\n");
  EXPECT_TRUE(has(dup, "dup.yaml:4: train.episodes: duplicate key (first on line 3)")) << dup;
  const std::string null = train_error("null", "  actor_hidden: ~\n");
  EXPECT_TRUE(has(null, "null.yaml:3: train.actor_hidden: has no value")) << null;
  const std::string cx = train_error("cx", "  ? {a: 1}\n  : 2\n");
  EXPECT_TRUE(has(cx, "cx.yaml:3: train: a key must be a plain name")) << cx;
  const std::string big = train_error("big", "  algorithm: " + std::string(100000, 'm') + "\n");
  EXPECT_TRUE(has(big, "(100000 bytes)")) << big.substr(0, 200);
  EXPECT_LT(big.size(), 300u);
}

TEST(TrainerConfig, WhatCannotFitInMemoryIsRefusedNamingTheKey) {
  // In range, but 10^8 transitions of 117 floats are about 43 GiB: refused up front.
  const std::string buf = train_error("buf", "  buffer_size: 100000000\n");
  EXPECT_TRUE(has(buf, "buf.yaml:3: train.buffer_size: training needs about")) << buf;
  EXPECT_TRUE(has(buf, "more than the 4 GiB limit")) << buf;
  // A huge batch for 3 agents: the learner, not the buffer.
  const std::string batch = train_error("batch", "  buffer_size: 1000\n  batch_size: 65536\n"
                                                 "  critic_hidden: [4096, 4096]\n");
  EXPECT_TRUE(has(batch, "train.batch_size: training needs about")) << batch;
  // The committed sizes fit, with room: about 0.5 GiB.
  const st::TrainConfig c = st::load_train_config(config_path("roundup_improved.yaml"));
  const st::MemoryEstimate m = st::estimate_memory(c);
  EXPECT_GT(m.replay, 400u << 20);
  EXPECT_LT(m.total(), st::kMaxTrainingBytes / 4);
}

TEST(TrainerConfig, ShieldInTrainingTakesTheMissionsShieldAndItsPenaltyNeedsIt) {
  const auto dir = std::filesystem::temp_directory_path() / ("swarm-cfg-shield-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "s.yaml").string();
  auto write = [&](const std::string& train) {
    std::ofstream f(path);
    f << "mission: " << SWARM_SOURCE_DIR << "/config/missions/reconnaissance.yaml\ntrain:\n" << train;
  };
  write("  shield: true\n  shield_penalty: 2.5\n");
  const st::TrainConfig c = st::load_train_config(path);
  EXPECT_TRUE(c.shield.enabled);
  EXPECT_DOUBLE_EQ(c.shield.margin, 0.15);  // reconnaissance.yaml's shield section
  EXPECT_TRUE(c.shield.contacts);
  EXPECT_DOUBLE_EQ(c.shield_penalty, 2.5);
  write("  shield: true\n  shield_margin: 0\n  shield_horizon: 2\n");  // training's own margin and horizon
  const st::TrainConfig own = st::load_train_config(path);
  EXPECT_DOUBLE_EQ(own.shield.margin, 0.0);
  EXPECT_EQ(own.shield.horizon, 2);
  EXPECT_TRUE(own.shield.contacts);
  write("  algorithm: maddpg\n");
  EXPECT_FALSE(st::load_train_config(path).shield.enabled);  // off unless asked, whatever the mission says
  for (const std::string bad : {"  shield_penalty: 1\n", "  shield: true\n  shield_penalty: -1\n", "  shield: maybe\n",
                            "  shield: true\n  shield_horizon: 0\n", "  shield_margin: 0\n", "  shield: false\n  shield_horizon: 2\n", "  shield: true\n  shield_margin: .nan\n"}) {
    write(bad);
    try {
      st::load_train_config(path);
      FAIL() << "accepted: " << bad;
    } catch (const swarm::world::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("s.yaml"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("shield"), std::string::npos) << e.what();
    }
  }
  std::filesystem::remove_all(dir);
}
