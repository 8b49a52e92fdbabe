#include "swarm/onboard/onboard_node.hpp"

#include <fastdds/dds/core/status/LivelinessChangedStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <thread>

namespace swarm::onboard {

namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;
using TopicId = dds::Participant::TopicId;

namespace {

// Longest sleep of the loop without news (stop() and the step timeout wake it anyway); the
// loop also wakes for each liveliness assertion. 50 ms, not 20: with several UAVs per
// process every one of their loops woke 50 times a second for nothing (docs/scale.md).
constexpr std::chrono::milliseconds kIdleWait{50};
// A status sample at least this often while flying, so operators see progress.
constexpr std::chrono::milliseconds kStatusPeriod{200};
// Liveliness assertion period of the status writer: ten per 500 ms lease
// (MANUAL_BY_TOPIC, config/qos/swarm_profiles.xml), so only a dead or hung loop loses it.
constexpr std::chrono::milliseconds kAssertPeriod{50};

// Mission writers' liveliness changes kept between two looks of the main loop.
constexpr std::size_t kMaxGsEvents = 16;

eprosima::fastrtps::rtps::GuidPrefix_t participant_of(
    const eprosima::fastrtps::rtps::InstanceHandle_t& h) {
  return eprosima::fastrtps::rtps::iHandle2GUID(h).guidPrefix;
}

std::uint64_t now_ns() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch())
          .count());
}

}  // namespace

OnboardNode::OnboardNode(dds::Participant& participant, int uav_id)
    : uav_id_(uav_id), listener_(*this), state_listener_(*this), participant_(participant) {
  state_sample_.uavs().reserve(link::kMaxUavs);  // bound from StepStates.idl
  state_msg_.uavs.reserve(link::kMaxUavs);
  status_msg_.model_checksum.reserve(32);  // bounds from AgentStatus.idl
  status_msg_.role.reserve(16);
  status_msg_.detail.reserve(200);
  gs_lost_note_.reserve(200);
  gs_events_.reserve(kMaxGsEvents);
  gs_events_taken_.reserve(kMaxGsEvents);
  action_writer_ = participant_.writer(TopicId::kAction, dds::kActionWriterProfile, nullptr,
                                       fdds::StatusMask::none(), uav_id_);
  status_writer_ = participant_.writer(TopicId::kAgentStatus, dds::kStatusWriterProfile,
                                       nullptr, fdds::StatusMask::none(), uav_id_);
  state_reader_ = participant_.reader(TopicId::kState, dds::kStateReaderProfile, &state_listener_,
                                      fdds::StatusMask::data_available());
  mission_reader_ = participant_.reader(
      TopicId::kMission, dds::kMissionReaderProfile, &listener_,
      fdds::StatusMask::data_available() << fdds::StatusMask::liveliness_changed()
                                         << fdds::StatusMask::subscription_matched());
  deploy_sample_.data().reserve(deploy::kMaxModelBytes);  // the IDL bound
  // No listener: the deploy worker waits on this reader itself.
  deploy_reader_ = participant_.reader(TopicId::kDeploy, dds::kDeployReaderProfile, nullptr,
                                       fdds::StatusMask::none());
}

// The deploy worker is joined first; the state and mission readers then lose their
// listener (the deploy reader has none) and the destructor waits for a callback already
// running. The participant is not a member (a reference: other UAVs of the process may use
// it): this UAV's readers and writers are removed from it explicitly below, before any
// member is destroyed.
OnboardNode::~OnboardNode() {
  deploy_stop_ = true;  // the worker wakes within its wait's timeout
  if (deploy_thread_.joinable()) deploy_thread_.join();
  state_reader_->set_listener(nullptr);
  mission_reader_->set_listener(nullptr);
  closing_ = true;
  while (callbacks_.load() > 0) std::this_thread::yield();
  // The participant lives on (other UAVs of this process may use it): this UAV's entities go
  // now, so the ground station sees this UAV alone leave.
  participant_.remove(state_reader_);
  participant_.remove(mission_reader_);
  participant_.remove(deploy_reader_);
  participant_.remove(action_writer_);
  participant_.remove(status_writer_);
}

