// swarm-groundstation: simulates the world, commands the mission over DDS, and writes
// the results. Exit status: 0 mission succeeded (goal met within the mission's collision
// limits), 1 flown but not succeeded (goal not met, or too many collisions), 2 error (bad
// input, UAVs not ready), 3 aborted (operator or Ctrl-C).
//
// main() runs the steps in order, one function each: parse the options, build the
// mission, start the live map, launch the onboard processes, run, report.
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "swarm/cli/parse.hpp"
#include "swarm/dds/participant.hpp"
#include "swarm/groundstation/controller.hpp"
#include "swarm/groundstation/gs_node.hpp"
#include "swarm/groundstation/launcher.hpp"
#include "swarm/groundstation/live_map.hpp"
#include "swarm/groundstation/map_server.hpp"
#include "swarm/groundstation/mission_run.hpp"
#include "swarm/groundstation/outputs.hpp"
#include "swarm/groundstation/recon.hpp"
#include "swarm/groundstation/run_config.hpp"
#include "swarm/process/realtime.hpp"
#include "swarm/process/signals.hpp"
#include "swarm/plan/recon_config.hpp"
#include "swarm/policy/actor.hpp"
#include "swarm/policy/model_set.hpp"
#include "swarm/shield/shield.hpp"
#include "swarm/world/config.hpp"
#include "swarm/world/limits.hpp"

namespace sg = swarm::groundstation;
namespace fs = std::filesystem;

