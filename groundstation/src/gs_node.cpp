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

// Liveliness changes kept between two polls: twice the IDL's UAVs (restarted processes).
constexpr std::size_t kMaxWriters = 2 * static_cast<std::size_t>(link::kMaxUavs);
// The mission writer's liveliness (MANUAL_BY_TOPIC, 500 ms lease, config/qos) is asserted
// this often from poll(), so the onboard processes see a dead or hung ground station.
constexpr std::chrono::milliseconds kAssertPeriod{50};

WriterId writer_id(const eprosima::fastrtps::rtps::InstanceHandle_t& h) {
  WriterId w;
  const eprosima::fastrtps::rtps::octet* v = h.value;  // participant prefix, entity id
  std::copy(v, v + 16, w.guid.begin());
  return w;
}

GsNode::GsNode(const dds::Options& options)
    : listener_(*this), action_listener_(*this), participant_(options) {
  // Before any reader exists: its listener may run (writer_lost/_back) as soon as it is
  // created, on a Fast DDS thread (TSan found the reserve racing with writer_back).
  state_sample_.uavs().reserve(128);  // StepStates.idl bound: publishing never allocates
  lost_.reserve(kMaxWriters);
  back_.reserve(kMaxWriters);
  lost_taken_.reserve(kMaxWriters);
  back_taken_.reserve(kMaxWriters);
  matched_.reserve(kMaxWriters);
  matched_taken_.reserve(kMaxWriters);
  unheard_.reserve(kMaxWriters);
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
  const eprosima::fastrtps::rtps::GUID_t own = status_writer_->guid();
  std::copy(own.guidPrefix.value, own.guidPrefix.value + 12, own_status_writer_.guid.begin());
  std::copy(own.entityId.value, own.entityId.value + 4, own_status_writer_.guid.begin() + 12);
  // Transient-local (config/qos): a ground station that starts late hears the last status
  // of one already on the domain as soon as they match.
  other_status_sample_.uavs().reserve(128);  // MissionStatus.idl bound: taking never allocates
  try {
    gs_status_reader_ =
        participant_.reader(TopicId::kMissionStatus, dds::kMissionStatusReaderProfile, &listener_,
                            fdds::StatusMask::data_available());
  } catch (const dds::DdsError& e) {
    // A keystore made before this reader (scripts/swarm-keys): fly, without the check.
    if (!participant_.secure()) throw;
    std::fprintf(stderr,
                 "swarm-groundstation: warning: %s; another ground station on the "
                 "domain goes unnoticed (make the keys again with scripts/swarm-keys)\n",
                 e.what());
  }
}

GsNode::~GsNode() {
  action_reader_->set_listener(nullptr);
  agent_reader_->set_listener(nullptr);
  command_reader_->set_listener(nullptr);
  if (gs_status_reader_) gs_status_reader_->set_listener(nullptr);
  // Let the UAVs get the final mission (abort) and status before the entities go.
  const eprosima::fastrtps::Duration_t ack(0, 300000000);
  mission_writer_->wait_for_acknowledgments(ack);
  status_writer_->wait_for_acknowledgments(ack);
}

void GsNode::Listener::on_liveliness_changed(fdds::DataReader*,
                                             const fdds::LivelinessChangedStatus& status) {
  if (status.not_alive_count_change > 0) {
    node_.lost_writer(status.last_publication_handle);
  } else if (status.alive_count_change > 0) {
    node_.writer_back(status.last_publication_handle);
  }
}

void GsNode::Listener::on_subscription_matched(fdds::DataReader*,
                                               const fdds::SubscriptionMatchedStatus& status) {
  // A UAV whose process ended cleanly unmatches instead of losing liveliness.
  if (status.current_count_change < 0) node_.lost_writer(status.last_publication_handle);
  if (status.current_count_change > 0) node_.matched_writer(status.last_publication_handle);
}

void GsNode::matched_writer(const eprosima::fastrtps::rtps::InstanceHandle_t& h) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (matched_.size() < kMaxWriters) matched_.push_back(h);
    woken_ = true;
  }
  cv_.notify_one();
}

void GsNode::lost_writer(const eprosima::fastrtps::rtps::InstanceHandle_t& h) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (lost_.size() < kMaxWriters) lost_.push_back(h);
    woken_ = true;
  }
  cv_.notify_one();
}

void GsNode::writer_back(const eprosima::fastrtps::rtps::InstanceHandle_t& h) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (back_.size() < kMaxWriters) back_.push_back(h);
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
  const auto now = std::chrono::steady_clock::now();
  if (now - last_assert_ >= kAssertPeriod) {
    mission_writer_->assert_liveliness();
    last_assert_ = now;
  }
  {
    std::unique_lock<std::mutex> lock(mutex_);
    // Never longer than the assertion period: the caller polls again (it loops to `until`).
    cv_.wait_until(lock, std::min(until, last_assert_ + kAssertPeriod), [this] { return woken_; });
    woken_ = false;
  }
  drain(inbox);
}