// A callback announces itself before it looks at `closing_`, and the destructor sets
// `closing_` before it reads the count (both sequentially consistent): either the
// destructor waits for the callback, or the callback sees `closing_` and leaves.
class OnboardNode::CallbackScope {
 public:
  explicit CallbackScope(OnboardNode& node) : node_(node) { node_.callbacks_.fetch_add(1); }
  ~CallbackScope() { node_.callbacks_.fetch_sub(1); }
  bool open() const { return !node_.closing_.load(); }

 private:
  OnboardNode& node_;
};

void OnboardNode::Listener::on_data_available(fdds::DataReader*) {
  const CallbackScope scope(node_);
  if (scope.open()) node_.wake();
}

void OnboardNode::Listener::on_liveliness_changed(fdds::DataReader*,
                                                  const fdds::LivelinessChangedStatus& status) {
  const CallbackScope scope(node_);
  if (!scope.open()) return;
  if (status.not_alive_count_change > 0) {
    node_.gs_event(status.last_publication_handle, GsEvent::kLost);
  } else if (status.alive_count_change > 0) {
    node_.gs_event(status.last_publication_handle, GsEvent::kAlive);  // first, or back
  }
}

void OnboardNode::Listener::on_subscription_matched(fdds::DataReader*,
                                                    const fdds::SubscriptionMatchedStatus& status) {
  const CallbackScope scope(node_);
  // A ground station that ends cleanly unmatches instead of losing liveliness (or its
  // participant's lease ran out: it may match again).
  if (!scope.open() || status.current_count_change == 0) return;
  node_.gs_event(status.last_publication_handle,
                 status.current_count_change < 0 ? GsEvent::kUnmatched : GsEvent::kMatched);
}

void OnboardNode::gs_event(const eprosima::fastrtps::rtps::InstanceHandle_t& h, GsEvent what) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (what == GsEvent::kMatched) gs_appeared_ = true;
    if (gs_events_.size() < kMaxGsEvents) {
      gs_events_.push_back({h, what});
    } else if (what == GsEvent::kLost || what == GsEvent::kUnmatched) {
      gs_events_.back() = {h, what};  // full: a loss is never dropped for older news
    }
    woken_ = true;
  }
  cv_.notify_one();
}

void OnboardNode::StateListener::on_data_available(fdds::DataReader*) {
  const CallbackScope scope(node_);
  if (scope.open()) node_.on_state_data();
}

void OnboardNode::wake() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    woken_ = true;
  }
  cv_.notify_one();
}

void OnboardNode::on_state_data() {
  // Never block a DDS thread on the main loop: it may hold agent_mutex_ while it takes from
  // a reader whose lock this thread holds. When busy, the loop handles the data instead.
  std::unique_lock<std::mutex> lock(agent_mutex_, std::try_to_lock);
  if (!lock.owns_lock() || !agent_ready_) {
    lock = {};
    wake();
    return;
  }
  if (failure_) return;  // this UAV has failed: the main loop rethrows
  const int before = pending_step_;
  try {
    handle_states();
    answer_if_due();
  } catch (...) {
    // Never out of a DDS thread (it serves the other UAVs of this process too).
    failure_ = std::current_exception();
    lock = {};
    wake();
    return;
  }
  // A step left waiting with a timeout shorter than the loop's idle wait: let the loop
  // time it (once per step).
  if (agent_->has_mission() && pending_step_ != before && pending_step_ > answered_step_ &&
      std::chrono::duration<double>(agent_->mission().state_timeout) < kIdleWait) {
    lock.unlock();
    wake();
  }
}

