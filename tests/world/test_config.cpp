// Mission YAML: defaults, and errors that name the file, the key and the line.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>

#include "swarm/world/config.hpp"

namespace sw = swarm::world;

namespace {

// Writes `text` to a file unique to this test process and returns its path.
std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "swarm_cfg_" + std::to_string(::getpid()) +
                           "_" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& path) {
  try {
    sw::load_mission_file(path);
  } catch (const sw::ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(unit_config, shipped_mission_files_load_with_standard_values) {
  const sw::MissionFile nav = sw::load_mission_file(SWARM_SOURCE_DIR "/config/missions/navigate.yaml");
  EXPECT_EQ(nav.params.mission, sw::Mission::kNavigate);
  EXPECT_EQ(nav.params.num_uavs, 3);
  EXPECT_DOUBLE_EQ(nav.params.uav.size, 0.15);
  const sw::MissionFile ru = sw::load_mission_file(SWARM_SOURCE_DIR "/config/missions/roundup.yaml");
  EXPECT_EQ(ru.params.mission, sw::Mission::kRoundup);
  EXPECT_EQ(sw::num_agents(ru.params), 4);
  EXPECT_DOUBLE_EQ(ru.params.target.max_speed, 1.3);
  EXPECT_DOUBLE_EQ(ru.params.uav.accel, 3.0);
}

TEST(unit_config, defaults_fill_missing_keys) {
  const auto f = write_temp("defaults", "mission: roundup\n");
  const sw::MissionFile m = sw::load_mission_file(f);
  EXPECT_EQ(m.params.num_obstacles, 2);
  EXPECT_DOUBLE_EQ(m.params.obstacle_size, 0.2);
  EXPECT_EQ(m.params.episode_length, 25);
}

TEST(unit_config, unknown_key_names_file_key_and_line) {
  const auto f = write_temp("unknown", "mission: navigate\nworld:\n  uavs: 3\n  uavz: 4\n");
  const std::string e = error_of(f);
  EXPECT_NE(e.find(f + ":4:"), std::string::npos) << e;
  EXPECT_NE(e.find("world.uavz"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
}

// A mistyped key names the closest key this map may hold; a key like no known one gets no
// guess (issue 23).
TEST(unit_config, unknown_key_suggests_the_closest_known_key) {
  const auto f = write_temp("typo", "mission: navigate\nworld:\n  uavs: 3\n  landmraks: 3\n");
  EXPECT_NE(error_of(f).find(":4: world.landmraks: unknown key (did you mean world.landmarks?)"), std::string::npos)
      << error_of(f);
  const auto top = write_temp("typo_top", "mission: navigate\nwrold:\n  uavs: 3\n");
  EXPECT_NE(error_of(top).find(":2: wrold: unknown key (did you mean world?)"), std::string::npos) << error_of(top);
  const auto far = write_temp("far", "mission: navigate\nworld:\n  zzzzzzzz: 1\n");
  EXPECT_NE(error_of(far).find("world.zzzzzzzz: unknown key"), std::string::npos) << error_of(far);
  EXPECT_EQ(error_of(far).find("did you mean"), std::string::npos) << error_of(far);
  // Roundup has pursuers, not uavs: the guess is a key of this mission.
  const auto roundup = write_temp("typo_roundup", "mission: roundup\nworld:\n  pursures: 3\n");
  EXPECT_NE(error_of(roundup).find("(did you mean world.pursuers?)"), std::string::npos) << error_of(roundup);
}

TEST(unit_config, out_of_range_value_names_key_and_line) {
  const auto f = write_temp("range", "mission: navigate\nworld:\n  uav: {size: 0.15}\n  dt: -1\n");
  const std::string e = error_of(f);
  EXPECT_NE(e.find(":4:"), std::string::npos) << e;
  EXPECT_NE(e.find("world.dt"), std::string::npos) << e;
  EXPECT_NE(e.find("out of range"), std::string::npos) << e;
}

TEST(unit_config, nested_unknown_key_and_wrong_type) {
  const auto f1 = write_temp("nested", "mission: roundup\nworld:\n  target: {size: 0.05, speed: 2}\n");
  EXPECT_NE(error_of(f1).find("world.target.speed: unknown key"), std::string::npos) << error_of(f1);
  const auto f2 = write_temp("type", "mission: navigate\nworld:\n  uavs: three\n");
  EXPECT_NE(error_of(f2).find("world.uavs: expected an integer"), std::string::npos) << error_of(f2);
}

TEST(unit_config, bad_mission_and_reward_choices) {
  const auto f1 = write_temp("mission", "mission: swim\n");
  EXPECT_NE(error_of(f1).find("mission: 'swim' is not one of"), std::string::npos) << error_of(f1);
  const auto f2 = write_temp("reward", "mission: navigate\nworld:\n  reward: better\n");
  EXPECT_NE(error_of(f2).find(":3:"), std::string::npos) << error_of(f2);
  const auto f3 = write_temp("nomission", "world: {uavs: 3}\n");
  EXPECT_NE(error_of(f3).find("mission: missing"), std::string::npos) << error_of(f3);
}

TEST(unit_config, malformed_yaml_is_a_config_error_with_line) {
  const auto f = write_temp("syntax", "mission: navigate\nworld:\n  uavs: [3\n  dt: 0.1\n");
  const std::string e = error_of(f);
  EXPECT_NE(e.find("YAML syntax error"), std::string::npos) << e;
  EXPECT_NE(e.find(f + ":"), std::string::npos) << e;
  EXPECT_NE(error_of("/nonexistent/mission.yaml").find("cannot open"), std::string::npos);
}

TEST(unit_config, run_section_is_passed_through_raw) {
  const auto f = write_temp("run", "mission: navigate\nrun:\n  seed: 4\n");
  const sw::MissionFile m = sw::load_mission_file(f);
  ASSERT_TRUE(m.run);
  EXPECT_EQ(m.run["seed"].as<int>(), 4);
}
