// swarm-onboard: one UAV's policy, acting only on what reaches it over DDS. One process
// per UAV is the deployment; `--uav 0-9` hosts several UAVs in one process for large
// simulations, each with its own readers, writers, liveliness and failure.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "swarm/cli/parse.hpp"
#include "swarm/dds/participant.hpp"
#include "swarm/onboard/onboard_node.hpp"
#include "swarm/onboard/uav_list.hpp"
#include "swarm/policy/actor.hpp"
#include "swarm/policy/model_set.hpp"
#include "swarm/process/realtime.hpp"
#include "swarm/process/signals.hpp"

namespace fs = std::filesystem;

namespace {

// One hosted UAV: its node, its model, and how its flight ended.
struct Uav {
  int id = 0;
  std::string model;
  std::unique_ptr<swarm::onboard::OnboardNode> node;
  int status = 0;  // 0 stopped, 2 could not start (model), 3 failed while flying
};

// The model file of each UAV: one --model per UAV (in the order of their ids), or one
// directory holding agent<i>.actor for every hosted UAV i, or shared.actor for them all (or
// one file for one UAV, or one shared actor for them all).
std::vector<std::string> model_files(const std::vector<std::string>& given,
                                     const std::vector<int>& ids) {
  std::error_code ec;
  if (given.size() == 1 && fs::is_directory(given[0], ec)) {
    std::string shared;
    try {
      shared = swarm::policy::shared_model_in(given[0]);
    } catch (const swarm::policy::ModelError& e) {
      throw CLI::ValidationError("--model", e.what());
    }
    std::vector<std::string> out;
    for (int id : ids) out.push_back(shared.empty() ? swarm::policy::model_path(given[0], id) : shared);
    return out;
  }
  if (given.size() == 1 && ids.size() > 1) {
    // One file for several UAVs: only a shared actor flies more than one UAV.
    try {
      const swarm::policy::Actor actor = swarm::policy::load_actor(given[0]);
      if (swarm::policy::is_shared(actor.meta)) return std::vector<std::string>(ids.size(), given[0]);
    } catch (const swarm::policy::ModelError& e) {
      throw CLI::ValidationError("--model", e.what());
    }
  }
  if (given.size() != ids.size()) {
    throw CLI::ValidationError("--model", std::to_string(given.size()) + " model(s) for " +
                                              std::to_string(ids.size()) +
                                              " UAVs: give one file per UAV or one directory");
  }
  return given;
}

// A deployed model stored before a restart replaces the given one (verified when it was
// stored, checked again now).
void prefer_stored_model(Uav& u, const std::string& store) {
  const std::string stored = swarm::policy::model_path(store, u.id);
  std::error_code ec;
  if (!fs::exists(stored, ec)) return;
  try {
    swarm::policy::load_actor(stored);
    std::fprintf(stderr, "swarm-onboard[%d]: flying the deployed model %s instead of %s\n", u.id,
                 stored.c_str(), u.model.c_str());
    u.model = stored;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swarm-onboard[%d]: warning: ignoring the stored model: %s\n", u.id,
                 e.what());
  }
}