void OnboardNode::answer_if_due() {
  if (!agent_->has_mission()) return;
  const bool flying = state_ == link::Lifecycle::kActive;
  const int k = agent_->own_step();
  if (k <= answered_step_ || k >= agent_->mission().step_limit) return;
  if (k == fail_at_step_) {
    throw std::runtime_error("injected failure at step " + std::to_string(k) +
                             " (--inject-failure)");
  }
  if (k != pending_step_) {
    pending_step_ = k;
    pending_since_ = Clock::now();
  }
  const auto waited = std::chrono::duration<double>(Clock::now() - pending_since_).count();
  // Answer when step k's sample has every UAV's state and its revision's places are here,
  // else with the failsafe action once state_timeout has passed.
  if (!agent_->complete(k) && waited < agent_->mission().state_timeout && flying) return;
  link::ActionMsg a = agent_->act(k);
  if (!flying && !a.failsafe) {
    a.ax = 0.0f;  // aborted: zero acceleration, whatever the actor says
    a.ay = 0.0f;
    a.failsafe = true;
  }
  dds::to_msg(a, action_sample_);
  action_writer_->write(&action_sample_);
  // The onboard path of a step: its states taken -> its action written (docs/scale.md).
  const double answer_us =
      std::chrono::duration<double, std::micro>(Clock::now() - state_in_).count();
  answer_us_sum_ += answer_us;
  answer_us_max_ = std::max(answer_us_max_, answer_us);
  ++answers_;
  answered_step_ = k;
  // A status after the first step carries a measured inference time on every mission, even
  // one shorter than the status period; the last step ends the mission on board.
  const int last = agent_->mission().step_limit - 1;
  if (k == 0 || k == last) publish_status(state_, k == last ? "mission flown" : "");
  // The new ground station has seen the report of the lost one (its ready check reads an
  // active status, which carries it): from now on the statuses are this mission's.
  if (flying && !gs_lost_note_.empty()) gs_lost_note_.clear();
  if (k == last && flying) {
    std::fprintf(stderr, "swarm-onboard[%d]: mission %u ended (%d steps, failsafe %u)\n", uav_id_,
                 agent_->mission().mission_id, k + 1, agent_->failsafe_count());
  }
}

void OnboardNode::stop() {
  stop_ = true;
  wake();
}

void OnboardNode::publish_status(link::Lifecycle state, const char* detail) {
  state_ = state;
  // status_msg_'s strings were reserved in the constructor: no allocation while flying.
  link::AgentStatusMsg& s = status_msg_;
  s.stamp_ns = now_ns();
  s.uav_id = uav_id_;
  s.state = state;
  // An empty detail repeats what is still true: the error, or a lost ground station.
  if (*detail == '\0' && state == link::Lifecycle::kError) detail = error_.c_str();
  if (*detail == '\0') detail = gs_lost_note_.c_str();
  s.detail.assign(detail, std::min<std::size_t>(std::char_traits<char>::length(detail), 200));
  s.last_step = answered_step_;
  if (agent_) {
    s.mission_id = agent_->has_mission() ? agent_->mission().mission_id : 0;
    if (state == link::Lifecycle::kError) s.mission_id = error_mission_id_;
    s.model_checksum.assign(agent_->checksum());
    s.role.assign(agent_->meta().role);
    s.inference_us = agent_->last_inference_us();
    s.failsafe_count = agent_->failsafe_count();
    s.shield_interventions = agent_->shield_interventions();
  }
  dds::to_msg(s, status_sample_);
  status_writer_->write(&status_sample_);
}

bool OnboardNode::in_mission() const {
  return agent_ && agent_->has_mission() && state_ == link::Lifecycle::kActive &&
         answered_step_ < agent_->mission().step_limit - 1;
}

void OnboardNode::ignore_foreign(const char* what, std::uint32_t mission_id) {
  ++ignored_foreign_;
  if (foreign_log_.admit()) {
    std::fprintf(stderr,
                 "swarm-onboard[%d]: ignored a %s (mission %u) from another participant than "
                 "the ground station of mission %u (%llu ignored in all)\n",
                 uav_id_, what, mission_id, agent_->has_mission() ? agent_->mission().mission_id : 0,
                 static_cast<unsigned long long>(ignored_foreign_));
  }
}

