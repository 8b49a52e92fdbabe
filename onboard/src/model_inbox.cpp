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
  enabled_ = true;
}

std::string ModelInbox::store_path() const {
  if (!enabled_) return "";
  return policy::model_path(store_dir_, uav_id_);
}

ModelInbox::Verdict ModelInbox::offer(const std::string& checksum,
                                      const std::vector<std::uint8_t>& data,
                                      const deploy::Signature& signature, const Agent& current) {
  // Validated first: the note goes into status details and logs, the checksum is untrusted.
  if (std::string why = deploy::checksum_format_refusal(checksum); !why.empty()) {
    return Verdict{Result::kRefused, "deploy refused: " + why};
  }
  const std::string what = "deploy of " + checksum;
  const auto refused = [&what](const std::string& why) {
    return Verdict{Result::kRefused, what + " refused: " + why};
  };
  if (!enabled_) return refused("this UAV takes no deployments (no --operator-key)");
  if (std::string why = deploy::check(key_, uav_id_, checksum, data, signature); !why.empty()) {
    return refused(why);
  }
  if (checksum == current.checksum()) return Verdict{Result::kAlreadyActive, what + " active"};
  if (staged_ && staged_->checksum() == checksum) return Verdict{Result::kStaged, what + " staged"};
  std::unique_ptr<Agent> fresh;
  try {
    fresh = std::make_unique<Agent>(uav_id_, data, "deployed model " + checksum);
  } catch (const std::exception& e) {
    return refused(e.what());
  }
  // The fit to the mission this UAV has (flying or last flown), else to the model it flies.
  const std::string why =
      current.has_mission() ? fresh->fit(current.mission()) : fresh->fits_like(current);
  if (!why.empty()) return refused("does not fit: " + why);
  try {
    deploy::store_atomically(store_path(), data);
  } catch (const std::exception& e) {
    return refused(e.what());
  }
  staged_ = std::move(fresh);
  return Verdict{Result::kStaged, what + " staged"};
}

}  // namespace swarm::onboard
