// What every swarm program shares on the DDS side: finding and loading the QoS profile
// file, one participant with its publisher, subscriber and the seven topics (TopicId), and the
// conversions between the generated types and the plain messages of swarm/link.
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "swarm/link/messages.hpp"
#include "swarm/msg/ActionCommand.h"
#include "swarm/msg/AgentStatus.h"
#include "swarm/msg/Mission.h"
#include "swarm/msg/MissionStatus.h"
#include "swarm/msg/ModelDeploy.h"
#include "swarm/msg/StepStates.h"

namespace swarm::dds {

class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The QoS file: `cli_value` when given, else $FASTRTPS_DEFAULT_PROFILES_FILE, else
// <dir of the executable>/../../config/qos/swarm_profiles.xml (build/bin -> source tree).
// Throws DdsError listing the places it looked.
std::string find_qos_file(const std::string& cli_value);

// Profile names in config/qos/swarm_profiles.xml. The participant profile can be changed
// with $SWARM_DDS_PARTICIPANT_PROFILE (e.g. swarm_participant_multihost), never silently.
inline constexpr const char* kParticipantProfile = "swarm_participant";
inline constexpr const char* kStateWriterProfile = "state_writer";
inline constexpr const char* kStateReaderProfile = "state_reader";
inline constexpr const char* kActionWriterProfile = "action_writer";
inline constexpr const char* kActionReaderProfile = "action_reader";
inline constexpr const char* kMissionWriterProfile = "mission_writer";
inline constexpr const char* kMissionReaderProfile = "mission_reader";
inline constexpr const char* kStatusWriterProfile = "status_writer";
inline constexpr const char* kStatusReaderProfile = "status_reader";
inline constexpr const char* kMissionStatusWriterProfile = "mission_status_writer";
inline constexpr const char* kMissionStatusReaderProfile = "mission_status_reader";
// Operator commands (swarm-ctl -> ground station) are Mission samples on their own topic,
// volatile: a command is meant for the ground station running now.
inline constexpr const char* kCommandWriterProfile = "command_writer";
inline constexpr const char* kCommandReaderProfile = "command_reader";
// Model files deployed over the air (swarm-ctl deploy -> UAVs), one instance per UAV.
inline constexpr const char* kDeployWriterProfile = "deploy_writer";
inline constexpr const char* kDeployReaderProfile = "deploy_reader";

// Participant profiles that carry traffic off this host: they need DDS Security
// (Options::keystore) unless Options::insecure says otherwise.
inline constexpr const char* kMultihostProfile = "swarm_participant_multihost";
// Fast DDS Discovery Server on loopback (Options::discovery): the ground station serves,
// the others are clients. The server listens on 127.0.0.1:discovery_server_port(domain).
inline constexpr const char* kServerProfile = "swarm_participant_ds_server";
inline constexpr const char* kClientProfile = "swarm_participant_ds_client";
enum class Discovery { kSimple, kServer, kClient };
// "simple" | "server" | "client"; throws DdsError on anything else.
Discovery discovery_from_string(const std::string& s);
// 7400 + 250 domain + 2: inside the domain's RTPS port range, at an offset no participant uses.
int discovery_server_port(int domain);

struct Options {
  int domain = 0;
  std::string qos_file;              // resolved with find_qos_file()
  std::string topic_prefix = "swarm";  // tests use their own prefix
  std::string name = "swarm";        // participant name, shown by discovery tools
  // The UAV this participant speaks for: its action and status writers publish in the
  // partition "uav<id>" (DDS Security permissions let UAV i write only there). -1: none
  // (such a participant cannot create action or status writers).
  int uav_id = -1;
  // DDS Security (docs/security.md): the keystore made by scripts/swarm-keys and the
  // identity (enclave) to use in it. Empty keystore: no security.
  std::string keystore;
  std::string identity;
  // Allows the multihost profile without security (on purpose, e.g. a closed test network).
  bool insecure = false;
  // Simple discovery (the participant profile), or the Discovery Server profiles.
  Discovery discovery = Discovery::kSimple;
};

// The DDS Security participant properties of `identity` in `keystore` (PKI-DH, Access-
// Permissions, AES-GCM-GMAC). Throws DdsError naming a missing file.
std::vector<std::pair<std::string, std::string>> security_properties(const std::string& keystore,
                                                                     const std::string& identity);

// One participant with a publisher, a subscriber and every topic registered. The
// constructor throws DdsError on any failure; the destructor deletes all entities.
class Participant {
 public:
  explicit Participant(const Options& options);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  enum class TopicId {
    kState, kAction, kMission, kAgentStatus, kMissionStatus, kCommand, kDeploy
  };
  static constexpr int kTopics = 7;

