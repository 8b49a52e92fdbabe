// swarm-trainer as a fresh process: train a tiny run, then eval it with --json and --dump.
#include <gtest/gtest.h>

#include <iterator>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

int run(const std::string& args) {
  const std::string cmd = std::string(SWARM_TRAINER_BIN) + " " + args + " > /dev/null 2>&1";
  return std::system(cmd.c_str());
}

}  // namespace

TEST(TrainerCli, TrainThenEvalWritesModelsCsvJsonAndDump) {
  const auto dir = std::filesystem::temp_directory_path() / ("swarm-trainer-cli-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string cfg = (dir / "tiny.yaml").string();
  {
    std::ofstream f(cfg);
    f << "mission: " << SWARM_SOURCE_DIR << "/config/missions/roundup.yaml\n"
      << "train:\n  algorithm: improved\n  actor_hidden: [16, 16]\n  critic_hidden: [16, 16]\n"
      << "  batch_size: 64\n  warmup: 500\n  update_every: 10\n  episodes: 40\n  checkpoint_every: 10\n";
  }
  const std::string out = (dir / "out").string();
  ASSERT_EQ(run("train --config " + cfg + " --out " + out + " --seed 3"), 0);
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(std::filesystem::exists(out + "/agent" + std::to_string(i) + ".actor"));
  EXPECT_TRUE(std::filesystem::exists(out + "/train.csv"));
  {
    // The reward curve beside train.csv: 40 episodes, one bin each, drawn as a polyline.
    std::ifstream svg(out + "/train.svg");
    const std::string text((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("training reward, roundup, improved"), std::string::npos);
    EXPECT_NE(text.find("<polyline"), std::string::npos);
  }

  const std::string json = (dir / "eval.json").string();
  const std::string dump = (dir / "dump").string();
  ASSERT_EQ(run("eval --models " + out + " --episodes 3 --seed 2 --json " + json + " --dump " + dump), 0);
  std::ifstream jf(json);
  const nlohmann::json j = nlohmann::json::parse(jf);
  EXPECT_EQ(j.at("episodes").get<int>(), 3);
  EXPECT_EQ(j.at("mission").get<std::string>(), "roundup");
  for (const char* key : {"R", "collisions", "obstacle_contacts", "captures", "D_per_step", "first_capture_step"}) {
    EXPECT_TRUE(j.at(key).contains("mean")) << key;
    EXPECT_TRUE(j.at(key).contains("ci95")) << key;
  }
  EXPECT_TRUE(j.at("success_rate").is_number());

  std::ifstream df(dump + "/trajectories.csv");
  std::string line;
  std::getline(df, line);
  EXPECT_EQ(line, "episode,step,uav,x,y,vx,vy,ax,ay");
  int rows = 0;
  while (std::getline(df, line)) ++rows;
  EXPECT_EQ(rows, 3 * 26 * 4);  // episodes x (reset + 25 steps) x agents

  // Bad input fails cleanly: unknown policy, missing model directory.
  EXPECT_NE(run("eval --models " + out + " --episodes 1 --policy greedy"), 0);
  EXPECT_NE(run("eval --models " + (dir / "none").string() + " --episodes 1"), 0);
  std::filesystem::remove_all(dir);
}

// The model stores the world it was trained in: the training config's episode_length and
// reward override the mission file, and eval flies the overridden world (it used to rebuild
// the mission file's 25-step world).
TEST(TrainerCli, EvalFliesTheWorldTheModelWasTrainedIn) {
  const auto dir = std::filesystem::temp_directory_path() / ("swarm-trainer-world-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string cfg = (dir / "override.yaml").string();
  {
    std::ofstream f(cfg);
    f << "mission: " << SWARM_SOURCE_DIR << "/config/missions/navigate.yaml\n"
      << "train:\n  algorithm: maddpg\n  actor_hidden: [8]\n  critic_hidden: [8]\n"
      << "  batch_size: 16\n  warmup: 16\n  update_every: 7\n  episodes: 4\n  checkpoint_every: 4\n"
      << "  episode_length: 7\n  reward: paper\n";
  }
  const std::string out = (dir / "out").string();
  ASSERT_EQ(run("train --config " + cfg + " --out " + out + " --seed 1"), 0);
  const std::string dump = (dir / "dump").string();
  ASSERT_EQ(run("eval --models " + out + " --episodes 2 --seed 2 --dump " + dump), 0);
  std::ifstream df(dump + "/trajectories.csv");
  std::string line;
  std::getline(df, line);
  int rows = 0, last_step = -1;
  while (std::getline(df, line)) {
    ++rows;
    last_step = std::max(last_step, std::stoi(line.substr(line.find(',') + 1)));
  }
  EXPECT_EQ(rows, 2 * 8 * 3);  // episodes x (reset + 7 steps) x UAVs
  EXPECT_EQ(last_step, 7);
  std::filesystem::remove_all(dir);
}