// Flies one UAV until stopped. Its failure (an exception out of its node) ends this UAV
// only: its node (readers, writers, liveliness) is destroyed at once and the other UAVs
// of the process fly on.
void fly(Uav& u, std::mutex& nodes) {
  try {
    u.status = u.node->run(u.model);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swarm-onboard[%d]: failed: %s; this UAV stops, the others of this "
                         "process fly on\n", u.id, e.what());
    u.status = 3;
  }
  if (u.status != 0) {
    std::lock_guard<std::mutex> lock(nodes);
    u.node.reset();
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"swarm-onboard: flies one UAV (or several: --uav 0-9) with trained actors over DDS"};
  std::string uav_text;
  std::vector<std::string> models;
  swarm::dds::Options options;
  std::string discovery = "simple";
  app.add_option("--uav", uav_text,
                 "UAV id (= agent index in the mission); several ids (0-9, 0,3,5-7) host "
                 "several UAVs in this process (simulation; one process per UAV is the "
                 "deployment)")
      ->required();
  app.add_option("--model", models,
                 "model file (agent<i>.actor) of each UAV, in the order of the ids, or one "
                 "directory holding agent<i>.actor for every UAV; a shared actor (shared.actor, "
                 "given as its file or its directory) flies every UAV")
      ->required();
  app.add_option("--domain", options.domain, "DDS domain id")
      ->capture_default_str()
      ->check(CLI::Range(0, 232));
  app.add_option("--qos", options.qos_file, "QoS profile XML (default: see config/qos)");
  app.add_option("--topic-prefix", options.topic_prefix, "topic name prefix (tests)");
  app.add_option("--discovery", discovery,
                 "simple | client: simple discovery, or a client of the ground station's "
                 "Discovery Server (swarm-groundstation --discovery server)")
      ->capture_default_str()
      ->check(CLI::IsMember({"simple", "client"}));
  app.add_option("--security", options.keystore,
                 "DDS Security keystore (scripts/swarm-keys; docs/security.md); one UAV only");
  app.add_option("--identity", options.identity, "identity in the keystore (default: uav<ID>)");
  app.add_flag("--insecure", options.insecure, "allow the multihost profile without security");
  std::string operator_key, store;
  app.add_option("--operator-key", operator_key,
                 "operator public key (swarm-ctl keygen): accept models deployed over the air "
                 "signed with it (docs/deploy.md)")
      ->check(CLI::ExistingFile);
  app.add_option("--model-store", store,
                 "directory where deployed models are stored (agent<ID>.actor), created when "
                 "missing; a model stored there is flown instead of --model when the process "
                 "starts");
  int rt_priority = 0;
  app.add_option("--rt-priority", rt_priority,
                 "run under SCHED_FIFO at this priority (1-99; needs root or CAP_SYS_NICE; "
                 "docs/runtime.md)")
      ->check(CLI::Range(swarm::process::kMinRtPriority, swarm::process::kMaxRtPriority));
  std::vector<std::string> failures;
  app.add_option("--inject-failure", failures,
                 "ID@STEP: fault injection for tests: UAV ID fails when it is due to answer "
                 "step STEP (the others of the process fly on)");
  std::vector<int> ids;
  std::vector<std::string> files;
  std::map<int, int> fail_at;
  app.callback([&] {
    try {
      ids = swarm::onboard::parse_uav_list(uav_text);
    } catch (const std::invalid_argument& e) {
      throw CLI::ValidationError(e.what());
    }
    files = model_files(models, ids);
    for (const std::string& f : failures) {
      const auto at = f.find('@');
      try {
        const int id = std::stoi(f.substr(0, at));
        fail_at[id] = std::stoi(f.substr(at + 1));
        if (at == std::string::npos || std::find(ids.begin(), ids.end(), id) == ids.end()) throw 0;
      } catch (...) {
        throw CLI::ValidationError("--inject-failure", "'" + f + "': give ID@STEP of a hosted UAV");
      }
    }
    if (ids.size() > 1 && !options.keystore.empty()) {
      throw CLI::ValidationError("--security", "one UAV per process with DDS Security (each "
                                               "identity's permissions name one UAV)");
    }
    if (operator_key.empty() != store.empty()) {
      throw CLI::ValidationError("--operator-key and --model-store go together");
    }
    if (!store.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(store, ec);
      std::error_code is_dir_ec;
      if (ec || !std::filesystem::is_directory(store, is_dir_ec)) {
        throw CLI::ValidationError("--model-store", store + ": cannot create the directory: " +
                                                        (ec ? ec.message() : "not a directory"));
      }
    }
  });
  SWARM_CLI_PARSE(app, argc, argv);
  const std::string label = swarm::onboard::format_uav_list(ids);
  // Before any thread exists, so that every thread (DDS's too) inherits it.
  if (!swarm::process::apply_rt_priority_option(rt_priority, "swarm-onboard[" + label + "]")) return 2;

  // One shutdown path: a signal sets the stop request, which stops the nodes once they are
  // attached; the attachment ends before the nodes are destroyed.
  swarm::process::StopRequest stop;
  swarm::process::SignalWatcher signals([&stop] { stop.request(); });
  try {
    options.qos_file = swarm::dds::find_qos_file(options.qos_file);
    options.discovery = swarm::dds::discovery_from_string(discovery);
    options.name = "swarm-onboard-" + label;
    options.uav_id = ids.front();
    if (options.identity.empty()) options.identity = "uav" + std::to_string(ids.front());
    swarm::dds::Participant participant(options);
    std::vector<Uav> uavs(ids.size());
    for (std::size_t i = 0; i < ids.size(); ++i) {
      uavs[i].id = ids[i];
      uavs[i].model = files[i];
      uavs[i].node = std::make_unique<swarm::onboard::OnboardNode>(participant, ids[i]);
      if (fail_at.count(ids[i])) uavs[i].node->fail_at_step(fail_at[ids[i]]);
      if (!store.empty()) {
        uavs[i].node->enable_deploy(operator_key, store);
        prefer_stored_model(uavs[i], store);
      }
    }
    std::mutex nodes;  // a failed UAV's node goes while a signal may be stopping the others
    const swarm::process::StopRequest::Attachment attached(stop, [&uavs, &nodes] {
      std::lock_guard<std::mutex> lock(nodes);
      for (Uav& u : uavs) {
        if (u.node) u.node->stop();
      }
    });
    if (stop.requested()) return 0;  // stopped while configuring
    if (uavs.size() == 1) {
      fly(uavs[0], nodes);
    } else {
      std::fprintf(stderr, "swarm-onboard[%s]: hosting %zu UAVs in one process\n", label.c_str(),
                   uavs.size());
      std::vector<std::thread> threads;
      for (Uav& u : uavs) threads.emplace_back(fly, std::ref(u), std::ref(nodes));
      for (std::thread& t : threads) t.join();
    }
    int status = 0;
    for (const Uav& u : uavs) status = std::max(status, u.status);
    return status;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swarm-onboard[%s]: error: %s\n", label.c_str(), e.what());
    return 2;
  }
}
