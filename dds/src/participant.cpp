#include "swarm/dds/participant.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/dds/topic/qos/TopicQos.hpp>

#include <unistd.h>

#include <algorithm>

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
#include "swarm/msg/ModelDeployPubSubTypes.h"
#include "swarm/msg/ModelDeployTypeObject.h"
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
    // Set on purpose: a wrong path is an error, never a silent fallback to another profile.
    if (usable(env, "$FASTRTPS_DEFAULT_PROFILES_FILE")) return env;
    throw DdsError("QoS profile file not found: " + std::string(env) +
                   " ($FASTRTPS_DEFAULT_PROFILES_FILE; fix or unset it, or pass --qos FILE)");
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
    case Participant::TopicId::kDeploy: return "model_deploy";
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
    case Participant::TopicId::kDeploy:
      return fdds::TypeSupport(new CheckedType<msg::ModelDeployPubSubType>());
  }
  return fdds::TypeSupport();
}

// "uav<N>" -> N (0..127), else -1.
int uav_of_partition(const std::string& name) {
  if (name.size() < 4 || name.size() > 6 || name.compare(0, 3, "uav") != 0) return -1;
  int id = 0;
  for (std::size_t i = 3; i < name.size(); ++i) {
    if (name[i] < '0' || name[i] > '9') return -1;
    id = id * 10 + (name[i] - '0');
  }
  return id <= 127 ? id : -1;
}