void OnboardNode::handle_missions() {
  fdds::SampleInfo info;
  while (mission_reader_->take_next_sample(&mission_sample_, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    dds::from_msg(mission_sample_, mission_msg_);
    if (const link::Refusal why = link::check(mission_msg_)) {
      refuse("mission", why);
      continue;
    }
    const link::MissionInfo& m = mission_msg_;
    if (!agent_->assigned(m)) continue;
    const bool same = agent_->has_mission() && agent_->mission().mission_id == m.mission_id;
    const bool from_gs = gs_known_ && participant_of(info.publication_handle) == gs_;
    // Only the ground station that started the mission may change it while it is flown,
    // and only it speaks for that mission id at all.
    if (!from_gs && (in_mission() || same)) {
      ignore_foreign(m.command == link::Command::kStart   ? "mission start"
                     : m.command == link::Command::kAbort ? "mission abort"
                                                          : "mission replace",
                     m.mission_id);
      continue;
    }
    if (!same && m.command == link::Command::kStart) {
      switch_model();  // a deployed model takes over before the next mission
      // The wrong model is no fault of this process: it stays up (and ready), so a
      // deployment can still bring the model the mission requires.
      if (const std::string wrong = agent_->checksum_refusal(m); !wrong.empty()) {
        std::fprintf(stderr, "swarm-onboard[%d]: mission %u refused: %s\n", uav_id_,
                     m.mission_id, wrong.c_str());
        publish_status(link::Lifecycle::kReady, ("refused: " + wrong).c_str());
        continue;
      }
    }
    if (m.command == link::Command::kAbort) {
      // Aborted for good, also while held after losing its ground station (never resumed).
      if (same && (state_ != link::Lifecycle::kFailsafe || gs_hold_)) {
        gs_hold_ = false;
        publish_status(link::Lifecycle::kFailsafe, "mission aborted by the operator");
        std::fprintf(stderr, "swarm-onboard[%d]: mission %u aborted by the operator after step "
                             "%d; failsafe (zero acceleration)\n",
                     uav_id_, m.mission_id, answered_step_);
      }
      continue;
    }
    if (m.command == link::Command::kReplace && same && state_ == link::Lifecycle::kFailsafe &&
        !gs_hold_) {
      continue;  // an aborted mission stays aborted
    }
    const std::string why = agent_->accept(m);
    if (!why.empty()) {
      // Refused, and reported for that mission; the process stays for the next one (a
      // received sample, forged or not, never ends it).
      error_ = "uav " + std::to_string(uav_id_) + ": cannot fly mission " +
               std::to_string(m.mission_id) + ": " + why;
      error_mission_id_ = m.mission_id;
      ++refused_;
      if (refusal_log_.admit()) std::fprintf(stderr, "swarm-onboard[%d]: %s\n", uav_id_, error_.c_str());
      publish_status(link::Lifecycle::kError, error_.c_str());
      continue;
    }
    inbox_.set_flying(*agent_);  // a deployment must fit this mission from now on
    // The mission (again, after a rematch) from the ground station this UAV waits for.
    if (gs_hold_ && same) resume("its mission again");
    gs_hold_ = false;
    gs_known_ = true;
    gs_ = participant_of(info.publication_handle);
    last_gs_sample_ = Clock::now();
    if (!same) {
      answered_step_ = -1;
      pending_step_ = -1;
      std::fprintf(stderr, "swarm-onboard[%d]: mission %u accepted (%s, %d steps); active\n",
                   uav_id_, m.mission_id, world::to_string(m.kind), m.step_limit);
      if (!gs_lost_note_.empty()) {
        std::fprintf(stderr, "swarm-onboard[%d]: reported to its ground station: %s\n", uav_id_,
                     gs_lost_note_.c_str());
      }
    }
    publish_status(link::Lifecycle::kActive, m.command == link::Command::kReplace
                                                 ? "landmarks replaced"
                                                 : "");
  }
}

void OnboardNode::check_ground_station() {
  bool appeared = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    gs_events_taken_.assign(gs_events_.begin(), gs_events_.end());  // within the reserved room
    gs_events_.clear();
    appeared = gs_appeared_;
    gs_appeared_ = false;
  }
  if (appeared && !gs_lost_note_.empty() && !in_mission() && !gs_hold_) {
    std::fprintf(stderr, "swarm-onboard[%d]: a ground station appeared; reporting: %s\n",
                 uav_id_, gs_lost_note_.c_str());
  }
  // In order: a loss and a return in one look leave this UAV flying, both logged.
  for (const GsNews& e : gs_events_taken_) {
    if (!gs_known_ || participant_of(e.handle) != gs_) continue;
    if (e.what == GsEvent::kLost || e.what == GsEvent::kUnmatched) {
      if (in_mission()) lose_ground_station(e.what == GsEvent::kLost ? "liveliness" : "unmatched");
    } else if (gs_hold_) {
      resume(e.what == GsEvent::kAlive ? "its liveliness" : "matched again");
    }
  }
}

