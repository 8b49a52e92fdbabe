// Writes the binary seeds of corpus/model and corpus/dds (the YAML seeds are plain text,
// written by hand): small valid model files and one serialized sample of every received
// message type, each prefixed with fuzz_dds's type byte. Run after a change of the model
// format or of an IDL: `make_seeds tests/fuzz/corpus` (build target fuzz_make_seeds).
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "swarm/dds/participant.hpp"
#include "swarm/msg/ActionCommandPubSubTypes.h"
#include "swarm/msg/AgentStatusPubSubTypes.h"
#include "swarm/msg/MissionPubSubTypes.h"
#include "swarm/msg/MissionStatusPubSubTypes.h"
#include "swarm/msg/StepStatesPubSubTypes.h"
#include "swarm/policy/actor.hpp"

namespace fs = std::filesystem;

namespace {

void write(const fs::path& path, const std::vector<std::uint8_t>& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + path.string());
  std::printf("wrote %s (%zu bytes)\n", path.string().c_str(), bytes.size());
}

template <typename Type, typename Sample>
void write_sample(const fs::path& path, std::uint8_t type_byte, Sample& sample) {
  Type type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  if (!type.serialize(&sample, &payload)) throw std::runtime_error("cannot serialize " + path.string());
  std::vector<std::uint8_t> bytes{type_byte};
  bytes.insert(bytes.end(), payload.data, payload.data + payload.length);
  write(path, bytes);
}

void model_seeds(const fs::path& dir) {
  using namespace swarm::policy;
  ActorMeta nav;
  nav.mission = "navigate";
  nav.role = "uav";
  nav.agent_index = 1;
  nav.num_agents = 3;
  nav.obs_dim = 18;
  nav.obs_layout = "v2,p2,rel_landmarks6,rel_others4,comm4";
  nav.algorithm = "maddpg";
  nav.train_config = "train:\n  episodes: 10\n";
  nav.mission_config = "mission: navigate\n";
  nav.git_commit = "fuzzseed";
  write(dir / "navigate_uav_8x8.actor", encode_actor(make_actor(nav, {8, 8}, 1)));
  ActorMeta tag = nav;
  tag.mission = "roundup";
  tag.role = "target";
  tag.agent_index = 3;
  tag.num_agents = 4;
  tag.obs_dim = 14;
  tag.obs_layout = "";
  write(dir / "roundup_target_4.actor", encode_actor(make_actor(tag, {4}, 2)));
  // A shared actor (issue 19): its mission_config's observation: section gives its obs_dim.
  ActorMeta shared = nav;
  shared.role = "shared";
  shared.agent_index = 0;
  shared.obs_dim = 4 + 5 * 2 + 3 * 2;
  shared.obs_layout = "v2,p2,neighbours2x5,landmarks2x3";
  shared.mission_config = "mission: navigate\nworld:\n  uavs: 3\n"
                          "observation: {kind: local, neighbours: 2, landmarks: 2, range: 1.5}\n";
  write(dir / "navigate_shared_4.actor", encode_actor(make_actor(shared, {4}, 3)));
}

