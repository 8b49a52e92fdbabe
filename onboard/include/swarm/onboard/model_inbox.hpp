// Models deployed over the air to this UAV (swarm-ctl deploy), without DDS: each offer is
// judged in a fixed order (operator key configured, size, Ed25519 signature, checksum,
// decodes as a model, fits the UAV's mission), stored atomically in the model store, and
// kept as the staged model until the DDS adapter switches to it between missions. Any
// failure leaves the flying model and the store as they were (docs/deploy.md).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "swarm/deploy/deploy.hpp"
#include "swarm/onboard/agent.hpp"

namespace swarm::onboard {

class ModelInbox {
 public:
  explicit ModelInbox(int uav_id) : uav_id_(uav_id) {}

  // Accept deployments signed by the operator key in `public_key_file` (swarm-ctl keygen),
  // stored as `store_dir`/agent<id>.actor. Until then every offer is refused. Throws
  // deploy::DeployError naming a bad key file or a missing directory.
  void enable(const std::string& public_key_file, const std::string& store_dir);
  bool enabled() const { return enabled_; }
  // Where an accepted model of this UAV is stored ("" when not enabled).
  std::string store_path() const;

  enum class Result { kRefused, kStaged, kAlreadyActive };
  struct Verdict {
    Result result = Result::kRefused;
    std::string note;  // "deploy of CHECKSUM refused: why" / "... staged" / "... active"
  };
  // Judges a model deployed to this UAV against `current`, the model flying now (and its
  // mission, when it has one). kStaged: stored and staged (replacing an older staged one).
  Verdict offer(const std::string& checksum, const std::vector<std::uint8_t>& data,
                const deploy::Signature& signature, const Agent& current);

  bool has_staged() const { return staged_ != nullptr; }
  // The staged model, for the adapter to fly from its next mission; null when none.
  std::unique_ptr<Agent> take_staged() { return std::move(staged_); }

 private:
  int uav_id_;
  bool enabled_ = false;
  deploy::PublicKey key_{};
  std::string store_dir_;
  std::unique_ptr<Agent> staged_;
};

}  // namespace swarm::onboard
