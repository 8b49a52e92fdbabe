// Fuzz target: every DDS message a swarm process receives, the way it receives it: the
// bytes of a serialized payload (CDR with its 4-byte encapsulation header) go through the
// registered type support (swarm::dds::CheckedType over the generated PubSubType), then
// through the conversion to the plain struct (swarm::dds::from_msg) and the receiver's
// checks of it (swarm::link::check, which refuses what it must). The first input byte
// picks the topic's type: 0 StepStates, 1 ActionCommand, 2 Mission (and operator
// commands), 3 AgentStatus, 4 MissionStatus. Accepted failures: deserialize returns false,
// from_msg throws DdsError. Anything else that escapes is what a peer could do to a process.
#include <cstdint>
#include <cstring>
#include <exception>
#include <string>

#include "fuzz_support.hpp"
#include "swarm/dds/checked_type.hpp"
#include "swarm/dds/participant.hpp"
#include "swarm/link/messages.hpp"
#include "swarm/link/validate.hpp"
#include "swarm/msg/ActionCommandPubSubTypes.h"
#include "swarm/msg/AgentStatusPubSubTypes.h"
#include "swarm/msg/MissionPubSubTypes.h"
#include "swarm/msg/MissionStatusPubSubTypes.h"
#include "swarm/msg/StepStatesPubSubTypes.h"

namespace {

// What the receiving process does next with the plain struct.
template <typename Plain>
void judge(const Plain& plain) {
  (void)swarm::link::check(plain);
}
void judge(const swarm::link::ActionMsg&) {}  // judged by MissionRun::submit (tested there)
void judge(const swarm::link::MissionInfo& m) {
  // The onboard's reading; a mission in groups that passes it has groups (world/groups.hpp).
  if (swarm::link::check(m).ok() && m.group_size > 0) {
    try {
      (void)swarm::link::groups_of(m);
    } catch (const std::exception& e) {
      swarm::fuzz::unexpected("dds", (std::string("groups_of threw on a checked mission: ") + e.what()).c_str());
    }
  }
  (void)swarm::link::check_command(m);  // the ground station's reading of an operator command
}

template <typename Generated, typename Sample, typename Plain>
void receive(const std::uint8_t* data, std::size_t size) {
  swarm::dds::CheckedType<Generated> type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  Sample sample;
  try {
    if (!type.deserialize(&payload, &sample)) return;
    Plain plain;
    swarm::dds::from_msg(sample, plain);
    judge(plain);
  } catch (const swarm::dds::DdsError&) {
  } catch (const std::exception& e) {
    swarm::fuzz::unexpected("dds", e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1 || size > (1u << 20)) return 0;
  namespace msg = swarm::msg;
  namespace link = swarm::link;
  const std::uint8_t* p = data + 1;
  const std::size_t n = size - 1;
  switch (data[0]) {
    case 0: receive<msg::StepStatesPubSubType, msg::StepStates, link::StepStatesMsg>(p, n); break;
    case 1: receive<msg::ActionCommandPubSubType, msg::ActionCommand, link::ActionMsg>(p, n); break;
    case 2: receive<msg::MissionPubSubType, msg::Mission, link::MissionInfo>(p, n); break;
    case 3: receive<msg::AgentStatusPubSubType, msg::AgentStatus, link::AgentStatusMsg>(p, n); break;
    case 4:
      receive<msg::MissionStatusPubSubType, msg::MissionStatus, link::MissionStatusMsg>(p, n);
      break;
    default: break;
  }
  return 0;
}
