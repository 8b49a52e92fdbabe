// swarm-onboard: one UAV's policy, acting only on what reaches it over DDS.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <memory>

#include "swarm/dds/participant.hpp"
#include "swarm/link/signals.hpp"
#include "swarm/onboard/onboard_node.hpp"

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
  CLI11_PARSE(app, argc, argv);

  std::unique_ptr<swarm::onboard::OnboardNode> node;
  swarm::link::SignalWatcher signals([&node] {
    if (node) node->stop();
  });
  try {
    options.qos_file = swarm::dds::find_qos_file(options.qos_file);
    options.name = "swarm-onboard-" + std::to_string(uav_id);
    node = std::make_unique<swarm::onboard::OnboardNode>(options, uav_id);
    if (signals.received()) return 0;  // stopped while configuring
    return node->run(model);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swarm-onboard[%d]: error: %s\n", uav_id, e.what());
    return 2;
  }
}