void OnboardNode::lose_ground_station(const char* how) {
  const Clock::time_point now = Clock::now();
  const double quiet = std::chrono::duration<double>(now - last_gs_sample_).count();
  const std::uint32_t id = agent_->mission().mission_id;
  gs_hold_ = true;
  gs_lost_at_ = now;
  char note[200];
  if (answered_step_ < 0) {
    // Nothing flown yet: no failsafe to fly. Ready for a mission again (any ground
    // station's); the same ground station coming back resumes this one.
    std::snprintf(note, sizeof note,
                  "%s before the first step of mission %u (%.2f s after its last sample); "
                  "nothing flown, ready",
                  link::kGroundStationLostNote, id, quiet);
    gs_lost_note_.assign(note);
    publish_status(link::Lifecycle::kReady, note);
    std::fprintf(stderr, "swarm-onboard[%d]: ground station of mission %u lost (%s) before "
                         "its first step, %.3f s after its last sample; nothing flown, ready "
                         "again (mission %u resumes if that ground station comes back)\n",
                 uav_id_, id, how, quiet, id);
    return;
  }
  std::snprintf(note, sizeof note,
                "%s during mission %u after step %d (%.2f s after its last sample); "
                "failsafe: zero acceleration",
                link::kGroundStationLostNote, id, answered_step_, quiet);
  gs_lost_note_.assign(note);
  publish_status(link::Lifecycle::kFailsafe, note);
  std::fprintf(stderr, "swarm-onboard[%d]: ground station of mission %u lost (%s) after "
                       "step %d, %.3f s after its last sample; failsafe (zero acceleration), "
                       "waiting for a ground station\n",
               uav_id_, id, how, answered_step_, quiet);
}

void OnboardNode::resume(const char* how) {
  gs_hold_ = false;
  const double away = std::chrono::duration<double>(Clock::now() - gs_lost_at_).count();
  char back[48];
  std::snprintf(back, sizeof back, "; back after %.2f s", away);
  // Within the 200 reserved bytes (the note is at most about 150).
  if (gs_lost_note_.size() + std::char_traits<char>::length(back) <= 200) gs_lost_note_ += back;
  std::fprintf(stderr, "swarm-onboard[%d]: ground station of mission %u back (%s) %.3f s after "
                       "it was lost; flying mission %u again from step %d\n",
               uav_id_, agent_->mission().mission_id, how, away, agent_->mission().mission_id,
               answered_step_ + 1);
  publish_status(link::Lifecycle::kActive, "");
}