bool GsNode::unauthorised(const fdds::SampleInfo& info, int uav_id) {
  if (!participant_.secure() || participant_.writer_uav(info.publication_handle) == uav_id) {
    return false;
  }
  const std::uint64_t n = rejected_unauthorised_.fetch_add(1) + 1;
  if ((n & (n - 1)) == 0) {  // 1st, 2nd, 4th, 8th...: the log stays short under a flood
    std::fprintf(stderr,
                 "swarm-groundstation: refused a sample for uav %d from a writer not "
                 "authorised for it (partition uav%d); %llu refused so far\n",
                 uav_id, participant_.writer_uav(info.publication_handle),
                 static_cast<unsigned long long>(n));
  }
  return true;
}

void GsNode::refuse_foreign(const char* what, int uav, const WriterId& from) {
  const std::uint64_t n = senders_.last_source_count();
  if (n == 0 || (n & (n - 1)) != 0) return;  // 1st, 2nd, 4th, 8th... from this source
  std::fprintf(stderr,
               "swarm-groundstation: refused a %s for uav %d from participant %s: uav %d is "
               "bound to the writer of its first status; %llu refused from this source\n",
               what, uav, from.participant_hex().c_str(), uav, static_cast<unsigned long long>(n));
}

void GsNode::refuse(const char* what, const link::Refusal& why) {
  ++refused_;
  if (refusal_log_.admit()) {
    std::fprintf(stderr, "swarm-groundstation: refused a %s: %s (%llu refused in all)\n", what,
                 why.what(), static_cast<unsigned long long>(refused_));
  }
}

namespace {

// Takes at most `budget` samples from `reader` into `sample`, calling use(info) for the valid
// ones. Returns true when the budget ran out (samples may be left).
template <typename Sample, typename Use>
bool take_some(fdds::DataReader* reader, Sample& sample, std::size_t budget, Use&& use) {
  if (budget == 0) return false;  // no room at all: leave everything to DDS
  fdds::SampleInfo info;
  for (; budget > 0; --budget) {
    if (reader->take_next_sample(&sample, &info) != ReturnCode_t::RETCODE_OK) return false;
    if (info.valid_data) use(info);
  }
  return true;
}

}  // namespace

