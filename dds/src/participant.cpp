#include "swarm/dds/participant.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/dds/topic/qos/TopicQos.hpp>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "swarm/dds/checked_type.hpp"
#include "swarm/msg/ActionCommandPubSubTypes.h"
#include "swarm/msg/ActionCommandTypeObject.h"
#include "swarm/msg/AgentStatusPubSubTypes.h"
#include "swarm/msg/AgentStatusTypeObject.h"
#include "swarm/msg/MissionPubSubTypes.h"
#include "swarm/msg/MissionStatusPubSubTypes.h"
#include "swarm/msg/MissionStatusTypeObject.h"
#include "swarm/msg/MissionTypeObject.h"
#include "swarm/msg/StepStatesPubSubTypes.h"
#include "swarm/msg/StepStatesTypeObject.h"
#include "swarm/msg/UavStateTypeObject.h"

namespace swarm::dds {

namespace fdds = eprosima::fastdds::dds;
namespace fs = std::filesystem;

std::string find_qos_file(const std::string& cli_value) {
  std::string tried;
  auto usable = [&tried](const std::string& path, const char* from) {
    tried += "\n  " + path + " (" + from + ")";
    std::error_code ec;
    return fs::is_regular_file(path, ec);
  };
  if (!cli_value.empty()) {
    if (usable(cli_value, "--qos")) return cli_value;
    throw DdsError("QoS profile file not found: " + cli_value + " (--qos)");
  }
  if (const char* env = std::getenv("FASTRTPS_DEFAULT_PROFILES_FILE"); env && *env) {
    if (usable(env, "$FASTRTPS_DEFAULT_PROFILES_FILE")) return env;
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path beside = exe.parent_path() / ".." / ".." / "config" / "qos" /
                            "swarm_profiles.xml";
    if (usable(beside.lexically_normal().string(), "relative to the executable")) {
      return beside.lexically_normal().string();
    }
  }
  throw DdsError("QoS profile file swarm_profiles.xml not found; looked at:" + tried +
                 "\n  pass --qos FILE or set FASTRTPS_DEFAULT_PROFILES_FILE");
}

namespace {

const char* topic_suffix(Participant::TopicId id) {
  switch (id) {
    case Participant::TopicId::kState: return "step_states";
    case Participant::TopicId::kAction: return "action";
    case Participant::TopicId::kMission: return "mission";
    case Participant::TopicId::kAgentStatus: return "agent_status";
    case Participant::TopicId::kMissionStatus: return "mission_status";
    case Participant::TopicId::kCommand: return "operator_command";
  }
  return "?";
}

fdds::TypeSupport type_of(Participant::TopicId id) {
  switch (id) {
    case Participant::TopicId::kState:
      return fdds::TypeSupport(new CheckedType<msg::StepStatesPubSubType>());
    case Participant::TopicId::kAction:
      return fdds::TypeSupport(new CheckedType<msg::ActionCommandPubSubType>());
    case Participant::TopicId::kMission:
    case Participant::TopicId::kCommand: return fdds::TypeSupport(new CheckedType<msg::MissionPubSubType>());
    case Participant::TopicId::kAgentStatus:
      return fdds::TypeSupport(new CheckedType<msg::AgentStatusPubSubType>());
    case Participant::TopicId::kMissionStatus:
      return fdds::TypeSupport(new CheckedType<msg::MissionStatusPubSubType>());
  }
  return fdds::TypeSupport();
}

}  // namespace

Participant::Participant(const Options& options) {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  if (factory->load_XML_profiles_file(options.qos_file) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("cannot load QoS profiles from " + options.qos_file);
  }
  std::string profile = kParticipantProfile;
  if (const char* env = std::getenv("SWARM_DDS_PARTICIPANT_PROFILE"); env && *env) profile = env;
  fdds::DomainParticipantQos pqos;
  if (factory->get_participant_qos_from_profile(profile, pqos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("QoS file " + options.qos_file + " has no participant profile " + profile);
  }
  pqos.name(options.name);
  // Type objects are registered (for content filters and tools) once, before any
  // participant exists: Fast DDS 2.9's TypeObjectFactory is not safe against discovery
  // threads using it at the same time (seen as a crash in check_and_notify_type_discovery).
  static const bool registered = [] {
    registerUavStateTypes();  // nested in StepStates
    registerStepStatesTypes();
    registerActionCommandTypes();
    registerMissionTypes();
    registerAgentStatusTypes();
    registerMissionStatusTypes();
    return true;
  }();
  (void)registered;
  participant_ = factory->create_participant(options.domain, pqos);
  if (!participant_) {
    throw DdsError("cannot create a DDS participant on domain " + std::to_string(options.domain));
  }
  try {
    publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    if (!publisher_ || !subscriber_) throw DdsError("cannot create publisher/subscriber");
    for (int i = 0; i < 6; ++i) {
      const auto id = static_cast<TopicId>(i);
      fdds::TypeSupport type = type_of(id);
      // Type objects stay local: sending them makes every remote participant build dynamic
      // types on its discovery threads, the racy path above. Our peers know the types.
      type->auto_fill_type_object(false);
      type->auto_fill_type_information(false);
      // Registering the same type twice (Mission for two topics) is accepted.
      type.register_type(participant_);
      const std::string name = options.topic_prefix + "/" + topic_suffix(id);
      topics_[i] = participant_->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
      if (!topics_[i]) throw DdsError("cannot create topic " + name);
    }
  } catch (...) {
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    throw;
  }
}

Participant::~Participant() {
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

fdds::Topic* Participant::topic(TopicId id) { return topics_[static_cast<int>(id)]; }

fdds::DataWriter* Participant::writer(TopicId id, const char* profile,
                                      fdds::DataWriterListener* l, fdds::StatusMask mask) {
  fdds::DataWriter* w = publisher_->create_datawriter_with_profile(topic(id), profile, l, mask);
  if (!w) throw DdsError(std::string("cannot create data writer with profile ") + profile);
  return w;
}

fdds::DataReader* Participant::reader(TopicId id, const char* profile,
                                      fdds::DataReaderListener* l, fdds::StatusMask mask) {
  fdds::DataReader* r = subscriber_->create_datareader_with_profile(topic(id), profile, l, mask);
  if (!r) throw DdsError(std::string("cannot create data reader with profile ") + profile);
  return r;
}

}  // namespace swarm::dds