void OnboardNode::refuse(const char* what, const link::Refusal& why) {
  ++refused_;
  if (refusal_log_.admit()) {
    std::fprintf(stderr, "swarm-onboard[%d]: refused a %s: %s (%llu refused in all)\n", uav_id_,
                 what, why.what(), static_cast<unsigned long long>(refused_));
  }
}

void OnboardNode::handle_states() {
  fdds::SampleInfo info;
  while (state_reader_->take_next_sample(&state_sample_, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    if (!gs_known_ || participant_of(info.publication_handle) != gs_) {
      // Not from the ground station of the mission: never used (before any mission there
      // is nothing to use it for).
      if (gs_known_ && in_mission()) ignore_foreign("step states sample", state_sample_.mission_id());
      continue;
    }
    last_gs_sample_ = Clock::now();
    state_in_ = last_gs_sample_;
    dds::from_msg(state_sample_, state_msg_);
    if (const link::Refusal why = link::check(state_msg_)) {
      refuse("step states sample", why);
      continue;
    }
    // States of this mission from its own ground station: it is there, whatever its
    // mission writer's liveliness said (a lossy link can lapse it); fly on before answering.
    if (gs_hold_ && agent_->has_mission() &&
        state_msg_.mission_id == agent_->mission().mission_id) {
      resume("its step states");
    }
    agent_->on_states(state_msg_);
  }
}

void OnboardNode::deploy_loop() {
  fdds::SampleInfo info;
  while (!stop_ && !deploy_stop_) {
    // Every wait has a timeout: stop() and the destructor are seen within 100 ms.
    deploy_reader_->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 100000000));
    // One sample at a time: the rest wait in the reader's bounded history (deploy_reader,
    // config/qos), and their writers resend what found it full.
    while (!stop_ && !deploy_stop_ &&
           deploy_reader_->take_next_sample(&deploy_sample_, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || deploy_sample_.uav_id() != uav_id_) continue;
      deploy::Signature signature;
      std::copy(deploy_sample_.signature().begin(), deploy_sample_.signature().end(),
                signature.begin());
      const ModelInbox::Verdict v =
          inbox_.offer(deploy_sample_.model_checksum().to_string(), deploy_sample_.version(),
                       deploy_sample_.data(), signature);
      if (v.result == ModelInbox::Result::kRefused) {
        if (deploy_log_.admit()) {
          std::fprintf(stderr, "swarm-onboard[%d]: %s; keeping the model flying (%llu refused or "
                               "taken in all)\n",
                       uav_id_, v.note.c_str(), static_cast<unsigned long long>(deploy_log_.total()));
        }
      } else if (v.result == ModelInbox::Result::kStaged) {
        std::fprintf(stderr, "swarm-onboard[%d]: %s: verified and stored in %s (version %llu)\n",
                     uav_id_, v.note.c_str(), inbox_.store_path().c_str(),
                     static_cast<unsigned long long>(deploy_sample_.version()));
      }
      {
        std::lock_guard<std::mutex> lock(mutex_);
        deploy_news_ = v.note.substr(0, 200);  // AgentStatus.detail's bound
        has_deploy_news_ = true;
        woken_ = true;
      }
      cv_.notify_one();
    }
  }
}

void OnboardNode::handle_deploys() {
  bool news = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (has_deploy_news_) deploy_note_.swap(deploy_news_);
    news = has_deploy_news_;
    has_deploy_news_ = false;
  }
  // Switched only between missions: at once without one (or after its last step), else
  // staged until the next mission starts.
  const bool between = !agent_->has_mission() ||
                       answered_step_ + 1 >= agent_->mission().step_limit;
  if (between && inbox_.has_staged()) {
    switch_model();
  } else if (news) {
    publish_status(state_, deploy_note_.c_str());
  }
}

