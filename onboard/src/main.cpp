// swarm-onboard: one UAV's policy, acting only on what reaches it over DDS.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

#include "swarm/cli/parse.hpp"
#include "swarm/dds/participant.hpp"
#include "swarm/onboard/onboard_node.hpp"
#include "swarm/process/signals.hpp"

int main(int argc, char** argv) {
  CLI::App app{"swarm-onboard: flies one UAV with a trained actor over DDS"};
  int uav_id = 0;
  std::string model;
  swarm::dds::Options options;
  app.add_option("--uav", uav_id, "UAV id (= agent index in the mission)")
      ->required()
      ->check(CLI::Range(0, 127));
  app.add_option("--model", model, "model file (agent<i>.actor) for this UAV")->required();
  app.add_option("--domain", options.domain, "DDS domain id")->check(CLI::Range(0, 232));
  app.add_option("--qos", options.qos_file, "QoS profile XML (default: see config/qos)");
  app.add_option("--topic-prefix", options.topic_prefix, "topic name prefix (tests)");
  app.add_option("--security", options.keystore,
                 "DDS Security keystore (scripts/swarm-keys; docs/security.md)");
  app.add_option("--identity", options.identity, "identity in the keystore (default: uav<ID>)");
  app.add_flag("--insecure", options.insecure, "allow the multihost profile without security");
  SWARM_CLI_PARSE(app, argc, argv);

  // One shutdown path: a signal sets the stop request, which stops the node once it is
  // attached; the attachment ends before the node is destroyed.
  swarm::process::StopRequest stop;
  swarm::process::SignalWatcher signals([&stop] { stop.request(); });
  try {
    options.qos_file = swarm::dds::find_qos_file(options.qos_file);
    options.name = "swarm-onboard-" + std::to_string(uav_id);
    options.uav_id = uav_id;
    if (options.identity.empty()) options.identity = "uav" + std::to_string(uav_id);
    swarm::onboard::OnboardNode node(options, uav_id);
    const swarm::process::StopRequest::Attachment attached(stop, [&node] { node.stop(); });
    if (stop.requested()) return 0;  // stopped while configuring
    return node.run(model);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swarm-onboard[%d]: error: %s\n", uav_id, e.what());
    return 2;
  }
}
