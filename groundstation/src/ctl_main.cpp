// swarm-ctl: the operator's tool. `abort` and `replace FILE` send a command to the running
// ground station (which passes it on to the UAVs) and wait for its answer in the mission
// status; `status` prints the live mission status; `keygen` makes the operator's Ed25519
// key pair and `deploy` sends signed models to the UAVs (docs/deploy.md).
// A replace FILE is YAML with `places: [[x, y], ...]` in m (landmarks for navigate,
// obstacles for roundup; as many as the mission has).
#include <CLI/CLI.hpp>
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <thread>

#include "ctl_deploy.hpp"
#include "swarm/cli/parse.hpp"
#include "swarm/deploy/deploy.hpp"
#include "swarm/dds/participant.hpp"
#include "swarm/link/validate.hpp"
#include "swarm/world/config.hpp"

namespace fdds = eprosima::fastdds::dds;
using TopicId = swarm::dds::Participant::TopicId;
using Clock = std::chrono::steady_clock;

namespace {

std::vector<swarm::world::Vec2> read_places(const std::string& path) {
  const YAML::Node root = swarm::world::load_yaml_file(path);
  swarm::world::MapReader r(root, path);
  const YAML::Node places = r.raw("places");
  if (!places.IsSequence() || places.size() == 0) r.fail("places", "expected a list of [x, y]");
  std::vector<swarm::world::Vec2> out;
  for (const YAML::Node& p : places) {
    if (!p.IsSequence() || p.size() != 2) {
      throw swarm::world::ConfigError(path + ":" + std::to_string(p.Mark().line + 1) +
                                      ": places: each entry is [x, y] in m");
    }
    double xy[2];
    for (int k = 0; k < 2; ++k) {
      if (!YAML::convert<double>::decode(p[k], xy[k]) || !std::isfinite(xy[k])) {
        throw swarm::world::ConfigError(path + ":" + std::to_string(p[k].Mark().line + 1) +
                                        ": places: '" + YAML::Dump(p[k]) +
                                        "' is not a finite number (m)");
      }
    }
    out.push_back({xy[0], xy[1]});
  }
  r.finish();
  return out;
}

eprosima::fastrtps::Duration_t dds_duration(double s) {
  const auto ns = static_cast<std::int64_t>(std::max(0.0, s) * 1e9);
  return eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(ns / 1000000000),
                                        static_cast<std::uint32_t>(ns % 1000000000));
}

double seconds_left(Clock::time_point until) {
  return std::chrono::duration<double>(until - Clock::now()).count();
}

// The newest mission status that arrives before `until` (false: none).
bool next_status(fdds::DataReader* r, Clock::time_point until, swarm::link::MissionStatusMsg& s) {
  swarm::msg::MissionStatus m;
  fdds::SampleInfo info;
  for (;;) {
    const double left = seconds_left(until);
    if (left <= 0.0 || !r->wait_for_unread_message(dds_duration(left))) return false;
    bool got = false;
    while (r->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      try {
        swarm::dds::from_msg(m, s);  // untrusted: an unknown enum value throws
      } catch (const std::exception&) {
        continue;
      }
      if (const swarm::link::Refusal why = swarm::link::check(s)) {
        std::fprintf(stderr, "swarm-ctl: refused a mission status: %s\n", why.what());
        continue;
      }
      got = true;
    }
    if (got) return true;
  }
}

bool finished(swarm::link::Outcome o) {
  return o == swarm::link::Outcome::kSucceeded || o == swarm::link::Outcome::kFailed ||
         o == swarm::link::Outcome::kAborted;
}

