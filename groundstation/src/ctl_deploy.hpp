// swarm-ctl deploy: signs the model files of a directory with the operator's Ed25519 key
// and publishes them over DDS (ModelDeploy, one instance per UAV), then waits until each
// UAV reports the new model active (its status carries the checksum) or refused.
#pragma once

#include <string>

#include "swarm/dds/participant.hpp"

namespace swarm::ctl {

struct DeployRequest {
  std::string models_dir;  // agent<i>.actor files
  int uav = -1;            // only this UAV (-1: every file of the directory)
  std::string key_file;    // operator secret key (swarm-ctl keygen)
  double timeout = 10.0;   // s
};

// Prints one line per UAV and deploy_seconds; returns 0 when every UAV took its model,
// 1 otherwise. Throws deploy::DeployError / policy::ModelError on a bad file or key.
int deploy_models(dds::Participant& p, const DeployRequest& r);

}  // namespace swarm::ctl
