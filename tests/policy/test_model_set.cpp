// A set of model files must fit the mission's agent count (issue 11 part 3): a mission with
// N UAVs flown with models made for another N is refused, and the message names both counts.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "swarm/policy/actor.hpp"
#include "swarm/policy/model_set.hpp"

using namespace swarm::policy;

namespace {

// DIR/agent0..files-1.actor, each a navigate UAV model trained for `trained` agents.
std::string make_set(const std::string& name, int files, int trained) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("swarm-model-set-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  for (int i = 0; i < files; ++i) {
    ActorMeta m;
    m.mission = "navigate";
    m.role = "uav";
    m.agent_index = i < trained ? i : 0;
    m.num_agents = trained;
    m.obs_dim = 6 * trained;
    m.act_dim = 2;
    m.algorithm = "improved";
    save_actor(model_path(dir.string(), i), make_actor(m, {8}, 1 + i));
  }
  return dir.string();
}

std::string refusal(const std::string& dir, int agents) {
  try {
    require_agent_count(dir, model_files(dir), agents, "m6.yaml");
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ModelSet, FilesInAgentOrderUpToTheFirstGap) {
  const std::string dir = make_set("gap", 3, 3);
  EXPECT_EQ(model_files(dir).size(), 3u);
  std::filesystem::remove(model_path(dir, 1));
  EXPECT_EQ(model_files(dir).size(), 1u);
  std::filesystem::remove_all(dir);
}

TEST(ModelSet, MatchingCountIsAccepted) {
  const std::string dir = make_set("ok", 6, 6);
  EXPECT_EQ(refusal(dir, 6), "");
  std::filesystem::remove_all(dir);
}

TEST(ModelSet, ThreeModelsForSixUavsNameBothCounts) {
  const std::string dir = make_set("3for6", 3, 3);
  const std::string why = refusal(dir, 6);
  EXPECT_NE(why.find("3 model files (trained for 3 UAVs)"), std::string::npos) << why;
  EXPECT_NE(why.find("m6.yaml has 6 UAVs"), std::string::npos) << why;
  std::filesystem::remove_all(dir);
}

TEST(ModelSet, SixModelsForThreeUavsAreRefused) {
  const std::string dir = make_set("6for3", 6, 6);
  const std::string why = refusal(dir, 3);
  EXPECT_NE(why.find("6 model files (trained for 6 UAVs)"), std::string::npos) << why;
  EXPECT_NE(why.find("has 3 UAVs"), std::string::npos) << why;
  std::filesystem::remove_all(dir);
}

// The right number of files, but one of them made for another agent count.
TEST(ModelSet, AFileTrainedForAnotherCountIsNamed) {
  const std::string dir = make_set("mixed", 6, 6);
  ActorMeta m = load_actor(model_path(dir, 4)).meta;
  m.num_agents = 3;
  m.agent_index = 1;
  m.obs_dim = 18;
  save_actor(model_path(dir, 4), make_actor(m, {8}, 9));
  const std::string why = refusal(dir, 6);
  EXPECT_NE(why.find("agent4.actor: trained for a mission of 3 UAVs"), std::string::npos) << why;
  EXPECT_NE(why.find("has 6 UAVs"), std::string::npos) << why;
  std::filesystem::remove_all(dir);
}

// A file that cannot be read is named with its UAV (the ground station names it before launching).
TEST(ModelSet, ACorruptFileIsNamedWithItsUav) {
  const std::string dir = make_set("corrupt", 3, 3);
  std::vector<std::uint8_t> bytes = read_model_file(model_path(dir, 1));
  bytes[bytes.size() / 2] ^= 0xFF;
  {
    std::FILE* f = std::fopen(model_path(dir, 1).c_str(), "wb");
    ASSERT_NE(f, nullptr);
    std::fwrite(bytes.data(), 1, bytes.size(), f);
    std::fclose(f);
  }
  const std::string why = refusal(dir, 3);
  EXPECT_EQ(why.rfind("uav 1: ", 0), 0u) << why;
  EXPECT_NE(why.find("checksum mismatch"), std::string::npos) << why;
  std::filesystem::remove_all(dir);
}

TEST(ModelSet, EmptyFolderIsRefused) {
  const std::string dir = make_set("empty", 0, 3);
  EXPECT_NE(refusal(dir, 3).find("no agent0.actor"), std::string::npos);
  std::filesystem::remove_all(dir);
}
