#include "ctl_deploy.hpp"

#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>

#include "swarm/deploy/deploy.hpp"
#include "swarm/policy/actor.hpp"

namespace swarm::ctl {

namespace fdds = eprosima::fastdds::dds;
namespace fs = std::filesystem;
using TopicId = dds::Participant::TopicId;
using Clock = std::chrono::steady_clock;

namespace {

struct Target {
  std::string path;
  std::vector<std::uint8_t> data;
  std::string checksum;
  enum class State { kSent, kActive, kStaged, kRefused } state = State::kSent;
  std::string detail;
  double seconds = 0.0;
};

std::string model_file(const std::string& dir, int uav) {
  return (fs::path(dir) / ("agent" + std::to_string(uav) + ".actor")).string();
}

}  // namespace

int deploy_models(dds::Participant& p, const DeployRequest& r) {
  std::map<int, Target> targets;
  for (int uav = 0; uav < 128; ++uav) {
    if (r.uav >= 0 && uav != r.uav) continue;
    const std::string path = model_file(r.models_dir, uav);
    std::error_code ec;
    if (!fs::exists(path, ec)) {
      if (r.uav >= 0) throw deploy::DeployError(path + ": no such model file for uav " +
                                                std::to_string(uav));
      continue;
    }
    Target t;
    t.path = path;
    t.data = deploy::read_model_file(path);
    policy::decode_actor(t.data, path);  // a broken file is the operator's error, said here
    t.checksum = policy::actor_checksum(t.data);
    targets.emplace(uav, std::move(t));
  }
  if (targets.empty()) {
    throw deploy::DeployError(r.models_dir + ": no agent<i>.actor model files");
  }
  const deploy::SecretKey key = deploy::read_secret_key(r.key_file);

  fdds::DataWriter* w = p.writer(TopicId::kDeploy, dds::kDeployWriterProfile);
  fdds::DataReader* status = p.reader(TopicId::kAgentStatus, dds::kStatusReaderProfile);
  const Clock::time_point t0 = Clock::now();
  for (auto& [uav, t] : targets) {
    msg::ModelDeploy m;
    m.stamp_ns(static_cast<std::uint64_t>(t0.time_since_epoch().count()));
    m.uav_id(static_cast<std::uint16_t>(uav));
    m.model_checksum(t.checksum);
    m.data(t.data);
    const deploy::Signature sig = deploy::sign(key, uav, t.checksum, t.data);
    std::copy(sig.begin(), sig.end(), m.signature().begin());
    if (w->write(&m) != true) throw deploy::DeployError("cannot publish the model of uav " +
                                                        std::to_string(uav));
    std::fprintf(stderr, "swarm-ctl: deploying %s (checksum %s, %zu bytes) to uav %d\n",
                 t.path.c_str(), t.checksum.c_str(), t.data.size(), uav);
  }

  // Until every target reports the new model active (or refused it), at most r.timeout.
  const Clock::time_point until =
      t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(r.timeout));
  std::size_t open = targets.size();
  msg::AgentStatus s;
  fdds::SampleInfo info;
  while (open > 0 && Clock::now() < until) {
    status->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 20000000));
    while (status->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      const auto it = targets.find(s.uav_id());
      if (it == targets.end() || it->second.state != Target::State::kSent) continue;
      Target& t = it->second;
      const double after = std::chrono::duration<double>(Clock::now() - t0).count();
      if (s.model_checksum() == t.checksum) {
        t.state = Target::State::kActive;
      } else if (s.detail().find("deploy of " + t.checksum + " staged") == 0) {
        t.state = Target::State::kStaged;  // flying a mission: active from the next one
      } else if (s.detail().find("deploy of " + t.checksum + " refused") == 0) {
        t.state = Target::State::kRefused;
        t.detail = s.detail();
      } else {
        continue;
      }
      t.seconds = after;
      --open;
    }
  }
  int active = 0, staged = 0;
  double last = 0.0;
  for (const auto& [uav, t] : targets) {
    switch (t.state) {
      case Target::State::kActive:
        std::printf("uav%d=active checksum=%s after_s=%.3f\n", uav, t.checksum.c_str(), t.seconds);
        ++active;
        last = std::max(last, t.seconds);
        break;
      case Target::State::kStaged:
        std::printf("uav%d=staged checksum=%s after_s=%.3f (active from its next mission)\n",
                    uav, t.checksum.c_str(), t.seconds);
        ++staged;
        break;
      case Target::State::kRefused:
        std::printf("uav%d=refused checksum=%s detail=%s\n", uav, t.checksum.c_str(),
                    t.detail.c_str());
        break;
      case Target::State::kSent:
        std::printf("uav%d=no_answer checksum=%s\n", uav, t.checksum.c_str());
        break;
    }
  }
  std::printf("deployed=%d/%zu\n", active, targets.size());
  if (active == static_cast<int>(targets.size())) std::printf("deploy_seconds=%.3f\n", last);
  std::fflush(stdout);
  if (active + staged != static_cast<int>(targets.size())) {
    std::fprintf(stderr, "swarm-ctl: %zu of %zu UAVs did not take the new model within %.1f s "
                         "(a UAV flying a mission switches at its end)\n",
                 targets.size() - active - staged, targets.size(), r.timeout);
    return 1;
  }
  return 0;
}

}  // namespace swarm::ctl