// A bounded amount of work per poll: each reader gives at most twice what the inbox has
// room for (the excess of a flood is taken and dropped, counted by the inbox, so fresh
// samples are not stuck behind it); what is left makes the next poll return at once.
void GsNode::drain(Inbox& inbox) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    lost_taken_.assign(lost_.begin(), lost_.end());  // within the reserved room
    back_taken_.assign(back_.begin(), back_.end());
    matched_taken_.assign(matched_.begin(), matched_.end());
    lost_.clear();
    back_.clear();
    matched_.clear();
  }
  const std::int64_t now_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                  std::chrono::steady_clock::now().time_since_epoch())
                                  .count();
  // Status writers matched but not heard yet (their first, transient-local, status is on
  // its way): the start waits for them, at most a claim window each (one that never writes).
  for (const auto& h : matched_taken_) {
    if (unheard_.size() < unheard_.capacity()) unheard_.push_back({writer_id(h), now_ns});
  }
  const auto heard = [this](const WriterId& w) {
    unheard_.erase(std::remove_if(unheard_.begin(), unheard_.end(),
                                  [&](const Unheard& u) { return u.writer == w; }),
                   unheard_.end());
  };
  unheard_.erase(std::remove_if(unheard_.begin(), unheard_.end(),
                                [&](const Unheard& u) {
                                  return now_ns - u.since_ns >= SenderBook::kClaimWindowNs;
                                }),
                 unheard_.end());
  // Losses before this poll's statuses: a new writer's first status in the same poll as the
  // old writer's loss is a rejoin, not a forgery.
  for (const auto& h : lost_taken_) {
    const WriterId w = writer_id(h);
    heard(w);
    const std::vector<int>& uavs = senders_.on_writer_lost(w);
    for (int uav : uavs) inbox.add_lost(uav);
    // A restart inside the old writer's lease: the new process's held status and its
    // answer to the step in flight are used now, as if they had come after the loss.
    for (int uav : senders_.promoted()) {
      std::fprintf(stderr, "swarm-groundstation: uav %d: its old writer is lost; the "
                           "participant that claimed it meanwhile speaks for it now: a "
                           "restart\n", uav);
      inbox.add_rejoined(uav);
      if (const link::AgentStatusMsg* held = senders_.held_status(uav)) {
        if (link::AgentStatusMsg* slot = inbox.next_status()) *slot = *held;
      }
      if (const link::ActionMsg* held = senders_.held_action(uav)) {
        if (link::ActionMsg* slot = inbox.add_action(uav)) *slot = *held;
      }
    }
    if (uavs.empty() && unbound_loss_log_.admit()) {
      std::fprintf(stderr, "swarm-groundstation: ignored the liveliness loss of a status writer "
                           "bound to no UAV (participant %s; %llu such so far)\n",
                   w.participant_hex().c_str(),
                   static_cast<unsigned long long>(unbound_loss_log_.total()));
    }
  }
  for (const auto& h : back_taken_) {
    for (int uav : senders_.on_writer_back(writer_id(h))) inbox.add_rejoined(uav);
  }
  bool more = take_some(agent_reader_, agent_sample_, 2 * inbox.statuses.size(),
                        [&](const fdds::SampleInfo& info) {
    if (unauthorised(info, agent_sample_.uav_id())) return;
    link::AgentStatusMsg* s = inbox.next_status();
    if (!s) return;
    dds::from_msg(agent_sample_, *s);
    if (const link::Refusal why = link::check(*s)) {
      --inbox.status_count;  // the slot is reused by the next one
      refuse("UAV status", why);
      return;
    }
    const WriterId w = writer_id(info.publication_handle);
    heard(w);
    switch (senders_.on_status(s->uav_id, w, *s, now_ns)) {
      case StatusVerdict::kForeign:
        --inbox.status_count;
        refuse_foreign("status", s->uav_id, w);
        return;
      case StatusVerdict::kClaimed:
        --inbox.status_count;
        std::fprintf(stderr, "swarm-groundstation: uav %d is claimed by participant %s too; "
                             "held until one of the two is lost (a restart) or both are still "
                             "alive after %.1f s (a conflict)\n",
                     s->uav_id, w.participant_hex().c_str(),
                     1e-9 * static_cast<double>(SenderBook::kClaimWindowNs));
        return;
      case StatusVerdict::kHeld:
        --inbox.status_count;
        return;
      case StatusVerdict::kRebound:
        std::fprintf(stderr, "swarm-groundstation: uav %d speaks through a new writer "
                             "(participant %s) after its old one was lost: a restart\n",
                     s->uav_id, w.participant_hex().c_str());
        inbox.add_rejoined(s->uav_id);
        return;
      case StatusVerdict::kBound:
      case StatusVerdict::kAccepted: return;
    }
  });
  more |= take_some(action_reader_, action_sample_, 2 * inbox.actions.capacity(),
                    [&](const fdds::SampleInfo& info) {
    if (unauthorised(info, action_sample_.uav_id())) return;
    const WriterId w = writer_id(info.publication_handle);
    link::ActionMsg a;
    dds::from_msg(action_sample_, a);
    switch (senders_.on_action(a, w)) {
      case ActionVerdict::kRefused: refuse_foreign("action", a.uav_id, w); return;
      case ActionVerdict::kHeld: return;
      case ActionVerdict::kUse:
        if (link::ActionMsg* slot = inbox.add_action(a.uav_id)) *slot = a;
        return;
    }
  });
  more |= take_some(command_reader_, mission_sample_, 2 * inbox.commands.capacity(),
                    [&](const fdds::SampleInfo&) {
    link::MissionInfo* c = inbox.add_command();
    if (!c) return;
    dds::from_msg(mission_sample_, *c);
    if (const link::Refusal why = link::check_command(*c)) {
      inbox.commands.pop_back();
      refuse("operator command", why);
    }
  });
  if (gs_status_reader_) {  // null: the permissions do not let it read (see the constructor)
    more |=
        take_some(gs_status_reader_, other_status_sample_, 8, [&](const fdds::SampleInfo& info) {
          const WriterId w = writer_id(info.publication_handle);
          if (w.same_participant(own_status_writer_)) return;
          const auto outcome = static_cast<std::uint32_t>(other_status_sample_.outcome());
          inbox.other_ground_station = true;
          inbox.other_mission_id = other_status_sample_.mission_id();
          // Another process's enum: an unknown value reads as running (it may well fly).
          inbox.other_outcome = outcome <= static_cast<std::uint32_t>(link::Outcome::kAborted)
                                    ? static_cast<link::Outcome>(outcome)
                                    : link::Outcome::kRunning;
          inbox.other_writer = w;
        });
  }
  for (const Conflict& c : senders_.settle(now_ns)) inbox.add_conflict(c);
  inbox.claims_pending = senders_.claims_pending() + static_cast<int>(unheard_.size());
  inbox.bindings_changed = senders_.changes() != changes_seen_;
  changes_seen_ = senders_.changes();
  std::lock_guard<std::mutex> lock(mutex_);
  if (more) woken_ = true;
}

}  // namespace swarm::groundstation
