// Models deployed over the air to this UAV (swarm-ctl deploy), without DDS: each offer is
// judged in a fixed order (checksum form, operator key configured, size, Ed25519 signature
// over uav id, version, checksum and file, checksum, version above the highest accepted,
// decodes as a model, fits the UAV's mission), stored atomically in the model store with
// its version, and kept as the staged model until the DDS adapter switches to it between
// missions. Any failure leaves the flying model and the store as they were (docs/deploy.md).
//
// Threads: offer() does the slow work (signature over up to 256 KiB, decoding, fsync) and
// runs on the adapter's deploy worker, never under the flight loop's lock. The flight loop
// only tells the inbox what it flies (set_flying) and takes a ready, verified model at a
// step boundary (take_staged); both hold the inbox's own lock just to copy or swap.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "swarm/deploy/deploy.hpp"
#include "swarm/link/messages.hpp"
#include "swarm/onboard/agent.hpp"

namespace swarm::onboard {

class ModelInbox {
 public:
  explicit ModelInbox(int uav_id) : uav_id_(uav_id) {}

  // Accept deployments signed by the operator key in `public_key_file` (swarm-ctl keygen),
  // stored as `store_dir`/agent<id>.actor beside the highest version accepted,
  // `store_dir`/agent<id>.version. Until then every offer is refused. Throws
  // deploy::DeployError naming a bad key file, a missing directory or a bad version file.
  void enable(const std::string& public_key_file, const std::string& store_dir);
  bool enabled() const { return enabled_; }
  // Where an accepted model of this UAV is stored ("" when not enabled), and its version.
  std::string store_path() const;
  std::string version_path() const;
  // The highest deploy version accepted (0: none), from the store when enabled.
  std::uint64_t highest_version() const;

  // The model flying now, and its mission when it has one (flying or last flown): what the
  // next offer must fit. The flight loop calls it after loading, accepting a mission and
  // switching models. Copies into storage kept from the last call (no allocation once the
  // mission's size has been seen).
  void set_flying(const Agent& current);

  enum class Result { kRefused, kStaged, kAlreadyActive };
  struct Verdict {
    Result result = Result::kRefused;
    std::string note;  // "deploy of CHECKSUM refused: why" / "... staged" / "... active"
  };
  // Judges a model deployed to this UAV against the model set_flying() last described.
  // kStaged: stored and staged (replacing an older staged one). Offers are serialised.
  Verdict offer(const std::string& checksum, std::uint64_t version,
                const std::vector<std::uint8_t>& data, const deploy::Signature& signature);
  // The same for one thread (tests): set_flying(current), then offer.
  Verdict offer(const std::string& checksum, std::uint64_t version,
                const std::vector<std::uint8_t>& data, const deploy::Signature& signature,
                const Agent& current) {
    set_flying(current);
    return offer(checksum, version, data, signature);
  }

  bool has_staged() const;
  // The staged model, for the adapter to fly from its next mission; null when none.
  std::unique_ptr<Agent> take_staged();

 private:
  struct Flying {
    std::string checksum;
    Agent::Shape shape;
    bool has_mission = false;
    link::MissionInfo mission;
  };

  int uav_id_;
  bool enabled_ = false;
  deploy::PublicKey key_{};
  std::string store_dir_;
  std::mutex offer_mutex_;  // one offer at a time (the store, the version)
  // Held only to copy or swap, never while verifying: the flight loop takes it.
  mutable std::mutex mutex_;
  Flying flying_;
  std::unique_ptr<Agent> staged_;
  std::uint64_t staged_version_ = 0;
  std::uint64_t highest_ = 0;  // the highest version accepted (stored)
};

}  // namespace swarm::onboard
