// The onboard process's DDS adapter: reads the mission and the step states, publishes this
// UAV's actions and status. The decisions are made by Agent (no DDS there).
#pragma once

#include <fastdds/dds/subscriber/DataReaderListener.hpp>

#include <atomic>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "swarm/dds/participant.hpp"
#include "swarm/link/validate.hpp"
#include "swarm/onboard/agent.hpp"
#include "swarm/onboard/model_inbox.hpp"

namespace swarm::onboard {

class OnboardNode {
 public:
  // Creates this UAV's readers and writers in `participant`, which outlives the node; throws
  // dds::DdsError on failure. Several UAVs in one process share one participant, each
  // with its own readers and writers (so its own liveliness); the destructor deletes them.
  OnboardNode(dds::Participant& participant, int uav_id);
  ~OnboardNode();

  // Loads the model, reports ready, flies missions until stop(). Returns the exit status:
  // 0 after stop(), 2 when the model cannot be loaded (reported as `error`). A received
  // sample never ends the process: a mission that does not fit is refused (status `error`
  // for that mission) and the process waits for the next one.
  // An exception from this UAV's own work (its main loop, or its step answered on a DDS
  // thread) leaves run() as an exception; the caller then destroys this node only (its
  // writers go, so the ground station loses this UAV alone).
  int run(const std::string& model_path);
  // Fault injection (tests, swarm-onboard --inject-failure): this UAV fails (run() throws)
  // when it is due to answer step `step`, without answering it.
  void fail_at_step(int step) { fail_at_step_ = step; }
  // Safe from a signal handler's helper thread: sets the flag and wakes run().
  void stop();
  // Accept models deployed over the air (ModelInbox::enable); before run(). Without it
  // every deployment is refused (and the refusal reported).
  void enable_deploy(const std::string& public_key_file, const std::string& store_dir) {
    inbox_.enable(public_key_file, store_dir);
  }

 private:
  // Missions (and anything else) wake the main loop; the mission writers' liveliness and
  // matching tell it when the ground station flying this UAV is lost.
  class Listener : public eprosima::fastdds::dds::DataReaderListener {
   public:
    explicit Listener(OnboardNode& node) : node_(node) {}
    void on_data_available(eprosima::fastdds::dds::DataReader*) override;
    void on_liveliness_changed(
        eprosima::fastdds::dds::DataReader*,
        const eprosima::fastdds::dds::LivelinessChangedStatus& status) override;
    void on_subscription_matched(
        eprosima::fastdds::dds::DataReader*,
        const eprosima::fastdds::dds::SubscriptionMatchedStatus& status) override;

   private:
    OnboardNode& node_;
  };
  // A step's states are taken and answered on the DDS thread that delivers them: no
  // thread hop between the step's sample and its action.
  class StateListener : public eprosima::fastdds::dds::DataReaderListener {
   public:
    explicit StateListener(OnboardNode& node) : node_(node) {}
    void on_data_available(eprosima::fastdds::dds::DataReader*) override;

   private:
    OnboardNode& node_;
  };

  class CallbackScope;
  void wake();
  void on_state_data();
  // With agent_mutex_ held: answers the newest own step when its states are complete,
  // stale (state_timeout passed) or the mission is aborted. Never allocates.
  void answer_if_due();
  void publish_status(link::Lifecycle state, const char* detail);
  void handle_missions();
  // With agent_mutex_ held: flying a mission that is not over (not flown to its step
  // limit, not aborted, its ground station not lost).
  bool in_mission() const;
  // With agent_mutex_ held: the mission writers lost since the last call; the ground
  // station of the mission among them sends this UAV to its failsafe.
  void check_ground_station();
  // A sample from a writer other than the mission's ground station: ignored, counted.
  void ignore_foreign(const char* what, std::uint32_t mission_id);
  // What a listener saw of a mission writer (liveliness, matching).
  enum class GsEvent { kLost, kAlive, kUnmatched, kMatched };
  struct GsNews {
    eprosima::fastrtps::rtps::InstanceHandle_t handle;
    GsEvent what;
  };
  void gs_event(const eprosima::fastrtps::rtps::InstanceHandle_t& h, GsEvent what);
  // With agent_mutex_ held, in a mission not over: its ground station is lost. After a
  // step: failsafe (zero acceleration); before the first: nothing flown, ready again.
  // Either way held (gs_hold_) until that ground station is back or another's mission.
  void lose_ground_station(const char* how);
  // With agent_mutex_ held: the held mission's ground station is back (its liveliness, its
  // states, its mission rematched): flying it again, the loss still reported.
  void resume(const char* how);
  // A received message that failed link::check: counted, logged (rate-limited).
  void refuse(const char* what, const link::Refusal& why);
  void handle_states();
  // The deploy worker (deploy_thread_): takes this UAV's deployments from the deploy reader
  // and has the inbox judge them (signature, decoding, fsync: never under agent_mutex_),
  // then hands the verdict to the main loop.
  void deploy_loop();
  // With agent_mutex_ held: the worker's last verdict into the status, and a verified
  // model switched in at the step boundary between missions (else at the next start).
  void handle_deploys();
  void switch_model();

