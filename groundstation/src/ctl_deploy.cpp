#include "ctl_deploy.hpp"

#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>

#include "swarm/deploy/deploy.hpp"
#include "swarm/link/validate.hpp"
#include "swarm/policy/actor.hpp"
#include "swarm/world/limits.hpp"

namespace swarm::ctl {

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using TopicId = dds::Participant::TopicId;

struct Target {
  int uav = 0;
  std::string path, checksum;
  std::vector<std::uint8_t> data;
  std::string answer;  // "" until answered: active | staged | refused: why
  double active_s = -1.0;
};

std::vector<int> uavs_in(const std::string& dir) {
  std::vector<int> out;
  for (int i = 0; i < world::kMaxAgents; ++i) {
    std::error_code ec;
    if (fs::is_regular_file(policy::model_path(dir, i), ec)) out.push_back(i);
  }
  return out;
}

}  // namespace

int deploy_models(dds::Participant& p, const DeployRequest& request) {
  const std::vector<int> uavs = request.uav >= 0 ? std::vector<int>{request.uav}
                                                 : uavs_in(request.models_dir);
  if (uavs.empty()) {
    throw std::runtime_error(request.models_dir + ": no agent<i>.actor model files");
  }
  const deploy::SecretKey key = deploy::read_secret_key(request.key_file);
  std::vector<Target> targets;
  for (int uav : uavs) {
    Target t;
    t.uav = uav;
    t.path = policy::model_path(request.models_dir, uav);
    t.data = deploy::read_model_file(t.path);
    policy::decode_actor(t.data, t.path);  // refuse a bad file here, not on the UAV
    t.checksum = policy::actor_checksum(t.data);
    targets.push_back(std::move(t));
  }

  fdds::DataReader* status = p.reader(TopicId::kAgentStatus, dds::kStatusReaderProfile);
  fdds::DataWriter* writer = p.writer(TopicId::kDeploy, dds::kDeployWriterProfile);
  const Clock::time_point t0 = Clock::now();
  for (const Target& t : targets) {
    msg::ModelDeploy m;
    m.stamp_ns(static_cast<std::uint64_t>(
        std::chrono::duration_cast<std::chrono::nanoseconds>(t0.time_since_epoch()).count()));
    m.uav_id(static_cast<std::uint16_t>(t.uav));
    m.version(request.version);
    m.model_checksum(t.checksum);
    m.data(t.data);
    const deploy::Signature sig = deploy::sign(key, t.uav, request.version, t.checksum, t.data);
    std::copy(sig.begin(), sig.end(), m.signature().begin());
    if (!writer->write(&m)) {  // Fast DDS 2.9: write(void*) returns bool
      throw std::runtime_error("cannot publish the model of uav " + std::to_string(t.uav));
    }
    std::fprintf(stderr, "swarm-ctl: sent %s (%zu bytes, checksum %s, version %llu) to uav %d\n",
                 t.path.c_str(), t.data.size(), t.checksum.c_str(),
                 static_cast<unsigned long long>(request.version), t.uav);
  }

  // Transient-local: a UAV that starts while this waits still gets its model.
  const Clock::time_point until =
      t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(request.timeout));
  msg::AgentStatus sample;
  link::AgentStatusMsg s;
  fdds::SampleInfo info;
  std::size_t answered = 0;
  std::set<int> heard;  // UAVs whose status reached us: running, but maybe without a key
  while (answered < targets.size() && Clock::now() < until) {
    status->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 20000000));
    while (status->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      try {
        dds::from_msg(sample, s);  // untrusted: an unknown enum value throws
      } catch (const std::exception&) {
        continue;
      }
      if (link::check(s)) continue;
      heard.insert(s.uav_id);
      for (Target& t : targets) {
        if (t.uav != s.uav_id || !t.answer.empty()) continue;
        const std::string note = "deploy of " + t.checksum + " ";
        if (s.model_checksum == t.checksum) {
          t.answer = "active";
          t.active_s = std::chrono::duration<double>(Clock::now() - t0).count();
        } else if (s.detail.rfind(note + "staged", 0) == 0) {
          t.answer = "staged";
        } else if (s.detail.rfind(note + "refused", 0) == 0) {
          t.answer = "refused" + s.detail.substr(note.size() + 7);
        }
        if (!t.answer.empty()) ++answered;
      }
    }
  }
  int active = 0, staged = 0;
  double last_active = 0.0;
  for (const Target& t : targets) {
    std::printf("uav%d=%s\n", t.uav, t.answer.empty() ? "no answer" : t.answer.c_str());
    active += t.answer == "active" ? 1 : 0;
    staged += t.answer == "staged" ? 1 : 0;
    last_active = std::max(last_active, t.active_s);
  }
  std::printf("deployed=%d/%zu\nstaged=%d\n", active, targets.size(), staged);
  if (active > 0) std::printf("deploy_seconds=%.3f\n", last_active);
  if (answered < targets.size()) {
    std::fprintf(stderr, "swarm-ctl: %zu of %zu UAVs did not answer within %.1f s on DDS domain %d\n",
                 targets.size() - answered, targets.size(), request.timeout, request.domain);
    std::string silent, running;  // UAV ids: no status at all; a status but no answer
    for (const Target& t : targets) {
      if (!t.answer.empty()) continue;
      std::string& list = heard.count(t.uav) != 0 ? running : silent;
      list += (list.empty() ? "" : ", ") + std::to_string(t.uav);
    }
    if (!running.empty()) {
      std::fprintf(stderr, "swarm-ctl: uav %s sent status on domain %d but did not answer the deploy\n",
                   running.c_str(), request.domain);
    }
    if (!silent.empty()) {
      // keygen writes PREFIX.key and PREFIX.pub: the UAVs need the .pub beside this key.
      const std::string& k = request.key_file;
      const bool pair = k.size() > 4 && k.compare(k.size() - 4, 4, ".key") == 0;
      const std::string pub = pair ? k.substr(0, k.size() - 4) + ".pub" : "the .pub of " + k;
      std::fprintf(stderr,
                   "swarm-ctl: no status from uav %s on domain %d: is each one's swarm-onboard running with "
                   "--domain %d --operator-key %s --model-store DIR? (docs/deploy.md)\n",
                   silent.c_str(), request.domain, request.domain, pub.c_str());
    }
  }
  return active + staged == static_cast<int>(targets.size()) ? 0 : 1;
}

}  // namespace swarm::ctl
