// swarm-ctl deploy: signs model files with the operator's Ed25519 key and publishes them
// over DDS (topic model_deploy, one keyed instance per UAV), then waits until each UAV's
// status says it took the model (active, or staged for its next mission) or refused it.
#pragma once

#include <cstdint>
#include <string>

#include "swarm/dds/participant.hpp"

namespace swarm::ctl {

struct DeployRequest {
  std::string models_dir;  // DIR/agent<i>.actor goes to UAV i
  int uav = -1;            // only this UAV (-1: every agent<i>.actor in the directory)
  std::string key_file;    // operator secret key (swarm-ctl keygen)
  std::uint64_t version = 0;  // signed deploy version (>= 1), the same for every target
  double timeout = 5.0;    // s to wait for every UAV's answer
  int domain = 0;          // the DDS domain, named when a UAV does not answer
};

// Prints uav<i>=active|staged|refused: why|no answer, deployed=N/M, staged=K and
// deploy_seconds (from the first write to the last UAV reporting the model active).
// Returns 0 when every target took its model (active or staged), 1 otherwise. Throws on a
// bad directory, model or key file (the message names the file).
int deploy_models(dds::Participant& p, const DeployRequest& request);

}  // namespace swarm::ctl