bool uav_topic(Participant::TopicId id) {
  return id == Participant::TopicId::kAction || id == Participant::TopicId::kAgentStatus;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> security_properties(const std::string& keystore,
                                                                     const std::string& identity) {
  std::error_code ec;
  const fs::path ks = fs::absolute(keystore, ec);
  if (!fs::is_directory(ks, ec)) {
    throw DdsError("keystore " + keystore + " not found (make one with scripts/swarm-keys init)");
  }
  if (identity.empty()) throw DdsError("keystore " + keystore + ": no identity chosen");
  const fs::path enclave = ks / "enclaves" / identity;
  if (!fs::is_directory(enclave, ec)) {
    throw DdsError("keystore " + keystore + " has no identity " + identity + " (" +
                   enclave.string() + "; add it with scripts/swarm-keys add-uav / add-operator)");
  }
  const auto file = [&ec](const fs::path& p) {
    if (!fs::is_regular_file(p, ec)) throw DdsError("keystore file missing: " + p.string());
    return "file://" + p.string();
  };
  const std::string ca = file(ks / "public" / "ca.cert.pem");
  const std::string auth = "dds.sec.auth.builtin.PKI-DH.";
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  return {
      {"dds.sec.auth.plugin", "builtin.PKI-DH"},
      {auth + "identity_ca", ca},
      {auth + "identity_certificate", file(enclave / "cert.pem")},
      {auth + "private_key", file(enclave / "key.pem")},
      {"dds.sec.access.plugin", "builtin.Access-Permissions"},
      {access + "permissions_ca", ca},
      {access + "governance", file(ks / "public" / "governance.p7s")},
      {access + "permissions", file(enclave / "permissions.p7s")},
      {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"},
  };
}

void Participant::DiscoveryListener::on_publisher_discovery(
    fdds::DomainParticipant*, eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) {
  using Status = eprosima::fastrtps::rtps::WriterDiscoveryInfo::DISCOVERY_STATUS;
  const eprosima::fastrtps::rtps::InstanceHandle_t handle(info.info.guid());
  int uav = -1;
  if (info.status == Status::DISCOVERED_WRITER || info.status == Status::CHANGED_QOS_WRITER) {
    // A writer in several partitions speaks for none (ours use exactly one).
    const std::vector<std::string> names = info.info.m_qos.m_partition.names();
    if (names.size() == 1) uav = uav_of_partition(names[0]);
  }
  std::lock_guard<std::mutex> lock(p_.writers_mutex_);
  auto& w = p_.writer_uav_;
  w.erase(std::remove_if(w.begin(), w.end(), [&](const auto& e) { return e.first == handle; }),
          w.end());
  if (uav >= 0 && w.size() < 4096) w.emplace_back(handle, uav);  // bounded: untrusted peers
}

int Participant::writer_uav(const eprosima::fastrtps::rtps::InstanceHandle_t& publication) const {
  std::lock_guard<std::mutex> lock(writers_mutex_);
  for (const auto& e : writer_uav_) {
    if (e.first == publication) return e.second;
  }
  return -1;
}

Discovery discovery_from_string(const std::string& s) {
  if (s == "simple") return Discovery::kSimple;
  if (s == "server") return Discovery::kServer;
  if (s == "client") return Discovery::kClient;
  throw DdsError("discovery '" + s + "': give simple, server or client");
}

int discovery_server_port(int domain) { return 7400 + 250 * domain + 2; }

Participant::Participant(const Options& options) : uav_id_(options.uav_id) {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  if (factory->load_XML_profiles_file(options.qos_file) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("cannot load QoS profiles from " + options.qos_file +
                   " (not a valid Fast DDS profiles XML; the XMLPARSER lines above say why)");
  }
  std::string profile = kParticipantProfile;
  if (const char* env = std::getenv("SWARM_DDS_PARTICIPANT_PROFILE"); env && *env) profile = env;
  if (options.discovery != Discovery::kSimple) {
    if (profile != kParticipantProfile) {
      throw DdsError("the Discovery Server profiles are loopback only: not with "
                     "$SWARM_DDS_PARTICIPANT_PROFILE=" + profile);
    }
    profile = options.discovery == Discovery::kServer ? kServerProfile : kClientProfile;
  }
  fdds::DomainParticipantQos pqos;
  if (factory->get_participant_qos_from_profile(profile, pqos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("QoS file " + options.qos_file + " has no participant profile " + profile);
  }
  pqos.name(options.name);
  if (options.discovery != Discovery::kSimple) {
    // The server's port belongs to the domain, so two domains' servers never meet.
    const auto port = static_cast<std::uint32_t>(discovery_server_port(options.domain));
    auto& builtin = pqos.wire_protocol().builtin;
    if (options.discovery == Discovery::kServer) {
      for (auto& l : builtin.metatrafficUnicastLocatorList) l.port = port;
    } else {
      for (auto& server : builtin.discovery_config.m_DiscoveryServers) {
        for (auto& l : server.metatrafficUnicastLocatorList) l.port = port;
      }
    }
  }
  if (!options.keystore.empty()) {
    for (const auto& [key, value] : security_properties(options.keystore, options.identity)) {
      pqos.properties().properties().emplace_back(key, value);
    }
    // $SWARM_DDS_SECURITY_LOG=FILE: the security plugins' own log (why a handshake or a
    // permission check failed), which Fast DDS does not print otherwise.
    if (const char* log = std::getenv("SWARM_DDS_SECURITY_LOG"); log && *log) {
      auto& props = pqos.properties().properties();
      props.emplace_back("dds.sec.log.plugin", "builtin.DDS_LogTopic");
      props.emplace_back("dds.sec.log.builtin.DDS_LogTopic.logging_level", "DEBUG_LEVEL");
      props.emplace_back("dds.sec.log.builtin.DDS_LogTopic.log_file", log);
    }
    secure_ = true;
  } else if (profile == kMultihostProfile && !options.insecure) {
    throw DdsError(std::string("participant profile ") + kMultihostProfile +
                   " carries traffic off this host: give a keystore (--security DIR, see "
                   "docs/security.md) or --insecure to run it without DDS Security");
  }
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
    registerModelDeployTypes();
    return true;
  }();
  (void)registered;
  // Status mask none: the listener only gets the discovery callbacks (not masked).
  participant_ = factory->create_participant(options.domain, pqos, &discovery_listener_,
                                             fdds::StatusMask::none());
  if (!participant_) {
    throw DdsError("cannot create a DDS participant on domain " + std::to_string(options.domain) +
                   (secure_ ? " with identity " + options.identity + " of keystore " +
                                  options.keystore + " (certificate, key or signed files invalid?)"
                            : std::string()));
  }
  try {
    publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    fdds::SubscriberQos uav_sub = fdds::SUBSCRIBER_QOS_DEFAULT;
    uav_sub.partition().push_back("uav*");
    uav_subscriber_ = participant_->create_subscriber(uav_sub);
    if (!publisher_ || !subscriber_ || !uav_subscriber_) {
      throw DdsError("cannot create publisher/subscriber");
    }
    if (uav_id_ >= 0) {
      fdds::PublisherQos uav_pub = fdds::PUBLISHER_QOS_DEFAULT;
      uav_pub.partition().push_back(("uav" + std::to_string(uav_id_)).c_str());
      uav_publisher_ = participant_->create_publisher(uav_pub);
      if (!uav_publisher_) throw DdsError("cannot create the publisher of uav partition");
    }
    for (int i = 0; i < kTopics; ++i) {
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
                                      fdds::DataWriterListener* l, fdds::StatusMask mask,
                                      int uav) {
  fdds::Publisher* pub = publisher_;
  if (uav_topic(id) && uav >= 0 && uav != uav_id_) {
    if (secure_) {
      throw DdsError("a secure participant speaks for one UAV only (its identity's permissions)");
    }
    std::lock_guard<std::mutex> lock(publishers_mutex_);
    pub = nullptr;
    for (const auto& [u, p] : more_publishers_) {
      if (u == uav) pub = p;
    }
    if (!pub) {
      fdds::PublisherQos uav_pub = fdds::PUBLISHER_QOS_DEFAULT;
      uav_pub.partition().push_back(("uav" + std::to_string(uav)).c_str());
      pub = participant_->create_publisher(uav_pub);
      if (!pub) throw DdsError("cannot create the publisher of partition uav" + std::to_string(uav));
      more_publishers_.emplace_back(uav, pub);
    }
  } else if (uav_topic(id)) {
    if (!uav_publisher_) {
      throw DdsError(std::string("a writer of ") + topic(id)->get_name() +
                     " needs the UAV id it speaks for (dds::Options::uav_id)");
    }
    pub = uav_publisher_;
  }
  fdds::DataWriter* w = pub->create_datawriter_with_profile(topic(id), profile, l, mask);
  if (!w) {
    throw DdsError(std::string("cannot create data writer with profile ") + profile + " on " +
                   topic(id)->get_name() + (secure_ ? " (not allowed by the permissions?)" : ""));
  }
  return w;
}

void Participant::remove(fdds::DataWriter* w) {
  if (w) const_cast<fdds::Publisher*>(w->get_publisher())->delete_datawriter(w);
}

void Participant::remove(fdds::DataReader* r) {
  if (r) const_cast<fdds::Subscriber*>(r->get_subscriber())->delete_datareader(r);
}

fdds::DataReader* Participant::reader(TopicId id, const char* profile,
                                      fdds::DataReaderListener* l, fdds::StatusMask mask) {
  fdds::Subscriber* sub = uav_topic(id) ? uav_subscriber_ : subscriber_;
  // Every reader sees the whole topic: a UAV's deploy reader too, which ignores the other
  // UAVs' models (OnboardNode). A content filter on uav_id (Fast DDS 2.9) stalled the
  // delivery of models larger than one datagram and the UAVs' statuses with it.
  fdds::TopicDescription* description = topic(id);
  fdds::DataReader* r = sub->create_datareader_with_profile(description, profile, l, mask);
  if (!r) {
    throw DdsError(std::string("cannot create data reader with profile ") + profile + " on " +
                   topic(id)->get_name() + (secure_ ? " (not allowed by the permissions?)" : ""));
  }
  return r;
}

}  // namespace swarm::dds