  // The destructor's body joins the deploy worker and removes this UAV's DDS entities
  // from the participant before any member is destroyed, so no callback can touch a
  // destroyed member (the listeners, the agent and its mutex, the samples).
  int uav_id_;
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::condition_variable cv_;
  bool woken_ = false;
  // Callbacks running now; after `closing_` a callback returns without touching the node.
  // The destructor waits for none to be running (set_listener(nullptr) does not wait).
  std::atomic<int> callbacks_{0};
  std::atomic<bool> closing_{false};

  // Guards the agent and the answering state below: both the main loop and the state
  // listener's DDS thread use them.
  std::mutex agent_mutex_;
  std::unique_ptr<Agent> agent_;
  bool agent_ready_ = false;  // agent_ loaded and the loop running
  link::Lifecycle state_ = link::Lifecycle::kConfiguring;
  int answered_step_ = -1;
  // Own state of the step waiting to be answered and when it arrived, for the staleness
  // timeout.
  int pending_step_ = -1;
  std::chrono::steady_clock::time_point pending_since_{};
  std::string error_;
  // A failure on a DDS thread, rethrown by the main loop; guarded by agent_mutex_.
  std::exception_ptr failure_;
  int fail_at_step_ = -1;
  std::uint32_t error_mission_id_ = 0;  // the mission an `error` status is about (0: none)
  std::uint64_t refused_ = 0;  // received messages refused by link::check
  link::LogLimit refusal_log_;
  // Follow one ground station (docs/security.md, "Binding"): the participant whose mission
  // writer started the mission in force; its states and missions only are used while the
  // mission is not over. Guarded by agent_mutex_.
  bool gs_known_ = false;
  eprosima::fastrtps::rtps::GuidPrefix_t gs_;
  std::uint64_t ignored_foreign_ = 0;
  link::LogLimit foreign_log_;
  std::chrono::steady_clock::time_point last_gs_sample_{};
  // When the last states sample of the ground station was taken, and the answers' latency
  // from it (states taken -> action written); under agent_mutex_.
  std::chrono::steady_clock::time_point state_in_{};
  double answer_us_sum_ = 0.0;
  double answer_us_max_ = 0.0;
  std::uint64_t answers_ = 0;
  // The loss of the previous ground station, reported in every status detail until the
  // first step of the next mission is answered ("" = none).
  std::string gs_lost_note_;
  // Mission writers lost, back, unmatched or matched since the main loop last looked;
  // guarded by mutex_ (listener threads).
  std::vector<GsNews> gs_events_;
  std::vector<GsNews> gs_events_taken_;
  bool gs_appeared_ = false;
  // The ground station of the mission in force was lost while it was not over: held
  // (failsafe, or ready before its first step) until it is back. Guarded by agent_mutex_.
  bool gs_hold_ = false;
  std::chrono::steady_clock::time_point gs_lost_at_{};
  // Preallocated samples: the active loop does not allocate for them.
  msg::StepStates state_sample_;
  msg::Mission mission_sample_;
  msg::ActionCommand action_sample_;
  msg::AgentStatus status_sample_;
  link::AgentStatusMsg status_msg_;
  link::StepStatesMsg state_msg_;
  link::MissionInfo mission_msg_;
  ModelInbox inbox_{uav_id_};
  msg::ModelDeploy deploy_sample_;  // the worker's only
  link::LogLimit deploy_log_;       // the worker's only
  std::string deploy_note_;  // the last deployment's outcome, in every idle/periodic status
  // The worker's newest verdict for the main loop; guarded by mutex_.
  std::string deploy_news_;
  bool has_deploy_news_ = false;
  std::atomic<bool> deploy_stop_{false};
  std::thread deploy_thread_;  // started by run() once the model flies; joined before teardown

  Listener listener_;
  StateListener state_listener_;
  // The participant outlives the node; the destructor deletes this node's entities first.
  dds::Participant& participant_;
  eprosima::fastdds::dds::DataWriter* action_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* status_writer_ = nullptr;
  eprosima::fastdds::dds::DataReader* state_reader_ = nullptr;
  eprosima::fastdds::dds::DataReader* mission_reader_ = nullptr;
  eprosima::fastdds::dds::DataReader* deploy_reader_ = nullptr;
};

}  // namespace swarm::onboard