namespace {

// The command line, as given.
struct Options {
  std::string mission_file, models_dir, out_dir, mode, shield_mode, http, require_models;
  std::string discovery = "simple";
  int uavs_per_process = 1;
  int rt_priority = 0;  // 0: the default scheduling; else SCHED_FIFO at this priority
  int steps = -1;       // -1: run.steps
  std::string target = "own";  // roundup: own (UAV processes fly the targets) | flee
  std::int64_t seed = -1;
  double rate = 0.0, timeout = 0.0, linger = -1.0;
  bool launch = false, http_any = false;
  swarm::dds::Options dds;
};

// The mission file with the command line's overrides applied.
struct Mission {
  swarm::world::MissionFile file;
  sg::RunConfig config;
  swarm::shield::Params shield;
  std::optional<swarm::plan::ReconSpec> recon;  // mission: reconnaissance
};

// The live map (--http): the map and the server that shows it; both empty without --http.
struct Map {
  std::unique_ptr<sg::LiveMap> map;
  std::unique_ptr<sg::MapServer> server;
};

int exit_code(swarm::link::Outcome o) {
  switch (o) {
    case swarm::link::Outcome::kSucceeded: return 0;
    case swarm::link::Outcome::kAborted: return 3;
    default: return 1;
  }
}

// Fills `o` from argv. Returns -1 to go on, else the exit status (0 after --help, 2 on a
// usage error).
int parse_options(int argc, char** argv, Options& o) {
  CLI::App app{"swarm-groundstation: runs a mission with onboard UAV processes over DDS"};
  app.add_option("--mission", o.mission_file, "mission YAML (config/missions/*.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--seed", o.seed, "episode seed (overrides run.seed)")
      ->check(CLI::Range(std::int64_t{0}, std::int64_t{2147483647}));
  app.add_option("--mode", o.mode, "lockstep | realtime (overrides run.mode)")
      ->check(CLI::IsMember({"lockstep", "realtime"}));
  app.add_option("--steps", o.steps, "steps to fly (overrides run.steps; 0 = world.episode_length)")
      ->check(CLI::Range(0, swarm::world::kMaxEpisodeLength));
  app.add_option("--rate", o.rate, "realtime step rate, Hz (overrides run.rate_hz)")
      ->check(CLI::Range(0.1, 10000.0));
  app.add_option("--shield", o.shield_mode,
                 "on | off: the collision shield (overrides shield.enabled)")
      ->check(CLI::IsMember({"on", "off"}));
  app.add_option("--target", o.target,
                 "roundup: own (UAV processes fly the targets) | flee (the ground station flies "
                 "them with the scripted fleeing rule of swarm-trainer eval --target flee)")
      ->capture_default_str()
      ->check(CLI::IsMember({"own", "flee"}));
  app.add_flag("--launch-onboard", o.launch, "start one swarm-onboard per UAV as a child");
  app.add_option("--models", o.models_dir,
                 "model directory (agent<i>.actor, or shared.actor for every UAV) for --launch-onboard");
  app.add_option("--uavs-per-process", o.uavs_per_process,
                 "--launch-onboard: K UAVs per swarm-onboard process (swarm-onboard --uav "
                 "0-9; for large simulations; default 1, the deployment's layout)")
      ->capture_default_str()
      ->check(CLI::Range(1, 128));
  app.add_option("--discovery", o.discovery,
                 "simple | server: simple discovery, or be the Fast DDS Discovery Server "
                 "(127.0.0.1 only; --launch-onboard's UAVs are its clients; docs/runtime.md)")
      ->capture_default_str()
      ->check(CLI::IsMember({"simple", "server"}));
  app.add_option("--rt-priority", o.rt_priority,
                 "run under SCHED_FIFO at this priority (1-99; needs root or CAP_SYS_NICE), "
                 "and so do --launch-onboard's UAVs (docs/runtime.md)")
      ->check(CLI::Range(swarm::process::kMinRtPriority, swarm::process::kMaxRtPriority));
  app.add_option("--require-models", o.require_models,
                 "start only when UAV i flies DIR/agent<i>.actor, or every UAV DIR/shared.actor "
                 "(its checksum goes into the mission; overrides run.model_checksums; docs/deploy.md)")
      ->check(CLI::ExistingDirectory);
  app.add_option("--out", o.out_dir, "write trajectory.csv, steps.csv, summary.json, trajectory.svg here");
  app.add_option("--domain", o.dds.domain, "DDS domain id")
      ->capture_default_str()
      ->check(CLI::Range(0, 232));
  app.add_option("--timeout", o.timeout, "s to wait for every UAV to be ready (run.ready_timeout)")
      ->check(CLI::Range(0.1, 3600.0));
  app.add_option("--qos", o.dds.qos_file, "QoS profile XML (default: see config/qos)");
  app.add_option("--topic-prefix", o.dds.topic_prefix, "topic name prefix (tests)");
  app.add_option("--security", o.dds.keystore,
                 "DDS Security keystore (scripts/swarm-keys; docs/security.md); also given to "
                 "--launch-onboard's UAVs");
  app.add_option("--identity", o.dds.identity,
                 "identity in the keystore (default: groundstation)");
  app.add_flag("--insecure", o.dds.insecure, "allow the multihost profile without security");
  app.add_option("--http", o.http,
                 "serve the live map on HOST:PORT (e.g. 127.0.0.1:8080; off by default)");
  app.add_flag("--http-any-address", o.http_any,
               "allow a --http address other than loopback (the map is then reachable from "
               "the network; commands still need the token)");
  app.add_option("--http-linger", o.linger,
                 "s the map stays up after the mission (default: until Ctrl-C)")
      ->check(CLI::Range(0.0, 86400.0));
  return swarm::cli::parse(app, argc, argv);
}

// Navigate: the UAV count the models must be trained for (in groups, a group's: world/groups.hpp),
// and how the mission is named in the refusal.
int navigate_models(const swarm::world::MissionParams& p) {
  return p.group_size > 0 ? p.group_size : swarm::world::num_agents(p);
}
std::string navigate_label(const swarm::world::MissionParams& p, const std::string& file) {
  if (p.group_size == 0) return file;
  return file + " flies " + std::to_string(p.num_uavs) + " UAVs in groups of " + std::to_string(p.group_size) +
         "; each group";
}

// Reads the mission file and applies the command line to it; warns about options that do
// nothing. Throws on bad input, naming the file and key.
Mission build_mission(const Options& o) {
  Mission m{swarm::world::load_mission_file(o.mission_file), {}, {}, std::nullopt};
  m.recon = swarm::plan::recon_of(m.file);
  m.config = sg::parse_run(m.file.run, o.mission_file, swarm::world::num_agents(m.file.params));
  sg::RunConfig& config = m.config;
  if (o.seed >= 0) config.seed = static_cast<std::uint64_t>(o.seed);
  if (!o.mode.empty()) {
    config.mode = o.mode == "lockstep" ? sg::Mode::kLockstep : sg::Mode::kRealtime;
  }
  if (o.rate > 0.0) config.rate_hz = o.rate;
  if (o.timeout > 0.0) config.ready_timeout = o.timeout;
  if (o.steps >= 0) {
    const int agents = swarm::world::num_agents(m.file.params);
    if (swarm::world::episode_record_bytes(o.steps, agents) > swarm::world::kMaxEpisodeBytes) {
      throw std::invalid_argument("--steps " + std::to_string(o.steps) + ": " + std::to_string(agents) +
                                  " agents need more than the 1 GiB record limit (limits.hpp)");
    }
    config.steps = o.steps;
  }
  // A shared actor (DIR/shared.actor, issue 19) flies every UAV of a navigate mission that
  // observes what it was trained on, whatever N: refused before anything starts otherwise.
  const std::string require_shared =
      o.require_models.empty() ? "" : swarm::policy::shared_model_in(o.require_models);
  if (!require_shared.empty()) {
    swarm::policy::require_shared_fit(require_shared, m.file.params, o.mission_file);
    config.model_checksums.clear();  // every UAV's is the shared file's (require_models)
  } else if (!o.require_models.empty()) {
    // Navigate: models for another UAV count are refused before the mission starts (issue 11 part 3).
    if (m.file.params.mission == swarm::world::Mission::kNavigate) {
      swarm::policy::require_agent_count(o.require_models, swarm::policy::model_files(o.require_models),
                                         navigate_models(m.file.params), navigate_label(m.file.params, o.mission_file));
    }
    // The checksums are those of the files each UAV flies (require_models, once the
    // mission's groups are known); run.model_checksums is overridden.
    config.model_checksums.clear();
    const int g = m.file.params.group_size;
    const std::size_t files = swarm::policy::model_files(o.require_models).size();
    if (g > 0 && m.file.params.mission == swarm::world::Mission::kRoundup && files != static_cast<std::size_t>(g) + 1) {
      throw std::runtime_error("--require-models " + o.require_models + ": " + std::to_string(files) +
                               " actor files, a mission in groups of " + std::to_string(g) +
                               " needs those of " + std::to_string(g) + " pursuers and a target");
    }
  }
  if (o.uavs_per_process > 1 && !o.launch) {
    throw std::runtime_error("--uavs-per-process needs --launch-onboard");
  }
  if (o.uavs_per_process > 1 && !o.dds.keystore.empty()) {
    throw std::runtime_error("--uavs-per-process: one UAV per process with DDS Security (each "
                             "identity's permissions name one UAV)");
  }
  if (o.launch && o.models_dir.empty()) {
    throw std::runtime_error("--launch-onboard needs --models DIR");
  }
  // Navigate flies one actor per UAV trained for the same N: the children's models fit this
  // mission's UAV count, or nothing starts.
  const std::string launch_shared =
      o.launch && config.models.empty() ? swarm::policy::shared_model_in(o.models_dir) : "";
  if (!launch_shared.empty()) {
    swarm::policy::require_shared_fit(launch_shared, m.file.params, o.mission_file);
  } else if (o.launch && m.file.params.mission == swarm::world::Mission::kNavigate) {
    std::vector<std::string> files;
    if (config.models.empty()) {
      files = swarm::policy::model_files(o.models_dir);
    } else {
      for (const std::string& f : config.models) files.push_back((fs::path(o.models_dir) / f).string());
    }
    swarm::policy::require_agent_count(o.models_dir, files, navigate_models(m.file.params),
                                       navigate_label(m.file.params, o.mission_file));
  }
  if (!o.launch && !o.models_dir.empty()) {
    std::fprintf(stderr, "swarm-groundstation: warning: --models does nothing without "
                         "--launch-onboard (the onboard processes load their own models)\n");
  }
  if (o.rate > 0.0 && config.mode == sg::Mode::kLockstep) {
    std::fprintf(stderr, "swarm-groundstation: warning: --rate does nothing in lockstep mode "
                         "(add --mode realtime)\n");
  }
  m.shield = swarm::shield::parse_params(m.file.shield, o.mission_file);
  if (!o.shield_mode.empty()) m.shield.enabled = o.shield_mode == "on";
  return m;
}

// Unique per run, so UAVs and tools never mix up two runs' samples.
std::uint32_t new_mission_id() {
  const auto id = static_cast<std::uint32_t>(
      (static_cast<std::uint32_t>(getpid()) << 12) ^
      static_cast<std::uint32_t>(std::chrono::system_clock::now().time_since_epoch().count()));
  return id == 0 ? 1 : id;
}

// --http: serves the live map of `run`; nothing without the option.
Map start_live_map(const Options& o, const sg::RunConfig& config, const sg::MissionRun& run,
                   sg::GsNode& node) {
  Map m;
  if (o.http.empty()) return m;
  const sg::HttpAddress address = sg::parse_http_address(o.http);
  if (!sg::is_loopback(address.host) && !o.http_any) {
    throw std::runtime_error("--http " + o.http + " is not a loopback address; add "
                             "--http-any-address to serve the map beyond this host");
  }
  m.map = std::make_unique<sg::LiveMap>(run, sg::to_string(config.mode), config.rate_hz);
  m.map->wake = [&node] { node.wake(); };
  const std::string token = sg::make_token();
  m.server = std::make_unique<sg::MapServer>(*m.map, address, token);
  std::fprintf(stderr, "swarm-groundstation: live map at %s#token=%s\n", m.server->url().c_str(),
               token.c_str());
  std::fprintf(stderr, "swarm-groundstation: operator token %s (the page asks for it to "
                       "abort or replace)\n", token.c_str());
  return m;
}

// --launch-onboard: one swarm-onboard child per UAV with its model; nothing without it.
// In groups (world/groups.hpp) a pursuer flies agent<slot>.actor of a 3-pursuer model folder
// and a target agent<3>.actor, as swarm-trainer eval takes them; scripted targets get none.
std::unique_ptr<sg::OnboardLauncher> launch_onboard(const Options& o, const sg::RunConfig& config,
                                                    const sg::MissionRun& run) {
  const int n = run.num_agents();
  if (!o.launch) return nullptr;
  if (!config.models.empty() && static_cast<int>(config.models.size()) != n) {
    throw std::runtime_error(o.mission_file + ": run.models lists " +
                             std::to_string(config.models.size()) + " files for " +
                             std::to_string(n) + " UAVs");
  }
  std::vector<std::string> common{"--domain", std::to_string(o.dds.domain), "--qos",
                                  o.dds.qos_file, "--topic-prefix", o.dds.topic_prefix};
  if (o.dds.discovery == swarm::dds::Discovery::kServer) {
    common.insert(common.end(), {"--discovery", "client"});
  }
  if (!o.dds.keystore.empty()) common.insert(common.end(), {"--security", o.dds.keystore});
  if (o.dds.insecure) common.push_back("--insecure");
  if (o.rt_priority > 0) common.insert(common.end(), {"--rt-priority", std::to_string(o.rt_priority)});
  auto launcher = std::make_unique<sg::OnboardLauncher>(
      sg::OnboardLauncher::beside_self("swarm-onboard"), common);
  // DIR/shared.actor flies every UAV (build_mission checked that it fits the mission).
  const std::string shared = config.models.empty() ? swarm::policy::shared_model_in(o.models_dir) : "";
  // UAVs 0..K-1 in the first process, K..2K-1 in the next, ...
  for (int first = 0; first < n; first += o.uavs_per_process) {
    std::vector<int> ids;
    std::vector<std::string> models;
    for (int i = first; i < std::min(n, first + o.uavs_per_process); ++i) {
      if (run.uavs()[static_cast<std::size_t>(i)].scripted) continue;  // --target flee
      ids.push_back(i);
      models.push_back(!shared.empty() ? shared
                       : config.models.empty()
                           ? swarm::policy::model_path(o.models_dir, run.model_index(i))
                           : (fs::path(o.models_dir) / config.models[i]).string());
    }
    if (!ids.empty()) launcher->launch(ids, models);
  }
  if (o.uavs_per_process > 1) {
    std::fprintf(stderr, "swarm-groundstation: launched %d UAVs in %d swarm-onboard processes\n",
                 n, (n + o.uavs_per_process - 1) / o.uavs_per_process);
  }
  return launcher;
}

// --require-models DIR: each UAV must fly the file --launch-onboard gives it, DIR/agent<i>.actor,
// in groups the actor of its slot (MissionRun::model_index: agent<slot>, targets the last),
// or DIR/shared.actor for every UAV; scripted targets (--target flee) fly none.
void require_models(const std::string& dir, sg::MissionRun& run) {
  const std::string shared = swarm::policy::shared_model_in(dir);
  const std::string shared_sum =
      shared.empty() ? "" : swarm::policy::actor_checksum(swarm::policy::read_model_file(shared));
  for (int i = 0; i < run.num_agents(); ++i) {
    if (run.uavs()[static_cast<std::size_t>(i)].scripted) continue;
    run.require_checksum(i, !shared.empty() ? shared_sum
                                            : swarm::policy::actor_checksum(swarm::policy::read_model_file(
                                                  swarm::policy::model_path(dir, run.model_index(i)))));
  }
}

// What the mission loop reports while it runs: progress lines (about five per mission),
// the live map, who is still awaited, and children that died before the start.
sg::Hooks make_hooks(const Options& o, const sg::MissionRun& run, const Map& m,
                     sg::OnboardLauncher* launcher, sg::ReconTracker* recon) {
  sg::Hooks hooks;
  const int every = std::max(1, run.steps() / 5);
  const bool navigate = run.params().mission == swarm::world::Mission::kNavigate;
  sg::LiveMap* map = m.map.get();
  hooks.progress = [every, navigate, printed = 0, map, recon](const sg::MissionRun& r) mutable {
    if (recon) recon->record(r);
    if (map) map->publish(r, swarm::link::Outcome::kRunning);
    if (r.step() == printed || (r.step() % every != 0 && !r.finished())) return;
    printed = r.step();
    std::fprintf(stderr, "swarm-groundstation: step %d/%d  R %.3f  %s %d", r.step(),
                 r.steps(), r.metrics().R, navigate ? "occupied" : "captures",
                 navigate ? r.metrics().landmarks_occupied : r.metrics().captures);
    if (recon) std::fprintf(stderr, "  covered %.3f", recon->covered_fraction());
    std::fprintf(stderr, "\n");
  };
  if (recon) {
    hooks.replan = [recon](const sg::MissionRun& r, std::vector<swarm::world::Vec2>& places) {
      if (!recon->replan(r, places)) return false;
      const sg::ReconTracker::PlanRecord& p = recon->plans().back();
      std::fprintf(stderr, "swarm-groundstation: %zu UAVs flying: %zu points planned at step %d, "
                           "planned_fraction %.4f\n",
                   p.uavs.size(), p.points.size(), p.step, p.planned_fraction);
      return true;
    };
  }
  if (map) {
    hooks.commands = [map](std::vector<swarm::link::MissionInfo>& c) { map->take_commands(c); };
  }
  hooks.waiting = [domain = o.dds.domain, launch = o.launch, map, &run](
                      const std::vector<int>& missing, double waited) {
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
    hooks.health = [launcher]() -> std::string {
      std::string error;
      for (const auto& [uav, status] : launcher->exited()) {
        error += (error.empty() ? "" : "; ") + std::string("swarm-onboard for uav ") +
                 std::to_string(uav) + " exited with status " + std::to_string(status) +
                 " before the mission started";
      }
      return error;
    };
  }
  return hooks;
}

// The result on stdout (key=value lines, docs/runtime.md) and the files in --out.
void report(const Options& o, const Mission& m, const sg::MissionRun& run,
            const sg::GsNode& node, const sg::RunResult& result, const sg::ReconTracker* recon) {
  // People first (stderr), then the key=value lines scripts and tests read (stdout).
  std::fputs(sg::operator_summary(run, result).c_str(), stderr);
  if (!result.error.empty()) {
    // Nothing was flown: no metrics, which would read as a flown mission's zeros.
    std::printf("outcome=error\nerror=%s\n", result.error.c_str());
  } else {
    const sg::StepTimes t = sg::step_times(result.step_us);
    const bool navigate = run.params().mission == swarm::world::Mission::kNavigate;
    std::printf("outcome=%s\nverdict=%s\nsteps=%d\nR=%.6f\n", swarm::link::to_string(result.outcome),
                run.verdict().c_str(), run.step(), run.metrics().R);
    // Only the mission kind's figures: landmarks for navigate, captures for roundup.
    if (navigate) {
      std::printf("landmarks_occupied=%d\n", run.metrics().landmarks_occupied);
      if (recon) {
        std::printf("planned_fraction=%.6f\ncovered_fraction=%.6f\nplans=%zu\n",
                    recon->planned_fraction(), recon->covered_fraction(), recon->plans().size());
      }
    } else {
      std::printf("captures=%d\n", run.metrics().captures);
    }
    std::printf("collisions=%d\nobstacle_contacts=%d\nshield_interventions=%u\n"
                "missed_deadlines=%u\ngs_overruns=%u\nrejected_unknown=%u\nrefused_messages=%llu\n"
                "dropped_messages=%llu\nstep_median_us=%.1f\nstep_p99_us=%.1f\n",
                run.metrics().collisions, run.metrics().obstacle_contacts,
                run.total_shield_interventions(), run.total_missed(), result.gs_overruns,
                run.rejected_unknown(),
                static_cast<unsigned long long>(node.refused()),
                static_cast<unsigned long long>(result.dropped), t.median_us, t.p99_us);
    std::printf("ready_s=%.3f\n", result.ready_s);
    // Where the time goes (docs/scale.md): the loop's other phases, its wake-ups, its CPU.
    const sg::RunResult::Phases& ph = result.phases;
    std::printf("phase_publish_us_median=%.1f\nphase_advance_us_median=%.1f\n"
                "phase_status_us_median=%.1f\nphase_hooks_us_median=%.1f\n"
                "phase_hooks_us_p99=%.1f\npolls_per_step_median=%.0f\n",
                sg::step_times(ph.publish_us).median_us, sg::step_times(ph.advance_us).median_us,
                sg::step_times(ph.status_us).median_us, sg::step_times(ph.hooks_us).median_us,
                sg::step_times(ph.hooks_us).p99_us, sg::step_times(ph.polls).median_us);
    const double steps_flown = std::max(1, run.step());
    std::printf("flight_s=%.3f\nflight_cpu_s=%.3f\nloop_cpu_s=%.3f\ncpu_per_step_us=%.1f\n",
                result.flight_s, result.flight_cpu_s, result.loop_cpu_s,
                1e6 * result.flight_cpu_s / steps_flown);
    std::printf("flight_start_monotonic_s=%.6f\n", result.flight_start_monotonic_s);
    std::printf("rejected_unauthorised=%llu\nrefused_foreign=%llu\nrefused_commands=%u\n",
                static_cast<unsigned long long>(node.rejected_unauthorised()),
                static_cast<unsigned long long>(result.foreign_statuses + result.foreign_actions),
                result.refused_commands);
    for (const sg::SenderBook::Source& src : result.foreign_sources) {
      std::printf("foreign_source=%s uav=%d statuses=%llu actions=%llu\n",
                  src.participant.participant_hex().c_str(), src.uav,
                  static_cast<unsigned long long>(src.statuses),
                  static_cast<unsigned long long>(src.actions));
    }
    for (const sg::Conflict& c : result.conflicts) {
      std::printf("conflict=uav %d bound=%s claimant=%s\n", c.uav,
                  c.bound.participant_hex().c_str(), c.claimant.participant_hex().c_str());
    }
    for (const sg::UavRecord& u : run.uavs()) {
      std::printf("uav%d=%s%s failsafe_steps=%u missed=%u rejected=%u rejoins=%d lost_steps=%u\n",
                  u.flags.uav_id, u.flags.alive ? "alive" : "lost", u.seen ? "" : " (never seen)",
                  u.flags.failsafe_steps, u.flags.missed_deadlines, u.flags.rejected_actions,
                  u.rejoins, run.lost_steps(u.flags.uav_id));
    }
  }
  if (!o.out_dir.empty()) {
    fs::create_directories(o.out_dir);
    sg::write_trajectory_csv((fs::path(o.out_dir) / "trajectory.csv").string(), run);
    sg::write_steps_csv((fs::path(o.out_dir) / "steps.csv").string(), result);
    sg::write_summary_json((fs::path(o.out_dir) / "summary.json").string(), run, m.config, result,
                           recon);
    sg::write_trajectory_svg((fs::path(o.out_dir) / "trajectory.svg").string(), run, recon);
    std::printf("out=%s\n", o.out_dir.c_str());
  }
  std::fflush(stdout);
}

// With the live map: shows the finished mission (the page replays trajectory.csv) for
// --http-linger s or until Ctrl-C, unless a Ctrl-C already ended it; then stops the server.
void linger_live_map(const Options& o, Map& m, const sg::MissionRun& run,
                     const sg::RunResult& result, const swarm::process::StopRequest& stop) {
  if (!m.map) return;
  m.map->finish(run, result.outcome, result.error, sg::trajectory_csv(run));
  if (!stop.requested()) {
    std::fprintf(stderr, "swarm-groundstation: mission over; the map stays at %s %s\n",
                 m.server->url().c_str(),
                 o.linger >= 0.0
                     ? ("for " + std::to_string(static_cast<int>(o.linger)) + " s").c_str()
                     : "until Ctrl-C");
  }
  const auto until = std::chrono::steady_clock::now() +
                     std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                         std::chrono::duration<double>(o.linger >= 0.0 ? o.linger : 1e9));
  while (!stop.requested() && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));  // polls the stop flag
  }
  m.server.reset();
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (const int rc = parse_options(argc, argv, o); rc >= 0) return rc;
  // Before any thread exists, so that every thread (DDS's too) and every launched UAV
  // inherits it.
  if (!swarm::process::apply_rt_priority_option(o.rt_priority, "swarm-groundstation")) {
    std::printf("outcome=error\n");
    return 2;
  }

  // One shutdown path: a signal sets the stop request (read by the mission loop) and
  // wakes the node once it is attached; the attachment ends before the node goes.
  swarm::process::StopRequest stop;
  swarm::process::SignalWatcher signals([&stop] { stop.request(); });
  try {
    const Mission mission = build_mission(o);
    // Before any DDS entity or UAV process: an --out that cannot be written stops here,
    // nothing flown (the outputs are written only once the mission has ended).
    if (!o.out_dir.empty()) sg::prepare_out_dir(o.out_dir);
    o.dds.qos_file = swarm::dds::find_qos_file(o.dds.qos_file);
    o.dds.name = "swarm-groundstation";
    o.dds.discovery = swarm::dds::discovery_from_string(o.discovery);
    if (o.dds.identity.empty()) o.dds.identity = "groundstation";
    // Declared before the node, so destroyed after it: the UAV processes are stopped only
    // once this participant is gone. Debian's Fast DDS 2.9.1 aborted the ground station
    // (an assertion in PDP::check_remote_participant_liveliness) in a few missions of 30
    // UAVs (counted by hand, not kept) when all of them left at once while its participant
    // still ran, and nothing after that point was written (docs/scale.md, "The ground
    // station aborted at the end").
    std::unique_ptr<sg::OnboardLauncher> launcher;
    sg::GsNode node(o.dds);
    const swarm::process::StopRequest::Attachment attached(stop, [&node] { node.wake(); });
    sg::MissionRun run(mission.file.params, mission.config.seed, new_mission_id(),
                       mission.config.steps);
    run.set_rules(mission.file.success, mission.shield);
    // Reconnaissance: the planned points are the landmarks, the goal is their coverage.
    std::unique_ptr<sg::ReconTracker> recon;
    if (mission.recon) {
      recon = std::make_unique<sg::ReconTracker>(*mission.recon, run.params().num_uavs,
                                                 run.steps());
      run.set_initial_fixed(recon->initial_places());
      run.set_goal([t = recon.get()] { return t->goal_met(); });
      recon->record(run);
      std::string pts;
      for (const swarm::world::Vec2& q : recon->initial_places()) {
        char b[48];
        std::snprintf(b, sizeof b, " (%.3f, %.3f)", q.x, q.y);
        pts += b;
      }
      std::fprintf(stderr, "swarm-groundstation: reconnaissance: footprint %.3f m, %d points%s, "
                           "planned_fraction %.4f\n",
                   mission.recon->radius, run.params().num_uavs, pts.c_str(),
                   recon->planned_fraction());
      if (!recon->first_plan().separated) {
        std::fprintf(stderr, "swarm-groundstation: warning: the area is too small to keep the "
                             "points %.2f m apart (reconnaissance.separation)\n",
                     mission.recon->options.min_separation);
      }
    }
    if (swarm::world::navigate_groups(run.params())) {
      // Navigate in groups (world/groups.hpp): who flies with whom, and to which landmarks.
      const swarm::world::Groups& g = run.groups();
      std::string line;
      for (int grp = 0; grp < swarm::world::num_groups(run.params()); ++grp) {
        std::string uavs, landmarks;
        for (int k = 0; k < g.size; ++k) {
          uavs += (k ? "," : "") + std::to_string(g.members[static_cast<std::size_t>(grp * g.size + k)]);
          landmarks += (k ? "," : "") + std::to_string(g.landmarks[static_cast<std::size_t>(grp * g.size + k)]);
        }
        line += (grp ? "; uavs " : "uavs ") + uavs + " landmarks " + landmarks;
      }
      std::fprintf(stderr, "swarm-groundstation: groups: %s (UAV slot k of a group flies agent<k>.actor)\n",
                   line.c_str());
    }
    if (o.target == "flee") run.set_scripted_targets();
    for (std::size_t i = 0; i < mission.config.model_checksums.size(); ++i) {
      run.require_checksum(static_cast<int>(i), mission.config.model_checksums[i]);
    }
    if (!o.require_models.empty()) require_models(o.require_models, run);
    Map map = start_live_map(o, mission.config, run, node);
    if (map.map && recon) map.map->set_recon(recon.get(), run);  // the area and footprints
    launcher = launch_onboard(o, mission.config, run);

    std::fprintf(stderr,
                 "swarm-groundstation: mission %s (id %u), %d UAVs, %d steps, %s, seed %llu, "
                 "domain %d, shield %s\n",
                 mission.file.kind.c_str(), run.mission_id(), run.num_agents(),
                 run.steps(), sg::to_string(mission.config.mode),
                 static_cast<unsigned long long>(mission.config.seed), o.dds.domain,
                 mission.shield.enabled ? "on" : "off");
    // The settings in the words of `swarm-trainer eval --mission FILE` (issue 23).
    std::fprintf(stderr, "swarm-groundstation: settings from %s: %s\n", o.mission_file.c_str(),
                 swarm::shield::describe(run.shield_params(), run.success_rule()).c_str());
    sg::RunResult result = sg::run_mission(run, node, mission.config, stop.flag(),
                                           make_hooks(o, run, map, launcher.get(), recon.get()));
    result.foreign_statuses = node.senders().refused_statuses();
    result.foreign_actions = node.senders().refused_actions();
    result.foreign_sources = node.senders().sources();
    // The outputs first, before anything is torn down; the launched UAVs stop after the
    // node (above).
    report(o, mission, run, node, result, recon.get());
    linger_live_map(o, map, run, result, stop);
    if (!result.error.empty()) return 2;
    return exit_code(result.outcome);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swarm-groundstation: error: %s\n", e.what());
    std::printf("outcome=error\n");
    return 2;
  }
}
