// swarm-onboard: one UAV's policy, acting only on what reaches it over DDS.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <filesystem>

#include "swarm/cli/parse.hpp"
#include "swarm/dds/participant.hpp"
#include "swarm/onboard/onboard_node.hpp"
#include "swarm/policy/actor.hpp"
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
  std::string operator_key, store;
  app.add_option("--operator-key", operator_key,
                 "operator public key (swarm-ctl keygen): accept models deployed over the air "
                 "signed with it (docs/deploy.md)")
      ->check(CLI::ExistingFile);
  app.add_option("--model-store", store,
                 "directory where deployed models are stored (agent<ID>.actor); a model "
                 "stored there is flown instead of --model when the process starts")
      ->check(CLI::ExistingDirectory);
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
    if (operator_key.empty() != store.empty()) {
      std::fprintf(stderr, "swarm-onboard: --operator-key and --model-store go together\n");
      return 2;
    }
    swarm::onboard::OnboardNode node(options, uav_id);
    if (!store.empty()) {
      node.enable_deploy(operator_key, store);
      // A model deployed before a restart: verified when it was stored, checked again now.
      const std::string stored = swarm::policy::model_path(store, uav_id);
      std::error_code ec;
      if (std::filesystem::exists(stored, ec)) {
        try {
          swarm::policy::load_actor(stored);
          std::fprintf(stderr, "swarm-onboard[%d]: flying the deployed model %s instead of %s\n",
                       uav_id, stored.c_str(), model.c_str());
          model = stored;
        } catch (const std::exception& e) {
          std::fprintf(stderr, "swarm-onboard[%d]: warning: ignoring the stored model: %s\n",
                       uav_id, e.what());
        }
      }
    }
    const swarm::process::StopRequest::Attachment attached(stop, [&node] { node.stop(); });
    if (stop.requested()) return 0;  // stopped while configuring
    return node.run(model);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swarm-onboard[%d]: error: %s\n", uav_id, e.what());
    return 2;
  }
}
