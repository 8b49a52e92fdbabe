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

// Keyed topics (one instance per UAV) hold as many instances as a mission has agents: Fast
// DDS keeps only 10 instances of a keyed topic unless resourceLimitsQos says otherwise, and
// an 11th UAV's actions or statuses would then be refused by the history.
TEST(unit_limits, keyed_topic_instance_limits_fit_the_largest_mission) {
  // The keyed IDL types and the QoS profiles of their writers and readers.
  const std::map<std::string, std::string> keyed = {
      {"ActionCommand", "action"}, {"AgentStatus", "status"}, {"ModelDeploy", "deploy"}};
  const std::filesystem::path src(SWARM_SOURCE_DIR);
  for (const auto& [type, prefix] : keyed) {
    std::ifstream idl(src / "idl/swarm/msg" / (type + ".idl"));
    std::stringstream t;
    t << idl.rdbuf();
    EXPECT_NE(t.str().find("@key"), std::string::npos) << type << ".idl is no longer keyed";
  }
  std::ifstream in(src / "config/qos/swarm_profiles.xml");
  ASSERT_TRUE(in) << "config/qos/swarm_profiles.xml";
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  const std::regex profile(
      R"re(<data_(writer|reader) profile_name="(\w+)">([\s\S]*?)</data_(?:writer|reader)>)re");
  const auto number = [](const std::string& body, const std::string& tag) {
    const std::regex r("<" + tag + ">\\s*(\\d+)\\s*</" + tag + ">");
    std::smatch m;
    return std::regex_search(body, m, r) ? std::stoi(m[1]) : -1;
  };
  int checked = 0;
  for (auto it = std::sregex_iterator(s.begin(), s.end(), profile); it != std::sregex_iterator();
       ++it) {
    const std::string name = (*it)[2];
    const std::string body = (*it)[3];
    const std::string topic = name.substr(0, name.find('_'));
    bool is_keyed = false;
    for (const auto& [type, prefix] : keyed) is_keyed = is_keyed || prefix == topic;
    const int instances = number(body, "max_instances");
    if (!is_keyed) {
      EXPECT_TRUE(instances == -1 || instances == 1) << name << ": an unkeyed topic";
      continue;
    }
    EXPECT_EQ(instances, sw::kMaxAgents) << name << ": max_instances";
    const int per = number(body, "max_samples_per_instance");
    EXPECT_GE(per, 1) << name << ": max_samples_per_instance";
    EXPECT_GE(number(body, "max_samples"), sw::kMaxAgents * per) << name << ": max_samples";
    if (name == "deploy_reader") {
      // Samples of up to 256 KiB, a reader per hosted UAV: one per instance (issue 21).
      EXPECT_EQ(per, 1) << name << ": max_samples_per_instance (memory bound)";
      EXPECT_EQ(number(body, "max_samples"), sw::kMaxAgents) << name << ": max_samples";
    }
    ++checked;
  }
  EXPECT_EQ(checked, 6);  // a writer and a reader for each keyed topic
}