// Sends the command, then waits for the ground station's answer in the mission status:
// the new revision (replace) or the end (abort). 0 when carried out, 1 when refused or
// unanswered (with the reason).
int send_command(swarm::dds::Participant& p, swarm::link::MissionInfo command, double timeout) {
  const Clock::time_point until = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                     std::chrono::duration<double>(timeout));
  fdds::DataReader* r =
      p.reader(TopicId::kMissionStatus, swarm::dds::kMissionStatusReaderProfile);
  fdds::DataWriter* w = p.writer(TopicId::kCommand, swarm::dds::kCommandWriterProfile);
  swarm::link::MissionStatusMsg before;
  if (!next_status(r, until, before)) {
    std::fprintf(stderr, "swarm-ctl: no ground station on this domain within %.1f s\n", timeout);
    return 1;
  }
  if (finished(before.outcome)) {
    std::fprintf(stderr, "swarm-ctl: mission %u has ended (%s); nothing to %s\n",
                 before.mission_id, swarm::link::to_string(before.outcome),
                 swarm::link::to_string(command.command));
    return 1;
  }
  fdds::PublicationMatchedStatus matched;
  for (;;) {
    w->get_publication_matched_status(matched);
    if (matched.current_count > 0) break;
    if (Clock::now() >= until) {
      std::fprintf(stderr, "swarm-ctl: the ground station does not take commands (not matched "
                           "within %.1f s)\n", timeout);
      return 1;
    }
    // Discovery has no blocking wait with a timeout in this API; poll every 20 ms.
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  // The ground station carries out only a command that names its current mission.
  command.mission_id = before.mission_id;
  swarm::msg::Mission m;
  swarm::dds::to_msg(command, m);
  w->write(&m);
  std::fprintf(stderr, "swarm-ctl: sent %s to mission %u at step %d; waiting for the answer\n",
               swarm::link::to_string(command.command), before.mission_id, before.step);
  // The writer may match the ground station's reader before that reader has discovered the
  // writer (discovery is per side; slower on a loaded host): wait for the answer until the
  // timeout, at least one second.
  const Clock::time_point answer_by = std::max(until, Clock::now() + std::chrono::seconds(1));
  swarm::link::MissionStatusMsg s;
  while (next_status(r, answer_by, s)) {
    if (s.mission_id != before.mission_id) continue;
    if (s.commands_handled > before.commands_handled) {
      if (!s.last_command_ok) {
        std::fprintf(stderr, "swarm-ctl: refused by the ground station: %s\n",
                     s.last_command_reply.c_str());
        std::printf("refused=%s\n", s.last_command_reply.c_str());
        return 1;
      }
      std::printf("done=%s\nrevision=%u\nstep=%d\noutcome=%s\n", s.last_command_reply.c_str(),
                  s.revision, s.step, swarm::link::to_string(s.outcome));
      return 0;
    }
    if (finished(s.outcome)) {
      std::fprintf(stderr, "swarm-ctl: the mission ended (%s at step %d) before the %s was "
                           "carried out\n",
                   swarm::link::to_string(s.outcome), s.step,
                   swarm::link::to_string(command.command));
      return 1;
    }
  }
  std::fprintf(stderr, "swarm-ctl: no answer from the ground station within %.1f s\n", timeout);
  return 1;
}