void OnboardNode::switch_model() {
  if (!inbox_.has_staged()) return;
  const std::string old = agent_->checksum();
  agent_ = inbox_.take_staged();
  inbox_.set_flying(*agent_);
  answered_step_ = -1;
  pending_step_ = -1;
  deploy_note_ = "deploy of " + agent_->checksum() + " active";
  std::fprintf(stderr, "swarm-onboard[%d]: flying the deployed model %s (was %s); ready\n",
               uav_id_, agent_->checksum().c_str(), old.c_str());
  publish_status(link::Lifecycle::kReady, deploy_note_.c_str());
}

int OnboardNode::run(const std::string& model_path) {
  publish_status(link::Lifecycle::kConfiguring, (std::string("loading ") + model_path).c_str());
  std::unique_lock<std::mutex> agent_lock(agent_mutex_);
  try {
    agent_ = std::make_unique<Agent>(uav_id_, model_path);
  } catch (const std::exception& e) {
    error_ = e.what();
    std::fprintf(stderr, "swarm-onboard[%d]: error: %s\n", uav_id_, e.what());
    publish_status(link::Lifecycle::kError, error_.c_str());
    // Give the ground station the chance to see why this UAV will not be ready.
    status_writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(0, 500000000));
    return 2;
  }
  std::fprintf(stderr, "swarm-onboard[%d]: model %s (%s, %s, obs %d), checksum %s; ready\n",
               uav_id_, model_path.c_str(), agent_->meta().mission.c_str(),
               agent_->meta().role.c_str(), agent_->meta().obs_dim, agent_->checksum().c_str());
  publish_status(link::Lifecycle::kReady, "");
  agent_ready_ = true;
  inbox_.set_flying(*agent_);
  agent_lock.unlock();
  deploy_thread_ = std::thread([this] { deploy_loop(); });

  Clock::time_point last_status = Clock::now();
  Clock::time_point last_assert = Clock::now();
  Clock::time_point wait_until = Clock::now() + kIdleWait;
  while (!stop_) {
    if (Clock::now() - last_assert >= kAssertPeriod) {
      status_writer_->assert_liveliness();
      last_assert = Clock::now();
    }
    {
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait_until(lock, wait_until, [this] { return woken_ || stop_.load(); });
      woken_ = false;
    }
    if (stop_) break;
    agent_lock.lock();
    if (failure_) std::rethrow_exception(failure_);
    handle_missions();
    check_ground_station();
    handle_deploys();
    // States the listener could not take (it never waits for this lock), and the timeout.
    handle_states();
    answer_if_due();
    // The next liveliness assertion is due at last_assert + kAssertPeriod: wake for it.
    wait_until = std::min(Clock::now() + kIdleWait, last_assert + kAssertPeriod);
    if (agent_->has_mission() && pending_step_ > answered_step_) {
      const auto due = pending_since_ + std::chrono::duration_cast<Clock::duration>(
                                            std::chrono::duration<double>(
                                                agent_->mission().state_timeout));
      wait_until = std::min(wait_until, due);
    }
    if (Clock::now() - last_status >= kStatusPeriod) {
      publish_status(state_, deploy_note_.c_str());
      last_status = Clock::now();
    }
    agent_lock.unlock();
  }
  deploy_stop_ = true;
  if (deploy_thread_.joinable()) deploy_thread_.join();
  agent_lock.lock();
  agent_ready_ = false;
  std::fprintf(stderr,
               "swarm-onboard[%d]: stopped (last step %d, failsafe %u, refused messages %llu, "
               "ignored from other participants %llu)\n",
               uav_id_, answered_step_, agent_->failsafe_count(),
               static_cast<unsigned long long>(refused_),
               static_cast<unsigned long long>(ignored_foreign_));
  // The onboard path (docs/scale.md): a step's states taken -> its action written.
  std::fprintf(stderr, "swarm-onboard[%d]: states taken -> action written: mean %.0f us, max "
                       "%.0f us over %llu answers\n",
               uav_id_, answers_ > 0 ? answer_us_sum_ / static_cast<double>(answers_) : 0.0,
               answer_us_max_, static_cast<unsigned long long>(answers_));
  return 0;
}

}  // namespace swarm::onboard
