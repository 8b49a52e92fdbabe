#include "swarm/onboard/model_inbox.hpp"

#include <filesystem>

namespace swarm::onboard {

void ModelInbox::enable(const std::string& public_key_file, const std::string& store_dir) {
  key_ = deploy::read_public_key(public_key_file);
  std::error_code ec;
  if (!std::filesystem::is_directory(store_dir, ec)) {
    throw deploy::DeployError(store_dir + ": model store directory not found");
  }
  store_dir_ = store_dir;
  const std::uint64_t highest = deploy::read_version(version_path());
  std::lock_guard<std::mutex> lock(mutex_);
  highest_ = highest;
  enabled_ = true;
}

std::string ModelInbox::store_path() const {
  if (store_dir_.empty()) return "";
  return policy::model_path(store_dir_, uav_id_);
}

std::string ModelInbox::version_path() const {
  if (store_dir_.empty()) return "";
  return (std::filesystem::path(store_dir_) / ("agent" + std::to_string(uav_id_) + ".version"))
      .string();
}

std::uint64_t ModelInbox::highest_version() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return highest_;
}

void ModelInbox::set_flying(const Agent& current) {
  std::lock_guard<std::mutex> lock(mutex_);
  flying_.checksum = current.checksum();
  flying_.shape = current.shape();
  flying_.has_mission = current.has_mission();
  if (current.has_mission()) flying_.mission = current.mission();
}

bool ModelInbox::has_staged() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return staged_ != nullptr;
}

std::unique_ptr<Agent> ModelInbox::take_staged() {
  std::lock_guard<std::mutex> lock(mutex_);
  staged_version_ = 0;
  return std::move(staged_);
}

ModelInbox::Verdict ModelInbox::offer(const std::string& checksum, std::uint64_t version,
                                      const std::vector<std::uint8_t>& data,
                                      const deploy::Signature& signature) {
  // Validated first: the note goes into status details and logs, the checksum is untrusted.
  if (std::string why = deploy::checksum_format_refusal(checksum); !why.empty()) {
    return Verdict{Result::kRefused, "deploy refused: " + why};
  }
  const std::string what = "deploy of " + checksum;
  const auto refused = [&what](const std::string& why) {
    return Verdict{Result::kRefused, what + " refused: " + why};
  };
  if (!enabled_) return refused("this UAV takes no deployments (no --operator-key)");
  if (std::string why = deploy::check(key_, uav_id_, version, checksum, data, signature);
      !why.empty()) {
    return refused(why);
  }
  const std::lock_guard<std::mutex> one_offer(offer_mutex_);
  Flying flying;
  std::uint64_t highest = 0;
  bool staged_same = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    flying = flying_;
    highest = highest_;
    staged_same = staged_ && staged_->checksum() == checksum && staged_version_ == version;
  }
  if (version <= highest) {
    // The same deployment again (a transient-local writer sends it again after a rematch).
    if (version == highest && checksum == flying.checksum) {
      return Verdict{Result::kAlreadyActive, what + " active"};
    }
    if (staged_same) return Verdict{Result::kStaged, what + " staged"};
    return refused("version " + std::to_string(version) + " is not above " +
                   std::to_string(highest) +
                   ", the highest this UAV has accepted (an older deployment replayed? a "
                   "rollback is a new deploy with a higher --version)");
  }
  std::unique_ptr<Agent> fresh;
  if (checksum != flying.checksum) {
    try {
      fresh = std::make_unique<Agent>(uav_id_, data, "deployed model " + checksum);
    } catch (const std::exception& e) {
      return refused(e.what());
    }
    // The fit to the mission this UAV has (flying or last flown), else to the model it flies.
    std::string why =
        flying.has_mission ? fresh->fit(flying.mission) : fresh->fits_like(flying.shape);
    // A per-UAV actor is trained for one agent index: another UAV's is refused.
    if (why.empty() && flying.has_mission) why = fresh->index_refusal(flying.mission);
    if (!why.empty()) return refused("does not fit: " + why);
  }
  try {
    // The version first: a crash before the model is renamed into place leaves the old
    // model under the new version, which refuses more (the operator deploys again), never
    // less.
    deploy::write_version(version_path(), version);
    deploy::store_atomically(store_path(), data);
  } catch (const std::exception& e) {
    return refused(e.what());
  }
  std::lock_guard<std::mutex> lock(mutex_);
  highest_ = version;
  staged_ = std::move(fresh);  // null when it is the model flying: nothing to switch to
  staged_version_ = staged_ ? version : 0;
  return Verdict{staged_ ? Result::kStaged : Result::kAlreadyActive,
                 what + (staged_ ? " staged" : " active")};
}

}  // namespace swarm::onboard
