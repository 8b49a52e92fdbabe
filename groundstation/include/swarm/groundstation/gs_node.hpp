// The ground station's DDS adapter: GsLink over Fast DDS. Publishes the mission, the UAV
// states and the mission status; receives actions, agent statuses, operator commands, and
// liveliness changes of the UAVs' status writers. Each uav_id is bound to the writer of its
// first status, a second participant's claim is held until it is a restart or a conflict
// (sender_book.hpp); the mission writer's liveliness is asserted in poll().
#pragma once

#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <utility>
#include <vector>

#include "swarm/dds/participant.hpp"
#include "swarm/groundstation/controller.hpp"
#include "swarm/groundstation/sender_book.hpp"
#include "swarm/link/validate.hpp"

namespace swarm::groundstation {

class GsNode : public GsLink {
 public:
  // Throws dds::DdsError when an entity cannot be created.
  explicit GsNode(const dds::Options& options);
  ~GsNode() override;

  void publish_mission(const link::MissionInfo& m) override;
  void publish_states(const link::StepStatesMsg& states) override;
  void publish_status(const link::MissionStatusMsg& s) override;
  int matched_uavs() const override;
  void poll(std::chrono::steady_clock::time_point until, Inbox& inbox) override;
  void wake() override;
  void expect_actions(int count) override;
  // Received statuses and operator commands refused by link::check (actions are judged by
  // MissionRun::submit and counted per UAV).
  std::uint64_t refused() const { return refused_; }

  // With DDS Security: actions and statuses refused because their uav_id is not the UAV
  // whose partition (and so whose certificate) their writer has. Never applied.
  std::uint64_t rejected_unauthorised() const { return rejected_unauthorised_.load(); }
  // Without DDS Security too: statuses and actions refused because another writer is bound
  // to their uav_id (sender_book.hpp), counted per source. poll()'s thread only.
  const SenderBook& senders() const { return senders_; }

 private:
  // True (and counted) when a sample claiming `uav_id` came from a writer not authorised
  // to speak for it. Only with DDS Security; without it the partition proves nothing.
  bool unauthorised(const eprosima::fastdds::dds::SampleInfo& info, int uav_id);
  // Actions wake poll() only when the step's last expected one is in.
  class ActionListener : public eprosima::fastdds::dds::DataReaderListener {
   public:
    explicit ActionListener(GsNode& node) : node_(node) {}
    void on_data_available(eprosima::fastdds::dds::DataReader*) override {
      if (node_.actions_arrived_.fetch_add(1) + 1 >= node_.actions_expected_.load()) {
        node_.wake();
      }
    }

   private:
    GsNode& node_;
  };

  class Listener : public eprosima::fastdds::dds::DataReaderListener {
   public:
    explicit Listener(GsNode& node) : node_(node) {}
    void on_data_available(eprosima::fastdds::dds::DataReader*) override { node_.wake(); }
    void on_liveliness_changed(
        eprosima::fastdds::dds::DataReader*,
        const eprosima::fastdds::dds::LivelinessChangedStatus& status) override;
    void on_subscription_matched(
        eprosima::fastdds::dds::DataReader*,
        const eprosima::fastdds::dds::SubscriptionMatchedStatus& status) override;

   private:
    GsNode& node_;
  };

  void lost_writer(const eprosima::fastrtps::rtps::InstanceHandle_t& h);
  void matched_writer(const eprosima::fastrtps::rtps::InstanceHandle_t& h);
  void writer_back(const eprosima::fastrtps::rtps::InstanceHandle_t& h);
  void refuse_foreign(const char* what, int uav, const WriterId& from);
  void drain(Inbox& inbox);
  void refuse(const char* what, const link::Refusal& why);

  std::mutex mutex_;
  std::condition_variable cv_;
  bool woken_ = false;
  // Status writers whose liveliness was lost / came back since the last poll; guarded by
  // mutex_ (the listener runs on a DDS thread). The *_taken_ copies are poll()'s.
  std::vector<eprosima::fastrtps::rtps::InstanceHandle_t> lost_;
  std::vector<eprosima::fastrtps::rtps::InstanceHandle_t> back_;
  std::vector<eprosima::fastrtps::rtps::InstanceHandle_t> lost_taken_;
  std::vector<eprosima::fastrtps::rtps::InstanceHandle_t> back_taken_;
  // Status writers matched since the last poll (guarded by mutex_), and those matched but
  // not heard yet (poll()'s): the start waits for their first status (controller.cpp).
  std::vector<eprosima::fastrtps::rtps::InstanceHandle_t> matched_;
  std::vector<eprosima::fastrtps::rtps::InstanceHandle_t> matched_taken_;
  struct Unheard {
    WriterId writer;
    std::int64_t since_ns;
  };
  std::vector<Unheard> unheard_;
  SenderBook senders_{link::kMaxUavs};  // poll()'s thread only
  std::uint64_t changes_seen_ = 0;      // senders_.changes() at the last poll
  link::LogLimit unbound_loss_log_;
  std::chrono::steady_clock::time_point last_assert_{};

  std::atomic<int> actions_expected_{0};
  std::atomic<int> actions_arrived_{0};
  std::atomic<std::uint64_t> rejected_unauthorised_{0};
  Listener listener_;
  ActionListener action_listener_;
  dds::Participant participant_;
  eprosima::fastdds::dds::DataWriter* mission_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* state_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* status_writer_ = nullptr;
  eprosima::fastdds::dds::DataReader* action_reader_ = nullptr;
  eprosima::fastdds::dds::DataReader* agent_reader_ = nullptr;
  eprosima::fastdds::dds::DataReader* command_reader_ = nullptr;
  // Mission statuses of every ground station on the domain: another one's tells this one
  // that a mission flies here already (issue 23); its own writer's are skipped.
  eprosima::fastdds::dds::DataReader* gs_status_reader_ = nullptr;
  WriterId own_status_writer_;

  std::uint64_t refused_ = 0;  // poll()'s thread only
  link::LogLimit refusal_log_;

  msg::StepStates state_sample_;
  msg::ActionCommand action_sample_;
  msg::AgentStatus agent_sample_;
  msg::Mission mission_sample_;
  msg::MissionStatus status_sample_;
  msg::MissionStatus other_status_sample_;
};

}  // namespace swarm::groundstation
