// Mission YAML strictness: a repeated key, a null value, a complex key, a huge value, a
// huge file, counts beyond what the DDS messages carry and an episode too long to record
// are errors that name the file and the key; mission_yaml reads back exactly.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <string>

#include "swarm/world/config.hpp"
#include "swarm/world/limits.hpp"

namespace sw = swarm::world;

namespace {

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "swarm_strict_" + std::to_string(::getpid()) +
                           "_" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

// The error loading `text` as a mission file gives ("" when it loads).
std::string error_of(const std::string& name, const std::string& text) {
  const std::string path = write_temp(name, text);
  try {
    sw::load_mission_file(path);
  } catch (const sw::ConfigError& e) {
    std::remove(path.c_str());
    return e.what();
  }
  std::remove(path.c_str());
  return "";
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

}  // namespace

TEST(unit_config_strict, duplicate_key_is_an_error_naming_both_lines) {
  // yaml-cpp alone keeps the first value: this flew 3 UAVs.
  const std::string e = error_of("dup", "mission: navigate\nworld:\n  uavs: 100\n  uavs: 3\n");
  EXPECT_TRUE(contains(e, "dup.yaml:4: world.uavs: duplicate key (first on line 3)")) << e;
  const std::string top = error_of("dup_top", "mission: navigate\nmission: roundup\n");
  EXPECT_TRUE(contains(top, "dup_top.yaml:2: mission: duplicate key")) << top;
  const std::string nested =
      error_of("dup_nested", "mission: navigate\nworld:\n  uav: {size: 0.1, size: 0.2}\n");
  EXPECT_TRUE(contains(nested, "world.uav.size: duplicate key")) << nested;
}

TEST(unit_config_strict, null_value_is_an_error_not_the_default) {
  const std::string e = error_of("null", "mission: navigate\nworld:\n  uavs: ~\n");
  EXPECT_TRUE(contains(e, "null.yaml:3: world.uavs: has no value (null)")) << e;
  const std::string empty = error_of("empty", "mission: navigate\nworld:\n  dt:\n");
  EXPECT_TRUE(contains(empty, "world.dt: has no value")) << empty;
  EXPECT_TRUE(contains(error_of("nullm", "mission: ~\n"), "mission: has no value"));
  // An empty section is still an empty map (every key at its default).
  EXPECT_EQ(error_of("empty_world", "mission: navigate\nworld:\n"), "");
}

TEST(unit_config_strict, complex_key_names_the_file) {
  const std::string e = error_of("complex", "mission: navigate\nworld:\n  ? [a, b]\n  : 3\n");
  EXPECT_TRUE(contains(e, "complex.yaml:3: world: a key must be a plain name")) << e;
  const std::string m = error_of("complex_map", "mission: navigate\n{x: 1}: 2\n");
  EXPECT_TRUE(contains(m, "complex_map.yaml:2: top level: a key must be a plain name")) << m;
}

TEST(unit_config_strict, huge_value_and_key_are_truncated_in_messages) {
  const std::string big(500000, 'p');
  const std::string e = error_of("bigval", "mission: navigate\nworld:\n  reward: " + big + "\n");
  EXPECT_TRUE(contains(e, "world.reward: 'pppp")) << e.substr(0, 200);
  EXPECT_TRUE(contains(e, "... (500000 bytes)' is not one of: standard, paper")) << e.substr(0, 200);
  EXPECT_LT(e.size(), 300u);
  const std::string choice = error_of("bigchoice", "mission: " + big + "\n");
  EXPECT_TRUE(contains(choice, "(500000 bytes)")) << choice.substr(0, 200);
  EXPECT_LT(choice.size(), 300u);
  // YAML allows simple keys of up to 1024 characters.
  const std::string long_key(1000, 'k');
  const std::string key = error_of("bigkey", "mission: navigate\nworld:\n  " + long_key + ": 1\n");
  EXPECT_TRUE(contains(key, "(1006 bytes): unknown key")) << key.substr(0, 200);
  EXPECT_TRUE(contains(key, "unknown key")) << key.substr(0, 200);
  EXPECT_LT(key.size(), 300u);
}

TEST(unit_config_strict, file_over_one_mib_is_refused) {
  const std::string text = "mission: navigate\n# " + std::string(sw::kMaxConfigFileBytes, 'x') + "\n";
  const std::string e = error_of("huge", text);
  EXPECT_TRUE(contains(e, "huge.yaml: more than 1 MiB")) << e.substr(0, 200);
}

TEST(unit_config_strict, counts_are_bounded_by_what_the_messages_carry) {
  EXPECT_EQ(error_of("u128", "mission: navigate\nworld:\n  uavs: 128\n  landmarks: 64\n"), "");
  // The largest navigate mission fits with its landmarks defaulting to its UAVs.
  EXPECT_EQ(error_of("u128d", "mission: navigate\nworld:\n  uavs: 128\n"), "");
  EXPECT_TRUE(contains(error_of("u129", "mission: navigate\nworld:\n  uavs: 129\n"),
                       "world.uavs: value 129 is out of range [1, 128]"));
  EXPECT_TRUE(contains(error_of("l129", "mission: navigate\nworld:\n  landmarks: 129\n"),
                       "world.landmarks: value 129 is out of range [1, 128]"));
  EXPECT_EQ(error_of("u100", "mission: navigate\nworld:\n  uavs: 100\n"), "");
  EXPECT_EQ(error_of("r128", "mission: roundup\nworld:\n  pursuers: 120\n  targets: 8\n"), "");
  EXPECT_TRUE(contains(error_of("r129", "mission: roundup\nworld:\n  pursuers: 120\n  targets: 9\n"),
                       "world.targets: value 9 is out of range [1, 8]"));
  EXPECT_TRUE(contains(error_of("o129", "mission: roundup\nworld:\n  obstacles: 129\n"),
                       "world.obstacles: value 129 is out of range [0, 128]"));
  // validate() enforces the same limits for parameters that come from elsewhere.
  sw::MissionParams p = sw::default_params(sw::Mission::kNavigate);
  p.num_uavs = 1000;
  p.num_landmarks = 3;
  EXPECT_THROW(sw::validate(p), std::invalid_argument);
}

TEST(unit_config_strict, episode_too_long_to_record_is_refused_naming_the_key) {
  // 128 agents x 1,000,001 steps x 64 bytes is about 7.6 GiB: refused, not bad_alloc.
  const std::string e = error_of(
      "long", "mission: navigate\nworld:\n  uavs: 128\n  landmarks: 64\n  episode_length: 1000000\n");
  EXPECT_TRUE(contains(e, "long.yaml:5: world.episode_length: 1000000 steps of 128 agents need "
                          "about 7812 MiB")) << e;
  EXPECT_TRUE(contains(e, "1 GiB")) << e;
  // The same length with 3 UAVs fits.
  EXPECT_EQ(error_of("long3", "mission: navigate\nworld:\n  episode_length: 1000000\n"), "");
}

TEST(unit_config_strict, mission_yaml_reads_back_exactly) {
  for (sw::Mission m : {sw::Mission::kNavigate, sw::Mission::kRoundup}) {
    sw::MissionParams p = sw::default_params(m);
    p.num_uavs = 5;
    p.dt = 0.1 + 1e-16;  // needs all 17 digits
    p.damping = 1.0 / 3.0;
    p.uav.accel = 3.3;
    p.target.max_speed = 1.2345678901234567;
    p.episode_length = 77;
    p.reward = sw::RewardScheme::kPaper;
    p.reward_margin = 0.3;
    if (m == sw::Mission::kNavigate) p.num_landmarks = 4;
    const std::string text = sw::mission_yaml(p, "line one\nline two");
    EXPECT_EQ(text.rfind("# line one\n# line two\nmission: ", 0), 0u) << text;
    const sw::MissionFile f = sw::load_mission_file(write_temp("regen", text));
    const sw::MissionParams& q = f.params;
    EXPECT_EQ(q.mission, p.mission);
    EXPECT_EQ(q.num_uavs, p.num_uavs);
    EXPECT_EQ(sw::num_fixed(q), sw::num_fixed(p));
    EXPECT_EQ(q.num_targets, p.num_targets);
    EXPECT_EQ(q.dt, p.dt);
    EXPECT_EQ(q.damping, p.damping);
    EXPECT_EQ(q.uav.accel, p.uav.accel);
    EXPECT_EQ(q.uav.size, p.uav.size);
    if (m == sw::Mission::kRoundup) {
      EXPECT_EQ(q.target.max_speed, p.target.max_speed);
    }
    EXPECT_EQ(q.episode_length, 77);
    EXPECT_EQ(q.reward, sw::RewardScheme::kPaper);
    EXPECT_EQ(q.reward_margin, 0.3);
    EXPECT_EQ(q.contact_margin, p.contact_margin);
    EXPECT_EQ(q.agent_spawn, p.agent_spawn);
  }
}
