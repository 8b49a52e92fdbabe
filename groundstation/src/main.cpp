// swarm-groundstation: simulates the world, commands the mission over DDS, and writes
// the results. Exit status: 0 mission succeeded (goal met within the mission's collision
// limits), 1 flown but not succeeded (goal not met, or too many collisions), 2 error (bad
// input, UAVs not ready), 3 aborted (operator or Ctrl-C).
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <thread>

#include "swarm/cli/parse.hpp"
#include "swarm/dds/participant.hpp"
#include "swarm/groundstation/controller.hpp"
#include "swarm/groundstation/gs_node.hpp"
#include "swarm/groundstation/launcher.hpp"
#include "swarm/groundstation/live_map.hpp"
#include "swarm/groundstation/map_server.hpp"
#include "swarm/groundstation/mission_run.hpp"
#include "swarm/groundstation/outputs.hpp"
#include "swarm/groundstation/run_config.hpp"
#include "swarm/process/signals.hpp"
#include "swarm/policy/actor.hpp"
#include "swarm/shield/shield.hpp"
#include "swarm/world/config.hpp"

namespace sg = swarm::groundstation;
namespace fs = std::filesystem;

namespace {

int exit_code(swarm::link::Outcome o) {
  switch (o) {
    case swarm::link::Outcome::kSucceeded: return 0;
    case swarm::link::Outcome::kAborted: return 3;
    default: return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"swarm-groundstation: runs a mission with onboard UAV processes over DDS"};
  std::string mission_file, models_dir, out_dir, mode, shield_mode;
  std::int64_t seed = -1;
  double rate = 0.0, timeout = 0.0;
  bool launch = false;
  swarm::dds::Options options;
  app.add_option("--mission", mission_file, "mission YAML (config/missions/*.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--seed", seed, "episode seed (overrides run.seed)")
      ->check(CLI::Range(std::int64_t{0}, std::int64_t{2147483647}));
  app.add_option("--mode", mode, "lockstep | realtime (overrides run.mode)")
      ->check(CLI::IsMember({"lockstep", "realtime"}));
  app.add_option("--rate", rate, "realtime step rate, Hz (overrides run.rate_hz)")
      ->check(CLI::Range(0.1, 10000.0));
  app.add_option("--shield", shield_mode, "on | off: the collision shield (overrides shield.enabled)")
      ->check(CLI::IsMember({"on", "off"}));
  app.add_flag("--launch-onboard", launch, "start one swarm-onboard per UAV as a child");
  app.add_option("--models", models_dir, "model directory (agent<i>.actor) for --launch-onboard");
  app.add_option("--out", out_dir, "write trajectory.csv, summary.json, trajectory.svg here");
  app.add_option("--domain", options.domain, "DDS domain id")->check(CLI::Range(0, 232));
  app.add_option("--timeout", timeout, "s to wait for every UAV to be ready (run.ready_timeout)")
      ->check(CLI::Range(0.1, 3600.0));
  app.add_option("--qos", options.qos_file, "QoS profile XML (default: see config/qos)");
  app.add_option("--topic-prefix", options.topic_prefix, "topic name prefix (tests)");
  app.add_option("--security", options.keystore,
                 "DDS Security keystore (scripts/swarm-keys; docs/security.md); also given to "
                 "--launch-onboard's UAVs");
  app.add_option("--identity", options.identity,
                 "identity in the keystore (default: groundstation)");
  app.add_flag("--insecure", options.insecure, "allow the multihost profile without security");
  std::string http;
  bool http_any = false;
  double linger = -1.0;
  app.add_option("--http", http,
                 "serve the live map on HOST:PORT (e.g. 127.0.0.1:8080; off by default)");
  app.add_flag("--http-any-address", http_any,
               "allow a --http address other than loopback (the map is then reachable from "
               "the network; commands still need the token)");
  app.add_option("--http-linger", linger,
                 "s the map stays up after the mission (default: until Ctrl-C)")
      ->check(CLI::Range(0.0, 86400.0));
  SWARM_CLI_PARSE(app, argc, argv);

  // One shutdown path: a signal sets the stop request (read by the mission loop) and
  // wakes the node once it is attached; the attachment ends before the node goes.
  swarm::process::StopRequest stop;
  swarm::process::SignalWatcher signals([&stop] { stop.request(); });
  try {
    const swarm::world::MissionFile mf = swarm::world::load_mission_file(mission_file);
    sg::RunConfig config =
        sg::parse_run(mf.run, mission_file, swarm::world::num_agents(mf.params));
    if (seed >= 0) config.seed = static_cast<std::uint64_t>(seed);
    if (!mode.empty()) config.mode = mode == "lockstep" ? sg::Mode::kLockstep : sg::Mode::kRealtime;
    if (rate > 0.0) config.rate_hz = rate;
    if (timeout > 0.0) config.ready_timeout = timeout;
    if (launch && models_dir.empty()) throw std::runtime_error("--launch-onboard needs --models DIR");
    if (!launch && !models_dir.empty()) {
      std::fprintf(stderr, "swarm-groundstation: warning: --models does nothing without "
                           "--launch-onboard (the onboard processes load their own models)\n");
    }
    if (rate > 0.0 && config.mode == sg::Mode::kLockstep) {
      std::fprintf(stderr, "swarm-groundstation: warning: --rate does nothing in lockstep mode "
                           "(add --mode realtime)\n");
    }

    options.qos_file = swarm::dds::find_qos_file(options.qos_file);
    options.name = "swarm-groundstation";
    if (options.identity.empty()) options.identity = "groundstation";
    sg::GsNode node(options);
    const swarm::process::StopRequest::Attachment attached(stop, [&node] { node.wake(); });
    // Unique per run, so UAVs and tools never mix up two runs' samples.
    const auto mission_id = static_cast<std::uint32_t>(
        (static_cast<std::uint32_t>(getpid()) << 12) ^
        static_cast<std::uint32_t>(std::chrono::system_clock::now().time_since_epoch().count()));
    sg::MissionRun run(mf.params, config.seed, mission_id == 0 ? 1 : mission_id, config.steps);
    swarm::shield::Params shield = swarm::shield::parse_params(mf.shield, mission_file);
    if (!shield_mode.empty()) shield.enabled = shield_mode == "on";
    run.set_rules(mf.success, shield);
    std::unique_ptr<sg::LiveMap> map;
    std::unique_ptr<sg::MapServer> server;
    if (!http.empty()) {
      const sg::HttpAddress address = sg::parse_http_address(http);
      if (!sg::is_loopback(address.host) && !http_any) {
        throw std::runtime_error("--http " + http + " is not a loopback address; add "
                                 "--http-any-address to serve the map beyond this host");
      }
      map = std::make_unique<sg::LiveMap>(run, sg::to_string(config.mode), config.rate_hz);
      map->wake = [&node] { node.wake(); };
      const std::string token = sg::make_token();
      server = std::make_unique<sg::MapServer>(*map, address, token);
      std::fprintf(stderr, "swarm-groundstation: live map at %s#token=%s\n", server->url().c_str(),
                   token.c_str());
      std::fprintf(stderr, "swarm-groundstation: operator token %s (the page asks for it to "
                           "abort or replace)\n", token.c_str());
    }

    std::unique_ptr<sg::OnboardLauncher> launcher;
    if (launch) {
      const int n = run.num_agents();
      if (!config.models.empty() && static_cast<int>(config.models.size()) != n) {
        throw std::runtime_error(mission_file + ": run.models lists " +
                                 std::to_string(config.models.size()) + " files for " +
                                 std::to_string(n) + " UAVs");
      }
      std::vector<std::string> common{"--domain", std::to_string(options.domain), "--qos",
                                      options.qos_file, "--topic-prefix", options.topic_prefix};
      if (!options.keystore.empty()) common.insert(common.end(), {"--security", options.keystore});
      if (options.insecure) common.push_back("--insecure");
      launcher = std::make_unique<sg::OnboardLauncher>(
          sg::OnboardLauncher::beside_self("swarm-onboard"), common);
      for (int i = 0; i < n; ++i) {
        const std::string model = config.models.empty()
                                      ? swarm::policy::model_path(models_dir, i)
                                      : (fs::path(models_dir) / config.models[i]).string();
        launcher->launch(i, model);
      }
    }

    std::fprintf(stderr,
                 "swarm-groundstation: mission %s (id %u), %d UAVs, %d steps, %s, seed %llu, "
                 "domain %d, shield %s\n",
                 swarm::world::to_string(run.params().mission), run.mission_id(), run.num_agents(),
                 run.steps(), sg::to_string(config.mode),
                 static_cast<unsigned long long>(config.seed), options.domain,
                 shield.enabled ? "on" : "off");
    const int every = std::max(1, run.steps() / 5);
    const bool navigate = run.params().mission == swarm::world::Mission::kNavigate;
    sg::Hooks hooks;
    int printed = 0;
    hooks.progress = [every, navigate, &printed, &map](const sg::MissionRun& r) {
      if (map) map->publish(r, swarm::link::Outcome::kRunning);
      if (r.step() == printed || (r.step() % every != 0 && !r.finished())) return;
      printed = r.step();
      std::fprintf(stderr, "swarm-groundstation: step %d/%d  R %.3f  %s %d\n", r.step(),
                   r.steps(), r.metrics().R, navigate ? "occupied" : "captures",
                   navigate ? r.metrics().landmarks_occupied : r.metrics().captures);
    };
    const int domain = options.domain;
    if (map) {
      hooks.commands = [&map](std::vector<swarm::link::MissionInfo>& c) { map->take_commands(c); };
    }
    hooks.waiting = [domain, launch, &map, &run](const std::vector<int>& missing, double waited) {
      if (map) map->publish(run, swarm::link::Outcome::kWaiting);
      std::string ids;
      for (int id : missing) ids += (ids.empty() ? "" : ",") + std::to_string(id);
      std::fprintf(stderr, "swarm-groundstation: waiting for UAVs %s on domain %d (%.0f s)...\n",
                   ids.c_str(), domain, waited);
      if (!launch) {
        std::fprintf(stderr, "swarm-groundstation:   hint: start swarm-onboard --uav ID --model "
                             "FILE --domain %d for each, or use --launch-onboard --models DIR\n",
                     domain);
      }
    };
    if (launcher) {
      hooks.health = [&launcher]() -> std::string {
        std::string error;
        for (const auto& [uav, status] : launcher->exited()) {
          error += (error.empty() ? "" : "; ") + std::string("swarm-onboard for uav ") +
                   std::to_string(uav) + " exited with status " + std::to_string(status) +
                   " before the mission started";
        }
        return error;
      };
    }
    const sg::RunResult result = sg::run_mission(run, node, config, stop.flag(), hooks);
    if (launcher) launcher->stop_all(std::chrono::milliseconds(3000));
    if (!result.error.empty()) std::fprintf(stderr, "swarm-groundstation: error: %s\n", result.error.c_str());

    if (!result.error.empty()) {
      // Nothing was flown: no metrics, which would read as a flown mission's zeros.
      std::printf("outcome=error\nerror=%s\n", result.error.c_str());
    } else {
    const sg::StepTimes t = sg::step_times(result.step_us);
    std::printf("outcome=%s\nverdict=%s\nsteps=%d\nR=%.6f\n", swarm::link::to_string(result.outcome),
                run.verdict().c_str(), run.step(), run.metrics().R);
    // Only the mission kind's figures: landmarks for navigate, captures for roundup.
    if (navigate) {
      std::printf("landmarks_occupied=%d\n", run.metrics().landmarks_occupied);
    } else {
      std::printf("captures=%d\n", run.metrics().captures);
    }
    std::printf("collisions=%d\nobstacle_contacts=%d\nshield_interventions=%u\n"
                "missed_deadlines=%u\nrejected_unknown=%u\nrefused_messages=%llu\n"
                "dropped_messages=%llu\nstep_median_us=%.1f\nstep_p99_us=%.1f\n",
                run.metrics().collisions, run.metrics().obstacle_contacts,
                run.total_shield_interventions(), run.total_missed(), run.rejected_unknown(),
                static_cast<unsigned long long>(node.refused()),
                static_cast<unsigned long long>(result.dropped), t.median_us, t.p99_us);
    std::printf("rejected_unauthorised=%llu\n",
                static_cast<unsigned long long>(node.rejected_unauthorised()));
    for (const sg::UavRecord& u : run.uavs()) {
      std::printf("uav%d=%s%s failsafe_steps=%u missed=%u rejected=%u\n", u.flags.uav_id,
                  u.flags.alive ? "alive" : "lost",
                  u.seen ? "" : " (never seen)", u.flags.failsafe_steps,
                  u.flags.missed_deadlines, u.flags.rejected_actions);
      }
    }
    if (!out_dir.empty()) {
      fs::create_directories(out_dir);
      sg::write_trajectory_csv((fs::path(out_dir) / "trajectory.csv").string(), run);
      sg::write_summary_json((fs::path(out_dir) / "summary.json").string(), run, config, result);
      sg::write_trajectory_svg((fs::path(out_dir) / "trajectory.svg").string(), run);
      std::printf("out=%s\n", out_dir.c_str());
    }
    std::fflush(stdout);
    if (map) {
      map->finish(run, result.outcome, result.error, sg::trajectory_csv(run));
      // The finished mission stays viewable (the page replays trajectory.csv), unless a
      // Ctrl-C already ended it.
      if (!stop.requested()) {
        std::fprintf(stderr, "swarm-groundstation: mission over; the map stays at %s %s\n",
                     server->url().c_str(),
                     linger >= 0.0
                         ? ("for " + std::to_string(static_cast<int>(linger)) + " s").c_str()
                         : "until Ctrl-C");
      }
      const auto until = std::chrono::steady_clock::now() +
                         std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                             std::chrono::duration<double>(linger >= 0.0 ? linger : 1e9));
      while (!stop.requested() && std::chrono::steady_clock::now() < until) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));  // polls the stop flag
      }
      server.reset();
    }
    if (!result.error.empty()) return 2;
    return exit_code(result.outcome);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swarm-groundstation: error: %s\n", e.what());
    std::printf("outcome=error\n");
    return 2;
  }
}
