#include "swarm/groundstation/gs_node.hpp"

#include <fastdds/dds/core/status/LivelinessChangedStatus.hpp>
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <algorithm>
#include <cstdio>

namespace swarm::groundstation {

namespace fdds = eprosima::fastdds::dds;
using TopicId = dds::Participant::TopicId;

GsNode::GsNode(const dds::Options& options)
    : listener_(*this), action_listener_(*this), participant_(options) {
  mission_writer_ = participant_.writer(TopicId::kMission, dds::kMissionWriterProfile);
  state_writer_ = participant_.writer(TopicId::kState, dds::kStateWriterProfile);
  status_writer_ = participant_.writer(TopicId::kMissionStatus, dds::kMissionStatusWriterProfile);
  action_reader_ = participant_.reader(TopicId::kAction, dds::kActionReaderProfile, &action_listener_,
                                       fdds::StatusMask::data_available());
  agent_reader_ = participant_.reader(
      TopicId::kAgentStatus, dds::kStatusReaderProfile, &listener_,
      fdds::StatusMask::data_available() << fdds::StatusMask::liveliness_changed()
                                         << fdds::StatusMask::subscription_matched());
  command_reader_ = participant_.reader(TopicId::kCommand, dds::kCommandReaderProfile, &listener_,
                                        fdds::StatusMask::data_available());
  state_sample_.uavs().reserve(128);  // StepStates.idl bound: publishing never allocates
}

GsNode::~GsNode() {
  action_reader_->set_listener(nullptr);
  agent_reader_->set_listener(nullptr);
  command_reader_->set_listener(nullptr);
  // Let the UAVs get the final mission (abort) and status before the entities go.
  const eprosima::fastrtps::Duration_t ack(0, 300000000);
  mission_writer_->wait_for_acknowledgments(ack);
  status_writer_->wait_for_acknowledgments(ack);
}

void GsNode::Listener::on_liveliness_changed(fdds::DataReader*,
                                             const fdds::LivelinessChangedStatus& status) {
  if (status.not_alive_count_change > 0) node_.lost_writer(status.last_publication_handle);
}

void GsNode::Listener::on_subscription_matched(fdds::DataReader*,
                                               const fdds::SubscriptionMatchedStatus& status) {
  // A UAV whose process ended cleanly unmatches instead of losing liveliness.
  if (status.current_count_change < 0) node_.lost_writer(status.last_publication_handle);
}

void GsNode::lost_writer(const eprosima::fastrtps::rtps::InstanceHandle_t& h) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    lost_.push_back(h);
    woken_ = true;
  }
  cv_.notify_one();
}

void GsNode::wake() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    woken_ = true;
  }
  cv_.notify_one();
}

void GsNode::expect_actions(int count) {
  actions_arrived_ = 0;
  actions_expected_ = count;
}

void GsNode::publish_mission(const link::MissionInfo& m) {
  dds::to_msg(m, mission_sample_);
  mission_writer_->write(&mission_sample_);
}

void GsNode::publish_states(const link::StepStatesMsg& states) {
  dds::to_msg(states, state_sample_);
  state_writer_->write(&state_sample_);
}

void GsNode::publish_status(const link::MissionStatusMsg& s) {
  dds::to_msg(s, status_sample_);
  status_writer_->write(&status_sample_);
}

int GsNode::matched_uavs() const {
  fdds::PublicationMatchedStatus pub;
  state_writer_->get_publication_matched_status(pub);
  fdds::SubscriptionMatchedStatus sub;
  action_reader_->get_subscription_matched_status(sub);
  return std::min(pub.current_count, sub.current_count);
}

void GsNode::poll(std::chrono::steady_clock::time_point until, Inbox& inbox) {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait_until(lock, until, [this] { return woken_; });
    woken_ = false;
  }
  drain(inbox);
}

void GsNode::refuse(const char* what, const link::Refusal& why) {
  ++refused_;
  if (refusal_log_.admit()) {
    std::fprintf(stderr, "swarm-groundstation: refused a %s: %s (%llu refused in all)\n", what,
                 why.what(), static_cast<unsigned long long>(refused_));
  }
}

void GsNode::drain(Inbox& inbox) {
  fdds::SampleInfo info;
  while (agent_reader_->take_next_sample(&agent_sample_, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    link::AgentStatusMsg& s = inbox.next_status();
    dds::from_msg(agent_sample_, s);
    if (const link::Refusal why = link::check(s)) {
      --inbox.status_count;  // the slot is reused by the next one
      refuse("UAV status", why);
      continue;
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const auto known = std::find_if(writer_uav_.begin(), writer_uav_.end(), [&](const auto& e) {
        return e.first == info.publication_handle;
      });
      if (known == writer_uav_.end()) writer_uav_.emplace_back(info.publication_handle, s.uav_id);
    }
  }
  while (action_reader_->take_next_sample(&action_sample_, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    dds::from_msg(action_sample_, inbox.actions.emplace_back());
  }
  while (command_reader_->take_next_sample(&mission_sample_, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    link::MissionInfo c;
    dds::from_msg(mission_sample_, c);
    if (const link::Refusal why = link::check_command(c)) {
      refuse("operator command", why);
      continue;
    }
    inbox.commands.push_back(std::move(c));
  }
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& h : lost_) {
    for (const auto& e : writer_uav_) {
      if (e.first == h) inbox.lost.push_back(e.second);
    }
  }
  lost_.clear();
}

}  // namespace swarm::groundstation