  // Listener may be null; it must outlive the entity (the adapters own both). A writer of
  // actions or statuses speaks for `uav` (partition "uav<uav>"; -1: Options::uav_id): one
  // participant may host several UAVs (swarm-onboard --uav 0-9, without DDS Security).
  eprosima::fastdds::dds::DataWriter* writer(TopicId topic, const char* profile,
                                             eprosima::fastdds::dds::DataWriterListener* l =
                                                 nullptr,
                                             eprosima::fastdds::dds::StatusMask mask =
                                                 eprosima::fastdds::dds::StatusMask::none(),
                                             int uav = -1);
  // Deletes one writer or reader made by this participant (before the participant goes).
  void remove(eprosima::fastdds::dds::DataWriter* w);
  void remove(eprosima::fastdds::dds::DataReader* r);
  eprosima::fastdds::dds::DataReader* reader(TopicId topic, const char* profile,
                                             eprosima::fastdds::dds::DataReaderListener* l =
                                                 nullptr,
                                             eprosima::fastdds::dds::StatusMask mask =
                                                 eprosima::fastdds::dds::StatusMask::none());

  bool secure() const { return secure_; }
  // The UAV id whose partition ("uav<id>") the remote writer `publication` announced, -1
  // when unknown or none. With DDS Security the partition is authorised by the writer's
  // signed permissions, so it says which UAV may speak through that writer.
  int writer_uav(const eprosima::fastrtps::rtps::InstanceHandle_t& publication) const;

 private:
  eprosima::fastdds::dds::Topic* topic(TopicId id);

  // Records each discovered writer's UAV partition (participant discovery callbacks).
  class DiscoveryListener : public eprosima::fastdds::dds::DomainParticipantListener {
   public:
    explicit DiscoveryListener(Participant& p) : p_(p) {}
    void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;

   private:
    Participant& p_;
  };

  bool secure_ = false;
  int uav_id_ = -1;
  DiscoveryListener discovery_listener_{*this};
  mutable std::mutex writers_mutex_;
  std::vector<std::pair<eprosima::fastrtps::rtps::InstanceHandle_t, int>> writer_uav_;

  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  // Partition "uav<id>" (writers of actions and status) and "uav*" (their readers).
  eprosima::fastdds::dds::Publisher* uav_publisher_ = nullptr;
  // Publishers of the other UAVs this participant speaks for (writer(..., uav)).
  std::mutex publishers_mutex_;
  std::vector<std::pair<int, eprosima::fastdds::dds::Publisher*>> more_publishers_;
  eprosima::fastdds::dds::Subscriber* uav_subscriber_ = nullptr;
  eprosima::fastdds::dds::Topic* topics_[kTopics] = {};
};

// Generated <-> plain conversions. from_msg() copies what arrived (enum values too) and
// never throws: the receiver then judges it with link::check (swarm/link/validate.hpp).
// to_msg() throws DdsError on more entries than the IDL bound.
void to_msg(const link::StepStatesMsg& in, msg::StepStates& out);
// Never allocates once out.uavs has room for the entries (reserve in the configure phase).
void from_msg(const msg::StepStates& in, link::StepStatesMsg& out);
void to_msg(const link::ActionMsg& in, msg::ActionCommand& out);
void from_msg(const msg::ActionCommand& in, link::ActionMsg& out);
void to_msg(const link::MissionInfo& in, msg::Mission& out);
void from_msg(const msg::Mission& in, link::MissionInfo& out);
void to_msg(const link::AgentStatusMsg& in, msg::AgentStatus& out);
void from_msg(const msg::AgentStatus& in, link::AgentStatusMsg& out);
void to_msg(const link::MissionStatusMsg& in, msg::MissionStatus& out);
void from_msg(const msg::MissionStatus& in, link::MissionStatusMsg& out);

}  // namespace swarm::dds
