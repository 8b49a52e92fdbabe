// The ground station's `run:` section: steps that cannot be recorded are refused up front.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "swarm/groundstation/run_config.hpp"

namespace sg = swarm::groundstation;

TEST(RunConfig, StepsTooLongToRecordAreRefusedNamingTheKey) {
  const YAML::Node run = YAML::Load("steps: 1000000\n");
  EXPECT_EQ(sg::parse_run(run, "m.yaml", 3).steps, 1000000);  // 3 agents fit in 1 GiB
  try {
    sg::parse_run(run, "m.yaml", 128);
    FAIL() << "128 agents x 10^6 steps accepted";
  } catch (const swarm::world::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("m.yaml:1: run.steps: 1000000 steps of 128 agents need about 7812 MiB"),
              std::string::npos)
        << what;
  }
  EXPECT_THROW(sg::parse_run(YAML::Load("steps: ~\n"), "m.yaml", 3), swarm::world::ConfigError);
}

TEST(RunConfig, ModelChecksumsAreHexOnePerUavOrEmpty) {
  const sg::RunConfig c =
      sg::parse_run(YAML::Load("model_checksums: [960edad888e21bf7, \"\"]\n"), "m.yaml", 3);
  EXPECT_EQ(c.model_checksums, (std::vector<std::string>{"960edad888e21bf7", ""}));
  for (const char* bad : {"model_checksums: [960EDAD888E21BF7]\n", "model_checksums: [abc]\n",
                          "model_checksums: 960edad888e21bf7\n",
                          "model_checksums: [\"\", \"\", \"\", \"\"]\n"}) {
    try {
      sg::parse_run(YAML::Load(bad), "m.yaml", 3);
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const swarm::world::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("model_checksums"), std::string::npos) << e.what();
    }
  }
}
