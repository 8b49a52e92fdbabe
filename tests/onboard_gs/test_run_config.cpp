// The ground station's `run:` section: steps that cannot be recorded are refused up front.
#include <gtest/gtest.h>

#include <string>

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
