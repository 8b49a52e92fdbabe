// The DDS messages carry what the mission config accepts: every bounded sequence in
// idl/swarm/msg/*.idl has the bound swarm/world/limits.hpp gives for what it holds.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include "swarm/world/limits.hpp"

namespace sw = swarm::world;

TEST(unit_limits, idl_sequence_bounds_equal_the_world_limits) {
  // Element type -> the limit its sequences must have.
  const std::map<std::string, int> expected = {
      {"UavState", sw::kMaxAgents},       // StepStates.uavs: every agent's state
      {"UavAssignment", sw::kMaxAgents},  // Mission.uavs: every agent's role
      {"UavFlags", sw::kMaxAgents},       // MissionStatus.uavs
      {"Point2", sw::kMaxPlaces},         // Mission.places: landmarks or obstacles
      {"octet", sw::kMaxModelFileBytes},  // ModelDeploy.data: one model file
  };
  const std::filesystem::path dir = std::filesystem::path(SWARM_SOURCE_DIR) / "idl/swarm/msg";
  ASSERT_TRUE(std::filesystem::is_directory(dir)) << dir;
  const std::regex sequence(R"(sequence\s*<\s*(\w+)\s*(?:,\s*(\w+)\s*)?>)");
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".idl") continue;
    std::ifstream in(entry.path());
    std::stringstream text;
    text << in.rdbuf();
    const std::string s = text.str();
    for (auto it = std::sregex_iterator(s.begin(), s.end(), sequence); it != std::sregex_iterator();
         ++it) {
      const std::string type = (*it)[1];
      const std::string where = entry.path().filename().string() + ": sequence<" + type + ">";
      ASSERT_TRUE((*it)[2].matched) << where << " is unbounded: every DDS sequence is bounded";
      const auto want = expected.find(type);
      ASSERT_NE(want, expected.end()) << where << ": add its limit to limits.hpp and here";
      EXPECT_EQ(std::stoi((*it)[2]), want->second) << where;
      ++checked;
    }
  }
  EXPECT_GE(checked, 5);  // StepStates, Mission (2), MissionStatus, ModelDeploy
}

TEST(unit_limits, episode_record_estimate) {
  EXPECT_EQ(sw::episode_record_bytes(25, 3), 26u * 3u * sw::kEpisodeBytesPerAgentStep);
  EXPECT_LE(sw::episode_record_bytes(sw::kMaxEpisodeLength, 3), sw::kMaxEpisodeBytes);
  EXPECT_GT(sw::episode_record_bytes(sw::kMaxEpisodeLength, sw::kMaxAgents), sw::kMaxEpisodeBytes);
}