void dds_seeds(const fs::path& dir) {
  namespace link = swarm::link;
  namespace msg = swarm::msg;
  using swarm::dds::to_msg;

  link::StepStatesMsg states;
  states.stamp_ns = 123456789;
  states.mission_id = 7;
  states.revision = 1;
  states.step = 3;
  states.uavs = {{0, {0.1, -0.2}, {0.01, 0.0}}, {1, {0.5, 0.5}, {0.0, -0.02}}};
  msg::StepStates s;
  to_msg(states, s);
  write_sample<msg::StepStatesPubSubType>(dir / "step_states", 0, s);

  link::ActionMsg action;
  action.uav_id = 1;
  action.mission_id = 7;
  action.revision = 1;
  action.step = 3;
  action.ax = 0.5f;
  action.ay = -0.25f;
  msg::ActionCommand a;
  to_msg(action, a);
  write_sample<msg::ActionCommandPubSubType>(dir / "action", 1, a);

  link::MissionInfo mission;
  mission.mission_id = 7;
  mission.revision = 1;
  mission.kind = swarm::world::Mission::kRoundup;
  mission.num_uavs = 3;
  mission.num_targets = 1;
  mission.fixed = {{0.3, 0.4}, {-0.5, 0.1}};
  mission.uavs = {{0, swarm::world::Role::kPursuer, "0123456789abcdef"},
                  {1, swarm::world::Role::kPursuer, ""},
                  {2, swarm::world::Role::kPursuer, ""},
                  {3, swarm::world::Role::kTarget, ""}};
  mission.step_limit = 25;
  msg::Mission m;
  to_msg(mission, m);
  write_sample<msg::MissionPubSubType>(dir / "mission", 2, m);
  // Navigate in groups (world/groups.hpp): 6 UAVs, two groups, target = matched landmark.
  link::MissionInfo grouped;
  grouped.mission_id = 8;
  grouped.kind = swarm::world::Mission::kNavigate;
  grouped.num_uavs = 6;
  grouped.group_size = 3;
  grouped.fixed = {{0.6, 0.0}, {-0.6, 0.0}, {0.6, 0.6}, {-0.6, 0.6}, {0.6, -0.6}, {-0.6, -0.6}};
  for (int i = 0; i < 6; ++i) grouped.uavs.push_back({i, swarm::world::Role::kUav, "", 1 - i % 2, 5 - i});
  grouped.step_limit = 50;
  msg::Mission g;
  to_msg(grouped, g);
  write_sample<msg::MissionPubSubType>(dir / "mission_navgroups", 2, g);
  // Navigate on the local observation (issue 19): 5 neighbours, 6 landmarks within 3 m.
  link::MissionInfo local = grouped;
  local.group_size = 0;
  for (link::Assignment& a : local.uavs) a.group = a.target = -1;
  local.observation.kind = swarm::world::ObservationKind::kLocal;
  local.observation.neighbours = 5;
  local.observation.landmarks = 6;
  local.observation.range = 3.0;
  msg::Mission lo;
  to_msg(local, lo);
  write_sample<msg::MissionPubSubType>(dir / "mission_local", 2, lo);
  link::MissionInfo replace;
  replace.command = link::Command::kReplace;
  replace.mission_id = 7;
  replace.fixed = {{1.0, 1.0}};
  to_msg(replace, m);
  write_sample<msg::MissionPubSubType>(dir / "command_replace", 2, m);

  link::AgentStatusMsg status;
  status.uav_id = 2;
  status.mission_id = 7;
  status.state = link::Lifecycle::kActive;
  status.model_checksum = "0123456789abcdef";
  status.role = "pursuer";
  status.last_step = 3;
  status.inference_us = 12.5;
  status.detail = "flying";
  msg::AgentStatus st;
  to_msg(status, st);
  write_sample<msg::AgentStatusPubSubType>(dir / "agent_status", 3, st);

  link::MissionStatusMsg ms;
  ms.mission_id = 7;
  ms.step = 25;
  ms.outcome = link::Outcome::kSucceeded;
  ms.return_sum = -12.5;
  ms.literature_return = -4.0;
  ms.uavs = {{0, true, 0, 1, 0}, {1, false, 2, 0, 3}};
  msg::MissionStatus mst;
  to_msg(ms, mst);
  write_sample<msg::MissionStatusPubSubType>(dir / "mission_status", 4, mst);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 || std::string(argv[1]) == "--help") {
    std::printf("usage: %s CORPUS_DIR\nWrites the binary fuzz seeds into CORPUS_DIR/model and "
                "CORPUS_DIR/dds.\n", argv[0]);
    return argc == 2 ? 0 : 2;
  }
  try {
    model_seeds(fs::path(argv[1]) / "model");
    dds_seeds(fs::path(argv[1]) / "dds");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  std::printf("done\n");
  return 0;
}
