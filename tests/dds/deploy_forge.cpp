// loopback_deploy_forge: publishes a bad model deployment for the loopback tests, as an
// attacker or a damaged link would: `tampered` (signed, then one byte of the file flipped),
// `unsigned` (a zero signature), `foreign-key` (signed with another key than the
// operator's). Waits until the UAV's status shows it refused it (or --run-for passes).
#include <CLI/CLI.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <chrono>
#include <cstdio>

#include "swarm/cli/parse.hpp"
#include "swarm/deploy/deploy.hpp"
#include "swarm/dds/participant.hpp"
#include "swarm/policy/actor.hpp"

namespace fdds = eprosima::fastdds::dds;
using TopicId = swarm::dds::Participant::TopicId;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
  CLI::App app{"loopback_deploy_forge: publishes a tampered/unsigned model (test helper)"};
  int uav = 0;
  double run_for = 20.0;
  std::string mode, model, key;
  swarm::dds::Options options;
  app.add_option("--mode", mode, "tampered | unsigned | foreign-key")
      ->required()
      ->check(CLI::IsMember({"tampered", "unsigned", "foreign-key"}));
  app.add_option("--uav", uav, "target UAV")->required();
  app.add_option("--model", model, "model file")->required();
  app.add_option("--key", key, "operator secret key (tampered), another key (foreign-key)");
  app.add_option("--domain", options.domain, "DDS domain id");
  app.add_option("--qos", options.qos_file, "QoS profile XML");
  app.add_option("--topic-prefix", options.topic_prefix, "topic name prefix");
  app.add_option("--security", options.keystore, "keystore (uses its operator identity)");
  app.add_option("--run-for", run_for, "s before giving up");
  std::uint64_t version = 1;
  app.add_option("--version", version, "deploy version signed and sent");
  SWARM_CLI_PARSE(app, argc, argv);
  try {
    options.qos_file = swarm::dds::find_qos_file(options.qos_file);
    options.identity = "operator";
    options.name = "loopback_deploy_forge";
    std::vector<std::uint8_t> data = swarm::deploy::read_model_file(model);
    const std::string checksum = swarm::policy::actor_checksum(data);
    swarm::deploy::Signature sig{};
    if (mode != "unsigned") sig = swarm::deploy::sign(swarm::deploy::read_secret_key(key), uav,
                                                     version, checksum, data);
    if (mode == "tampered") data[data.size() / 2] ^= 0x01;  // after signing

    swarm::dds::Participant p(options);
    auto* w = p.writer(TopicId::kDeploy, swarm::dds::kDeployWriterProfile);
    auto* status = p.reader(TopicId::kAgentStatus, swarm::dds::kStatusReaderProfile);
    swarm::msg::ModelDeploy m;
    m.uav_id(static_cast<std::uint16_t>(uav));
    m.version(version);
    m.model_checksum(checksum);
    m.data(data);
    std::copy(sig.begin(), sig.end(), m.signature().begin());
    if (!w->write(&m)) {  // Fast DDS 2.9: write(void*) returns bool
      std::fprintf(stderr, "loopback_deploy_forge: error: write failed\n");
      return 2;
    }
    const auto until = Clock::now() + std::chrono::duration<double>(run_for);
    swarm::msg::AgentStatus s;
    fdds::SampleInfo info;
    while (Clock::now() < until) {
      status->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 20000000));  // 20 ms
      while (status->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data || s.uav_id() != uav) continue;
        if (s.detail().to_string().rfind("deploy of " + checksum + " refused", 0) == 0) {
          std::printf("refused=%s\n", s.detail().c_str());
          return 0;
        }
        if (s.model_checksum().to_string() == checksum) {
          std::printf("accepted=%s\n", checksum.c_str());
          return 1;
        }
      }
    }
    std::printf("no_answer\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "loopback_deploy_forge: error: %s\n", e.what());
    return 2;
  }
}
