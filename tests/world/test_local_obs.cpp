// The local observation (world::Observation kLocal, issue 19): own velocity and position,
// the k nearest UAVs and m nearest landmarks within range, sorted, with presence flags.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>
#include <unistd.h>

#include "swarm/world/config.hpp"
#include "swarm/world/world.hpp"

namespace sw = swarm::world;

namespace {

sw::MissionParams local(int n, int k, int m, double range) {
  sw::MissionParams p = sw::default_params(sw::Mission::kNavigate);
  p.num_uavs = n;
  p.num_landmarks = n;
  p.observation = {sw::ObservationKind::kLocal, k, m, range};
  return p;
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "swarm_obs_" + std::to_string(::getpid()) + "_" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& text) {
  try {
    sw::load_mission_file(write_temp("err", text));
  } catch (const sw::ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(LocalObservation, SizeDoesNotDependOnN) {
  for (int n : {1, 3, 6, 30, 128}) {
    const sw::MissionParams p = local(n, 5, 6, 3.0);
    EXPECT_EQ(sw::obs_dim(p, 0), 4 + 5 * 5 + 3 * 6) << n;
    EXPECT_EQ(sw::obs_layout(p, n - 1), "v2,p2,neighbours5x5,landmarks6x3");
  }
}

TEST(LocalObservation, SortedByDistanceWithPresenceAndPadding) {
  sw::MissionParams p = local(4, 3, 2, 1.5);
  p.num_landmarks = 3;
  // UAV 0 at the origin; UAV 2 nearest, then UAV 1; UAV 3 beyond the range.
  const std::vector<sw::Vec2> pos{{0, 0}, {0.8, 0}, {0, -0.3}, {2.0, 0}};
  const std::vector<sw::Vec2> vel{{0.1, 0.2}, {1, 0}, {0, 1}, {5, 5}};
  const std::vector<sw::Vec2> lm{{1.0, 1.0}, {-0.2, 0.0}, {0.0, 1.6}};
  std::vector<float> o(static_cast<std::size_t>(sw::obs_dim(p, 0)), -9.0f);
  sw::observe(p, 0, sw::AgentsView{pos.data(), vel.data(), lm.data()}, o.data());
  const std::vector<float> want{
      0.1f, 0.2f, 0.0f, 0.0f,                    // own v, own p
      1.0f, 0.0f, -0.3f, -0.1f, 0.8f,            // UAV 2: dp, dv
      1.0f, 0.8f, 0.0f, 0.9f, -0.2f,             // UAV 1
      0.0f, 0.0f, 0.0f, 0.0f, 0.0f,              // UAV 3 is 2 m away: beyond 1.5 m, padding
      1.0f, -0.2f, 0.0f,                         // landmark 1 (0.2 m)
      1.0f, 1.0f, 1.0f};                         // landmark 0 (1.41 m); landmark 2 at 1.6 m left out
  ASSERT_EQ(o.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_FLOAT_EQ(o[i], want[i]) << "float " << i;
}

TEST(LocalObservation, TiesKeepTheLowerIndexAndFewerThanKArePadding) {
  sw::MissionParams p = local(3, 4, 1, 10.0);
  const std::vector<sw::Vec2> pos{{0, 0}, {-1, 0}, {1, 0}};  // UAVs 1 and 2 equally far
  const std::vector<sw::Vec2> vel(3);
  const std::vector<sw::Vec2> lm{{0, 2}, {0, -2}, {3, 0}};
  std::vector<float> o(static_cast<std::size_t>(sw::obs_dim(p, 0)));
  sw::observe(p, 0, sw::AgentsView{pos.data(), vel.data(), lm.data()}, o.data());
  EXPECT_FLOAT_EQ(o[4], 1.0f);
  EXPECT_FLOAT_EQ(o[5], -1.0f);  // UAV 1 first
  EXPECT_FLOAT_EQ(o[9], 1.0f);
  EXPECT_FLOAT_EQ(o[10], 1.0f);  // then UAV 2
  for (int i = 14; i < 24; ++i) EXPECT_EQ(o[static_cast<std::size_t>(i)], 0.0f) << i;  // slots 3, 4: nobody
  EXPECT_FLOAT_EQ(o[24], 1.0f);
  EXPECT_FLOAT_EQ(o[26], 2.0f);  // landmark 0 before landmark 1 (tie)
}

TEST(LocalObservation, MissionFileSectionAndItsErrors) {
  const std::string head = "mission: navigate\nworld: {uavs: 12, landmarks: 12}\n";
  const sw::MissionFile m = sw::load_mission_file(
      write_temp("ok", head + "observation: {kind: local, neighbours: 5, landmarks: 6, range: 3.0}\n"));
  EXPECT_EQ(m.params.observation, (sw::Observation{sw::ObservationKind::kLocal, 5, 6, 3.0}));
  EXPECT_EQ(sw::to_string(m.params.observation), "local neighbours=5 landmarks=6 range=3");
  EXPECT_EQ(sw::load_mission_file(write_temp("none", head)).params.observation.kind, sw::ObservationKind::kFull);
  EXPECT_NE(error_of(head + "observation: {kind: local, neighbours: 5, range: 3}\n").find("observation.landmarks: missing"),
            std::string::npos);
  EXPECT_NE(error_of(head + "observation: {kind: local, neighbours: 17, landmarks: 6, range: 3}\n")
                .find("observation.neighbours"),
            std::string::npos);
  EXPECT_NE(error_of(head + "observation: {kind: local, neighbours: 5, landmarks: 6, range: .nan}\n")
                .find("observation.range"),
            std::string::npos);
  EXPECT_NE(error_of(head + "observation: {kind: full, range: 3}\n").find("only for kind: local"), std::string::npos);
  EXPECT_NE(error_of(head + "observation: {kind: near}\n").find("observation.kind"), std::string::npos);
  EXPECT_NE(error_of("mission: roundup\nobservation: {kind: local, neighbours: 2, landmarks: 2, range: 1}\n")
                .find("observation"),
            std::string::npos);
}

TEST(LocalObservation, MissionYamlReadsBackTheSameObservation) {
  sw::MissionParams p = local(30, 5, 6, 3.0);
  p.agent_spawn = p.landmark_spawn = std::sqrt(10.0);
  const sw::MissionFile back = sw::load_mission_file(write_temp("yaml", sw::mission_yaml(p, "test")));
  EXPECT_EQ(back.params.observation, p.observation);
  EXPECT_EQ(back.params.agent_spawn, p.agent_spawn);
  // The full observation writes no section: model files trained before it are unchanged.
  EXPECT_EQ(sw::mission_yaml(sw::default_params(sw::Mission::kNavigate), "x").find("observation"), std::string::npos);
}