int print_status(swarm::dds::Participant& p, double timeout) {
  fdds::DataReader* r =
      p.reader(TopicId::kMissionStatus, swarm::dds::kMissionStatusReaderProfile);
  swarm::link::MissionStatusMsg s;
  if (!next_status(r, Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                         std::chrono::duration<double>(timeout)),
                   s)) {
    std::fprintf(stderr, "swarm-ctl: no mission status within %.1f s\n", timeout);
    return 1;
  }
  std::printf("mission_id=%u\nstep=%d\noutcome=%s\nrevision=%u\nR=%.6f\nreturn_sum=%.6f\n"
              "landmarks_occupied=%d\ncollisions=%d\ncaptures=%d\nrejected_unknown=%u\n",
              s.mission_id, s.step, swarm::link::to_string(s.outcome), s.revision,
              s.literature_return, s.return_sum, s.landmarks_occupied, s.uav_collisions,
              s.captures, s.rejected_unknown);
  if (s.commands_handled > 0) {
    std::printf("last_command=%s%s\n", s.last_command_ok ? "" : "refused: ",
                s.last_command_reply.c_str());
  }
  for (const swarm::link::UavFlags& u : s.uavs) {
    std::printf("uav%d=%s failsafe_steps=%u missed=%u rejected=%u\n", u.uav_id,
                u.alive ? "alive" : "lost", u.failsafe_steps, u.missed_deadlines,
                u.rejected_actions);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"swarm-ctl: abort, replace the landmarks of, or show a running mission; deploy "
               "signed models to the UAVs"};
  app.require_subcommand(1);
  swarm::dds::Options options;
  double timeout = 5.0;
  std::string file;
  app.add_option("--domain", options.domain, "DDS domain id")
      ->capture_default_str()
      ->check(CLI::Range(0, 232));
  app.add_option("--qos", options.qos_file, "QoS profile XML (default: see config/qos)");
  app.add_option("--topic-prefix", options.topic_prefix, "topic name prefix (tests)");
  app.add_option("--timeout", timeout, "s to wait for the ground station and its answer")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 600.0));
  app.add_option("--security", options.keystore,
                 "DDS Security keystore (scripts/swarm-keys; docs/security.md)");
  app.add_option("--identity", options.identity, "operator identity in the keystore (default: operator)");
  app.add_flag("--insecure", options.insecure, "allow the multihost profile without security");
  std::string discovery = "simple";
  app.add_option("--discovery", discovery,
                 "simple | client: simple discovery, or a client of the ground station's "
                 "Discovery Server (a mission flown with swarm-groundstation --discovery server)")
      ->capture_default_str()
      ->check(CLI::IsMember({"simple", "client"}));
  CLI::App* abort = app.add_subcommand("abort", "UAVs go to failsafe, the mission ends");
  CLI::App* replace = app.add_subcommand("replace", "new landmarks/obstacles; UAVs continue");
  replace->add_option("FILE", file, "YAML with places: [[x, y], ...]")->required()->check(CLI::ExistingFile);
  CLI::App* status = app.add_subcommand("status", "print the live mission status");
  swarm::ctl::DeployRequest deploy_request;
  CLI::App* deploy = app.add_subcommand(
      "deploy", "sign DIR/agent<i>.actor with the operator key and send it to UAV i; waits "
                "(--timeout) until each UAV reports it active or staged, or refuses it");
  deploy->add_option("--models", deploy_request.models_dir, "model directory (agent<i>.actor)")
      ->required()
      ->check(CLI::ExistingDirectory);
  deploy->add_option("--uav", deploy_request.uav, "only this UAV")->check(CLI::Range(0, 127));
  deploy->add_option("--key", deploy_request.key_file, "operator secret key (swarm-ctl keygen)")
      ->required()
      ->check(CLI::ExistingFile);
  deploy->add_option("--version", deploy_request.version,
                     "deploy version, signed with the model: each UAV takes only versions above "
                     "the highest it has taken (a rollback: the old file with a higher version; "
                     "docs/deploy.md)")
      ->required()
      ->check(CLI::Range(std::uint64_t{1}, std::numeric_limits<std::uint64_t>::max()));
  std::string key_prefix;
  CLI::App* keygen = app.add_subcommand(
      "keygen", "make an operator Ed25519 key pair: PREFIX.key (secret, 0600) and PREFIX.pub "
                "(for swarm-onboard --operator-key); never overwrites");
  keygen->add_option("--out", key_prefix, "file name prefix")->required();
  for (CLI::App* sub : {abort, replace, status, deploy, keygen}) sub->fallthrough();
  SWARM_CLI_PARSE(app, argc, argv);
  try {
    if (*keygen) {
      swarm::deploy::make_key_pair(key_prefix);
      std::printf("secret_key=%s.key\npublic_key=%s.pub\n", key_prefix.c_str(),
                  key_prefix.c_str());
      return 0;
    }
    swarm::link::MissionInfo command;
    if (*replace) {
      command.command = swarm::link::Command::kReplace;
      command.fixed = read_places(file);
    } else {
      command.command = swarm::link::Command::kAbort;
    }
    options.qos_file = swarm::dds::find_qos_file(options.qos_file);
    options.name = "swarm-ctl";
    options.discovery = swarm::dds::discovery_from_string(discovery);
    if (options.identity.empty()) options.identity = "operator";
    swarm::dds::Participant p(options);
    if (*status) return print_status(p, timeout);
    if (*deploy) {
      deploy_request.timeout = timeout;
      deploy_request.domain = options.domain;
      return swarm::ctl::deploy_models(p, deploy_request);
    }
    return send_command(p, command, timeout);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swarm-ctl: error: %s\n", e.what());
    return 2;
  }
}
