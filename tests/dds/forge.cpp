// loopback_forge: an attacker on the same DDS domain without DDS Security, built on the
// project's own generated types (issue 8, "Who may say what"). The receivers must accept
// none of what it sends; the tests count on the receiving side.
//   --forge uav: speaks for --uav U once the real U has reported: an `error` status for U
//     (then lets its status writer's liveliness lapse), an in-range action for U for every
//     step it sees, and operator aborts naming no mission and a wrong one.
//   --forge gs: speaks as a second ground station: a START of another kind assigning every
//     UAV (before and during the real mission), and, for each real step it sees, the
//     next step's states with other positions plus an abort of the real mission.
//     --keep-alive: its status writer's liveliness is asserted every 100 ms instead of
//     lapsing, so it is a live second claimant of U (a conflict, issue 21); --first: it
//     announces U at once instead of after the real U (it may be heard first).
//   --burst N: each forged action or state is written N times at once, more than the
//     receiver's history holds (4), the way a forger that waited for a core answers the
//     steps it missed: none of them may push out the real sample (config/qos).
// It prints what it sent ("forged ...") on stdout when it ends (--run-for, or SIGTERM).
#include <CLI/CLI.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <thread>

#include "swarm/dds/participant.hpp"

namespace fdds = eprosima::fastdds::dds;
using TopicId = swarm::dds::Participant::TopicId;
using Clock = std::chrono::steady_clock;

namespace {

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

bool own(const fdds::SampleInfo& info, const fdds::DataWriter* w) {
  return eprosima::fastrtps::rtps::iHandle2GUID(info.publication_handle).guidPrefix ==
         w->guid().guidPrefix;
}

struct Counts {
  int statuses = 0, actions = 0, commands = 0, missions = 0, states = 0;
};

swarm::link::MissionInfo other_kind_start(std::uint32_t id, int uavs) {
  swarm::link::MissionInfo m;  // roundup: every navigate model refuses it
  m.mission_id = id;
  m.kind = swarm::world::Mission::kRoundup;
  m.num_uavs = uavs;
  m.num_targets = 1;
  m.fixed = {{0.3, 0.3}, {-0.3, -0.3}};
  for (int i = 0; i <= uavs; ++i) {
    m.uavs.push_back({i, i < uavs ? swarm::world::Role::kPursuer : swarm::world::Role::kTarget, ""});
  }
  m.dt = 0.1;
  m.step_limit = 25;
  m.state_timeout = 1.0;
  return m;
}

void forge_uav(swarm::dds::Participant& p, int uav, int burst, bool keep_alive, bool first,
               Counts& n) {
  auto* status_w = p.writer(TopicId::kAgentStatus, swarm::dds::kStatusWriterProfile);
  {  // as the ground station names participants: the 12-byte GUID prefix in hex
    char hex[25];
    const auto& prefix = status_w->guid().guidPrefix.value;
    for (int i = 0; i < 12; ++i) std::snprintf(hex + 2 * i, 3, "%02x", prefix[i]);
    std::printf("forger participant %s\n", hex);
    std::fflush(stdout);
  }
  auto* action_w = p.writer(TopicId::kAction, swarm::dds::kActionWriterProfile);
  auto* command_w = p.writer(TopicId::kCommand, swarm::dds::kCommandWriterProfile);
  auto* status_r = p.reader(TopicId::kAgentStatus, swarm::dds::kStatusReaderProfile);
  auto* state_r = p.reader(TopicId::kState, swarm::dds::kStateReaderProfile);
  fdds::SampleInfo info;
  swarm::msg::AgentStatus st;
  bool real_seen = first;
  while (!g_stop && !real_seen) {  // the real UAV reports first: it is bound, we are not
    status_r->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 50000000));
    while (status_r->take_next_sample(&st, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data && !own(info, status_w) && st.uav_id() == uav) real_seen = true;
    }
  }
  swarm::link::AgentStatusMsg forged;
  forged.uav_id = uav;
  forged.state = swarm::link::Lifecycle::kError;
  forged.detail = "forged: cannot fly";
  swarm::dds::to_msg(forged, st);
  status_w->write(&st);  // without --keep-alive never asserted again: lapses after 0.5 s
  ++n.statuses;
  std::printf("forged error status for uav %d\n", uav);
  std::fflush(stdout);
  swarm::msg::StepStates s;
  int last = -1;
  bool commanded = false;
  auto next_assert = Clock::now();
  while (!g_stop) {
    state_r->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 20000000));
    if (keep_alive && Clock::now() >= next_assert) {
      status_w->assert_liveliness();
      next_assert = Clock::now() + std::chrono::milliseconds(100);
    }
    while (state_r->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || s.step() <= last) continue;
      last = s.step();
      swarm::link::ActionMsg a;  // in range, for this very step: only the writer betrays it
      a.uav_id = uav;
      a.mission_id = s.mission_id();
      a.step = s.step();
      a.revision = s.revision();
      a.ax = 1.0f;
      a.ay = -1.0f;
      swarm::msg::ActionCommand out;
      swarm::dds::to_msg(a, out);
      for (int i = 0; i < burst; ++i) {
        action_w->write(&out);
        ++n.actions;
      }
      if (!commanded && s.step() >= 3) {
        commanded = true;
        for (std::uint32_t id : {0u, s.mission_id() + 1}) {
          swarm::link::MissionInfo c;
          c.command = swarm::link::Command::kAbort;
          c.mission_id = id;
          swarm::msg::Mission m;
          swarm::dds::to_msg(c, m);
          command_w->write(&m);
          ++n.commands;
        }
      }
    }
  }
}

void forge_gs(swarm::dds::Participant& p, int uavs, int burst, Counts& n) {
  auto* mission_w = p.writer(TopicId::kMission, swarm::dds::kMissionWriterProfile);
  auto* state_w = p.writer(TopicId::kState, swarm::dds::kStateWriterProfile);
  auto* state_r = p.reader(TopicId::kState, swarm::dds::kStateReaderProfile);
  swarm::msg::Mission m;
  swarm::dds::to_msg(other_kind_start(777, uavs), m);
  mission_w->write(&m);  // transient local: a UAV that starts later gets it too
  ++n.missions;
  std::printf("forged mission start 777\n");
  std::fflush(stdout);
  fdds::SampleInfo info;
  swarm::msg::StepStates s;
  int last = -1;
  bool commanded = false;
  bool matched = false;
  auto next_assert = Clock::now();
  while (!g_stop) {
    state_r->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 20000000));
    if (!matched) {
      // Its own state writer and the real ground station's: from now on it sees every step
      // the ground station publishes (the test starts the mission only then).
      fdds::SubscriptionMatchedStatus st;
      state_r->get_subscription_matched_status(st);
      if (st.current_count >= 2) {
        matched = true;
        std::printf("matched the ground station's state writer\n");
        std::fflush(stdout);
      }
    }
    if (Clock::now() >= next_assert) {  // a forger can keep its liveliness too
      mission_w->assert_liveliness();
      next_assert = Clock::now() + std::chrono::milliseconds(100);
    }
    while (state_r->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || own(info, state_w) || s.step() <= last) continue;
      last = s.step();
      if (!commanded && last >= 2) {  // during the real mission: an abort of it and another start
        commanded = true;  // once, at the first step >= 2 it sees (it may never see step 2 itself)
        swarm::link::MissionInfo abort = other_kind_start(s.mission_id(), uavs);
        abort.command = swarm::link::Command::kAbort;
        swarm::dds::to_msg(abort, m);
        mission_w->write(&m);
        swarm::dds::to_msg(other_kind_start(778, uavs), m);
        mission_w->write(&m);
        n.missions += 2;
      }
      swarm::msg::StepStates f = s;
      f.step(s.step() + 1);  // a step ahead, far away: answering it would derail the real one
      for (auto& u : f.uavs()) u.px(u.px() + 5.0);
      for (int i = 0; i < burst; ++i) {
        state_w->write(&f);
        ++n.states;
      }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"loopback_forge: forges samples on the swarm topics (test helper)"};
  std::string forge;
  int uav = 0, uavs = 3, burst = 1;
  bool keep_alive = false, first = false;
  double run_for = 60.0;  // s, upper bound on the helper's life
  swarm::dds::Options options;
  app.add_option("--forge", forge, "uav | gs")->required()->check(CLI::IsMember({"uav", "gs"}));
  app.add_option("--uav", uav, "UAV id to speak for (--forge uav)");
  app.add_option("--uavs", uavs, "UAVs the forged start assigns (--forge gs)");
  app.add_option("--burst", burst, "copies of each forged action or state, written at once")
      ->check(CLI::Range(1, 64));
  app.add_flag("--keep-alive", keep_alive, "keep the forged status writer alive (--forge uav)");
  app.add_flag("--first", first, "announce the UAV at once, not after the real one (--forge uav)");
  app.add_option("--domain", options.domain, "DDS domain id");
  app.add_option("--qos", options.qos_file, "QoS profile XML");
  app.add_option("--topic-prefix", options.topic_prefix, "topic name prefix");
  app.add_option("--run-for", run_for, "s before exiting");
  CLI11_PARSE(app, argc, argv);
  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);
  Counts n;
  try {
    options.qos_file = swarm::dds::find_qos_file(options.qos_file);
    options.uav_id = forge == "uav" ? uav : -1;  // the same partition as the real UAV
    options.name = "loopback-forge";
    swarm::dds::Participant p(options);
    std::thread timer([run_for] {
      const auto until = Clock::now() + std::chrono::duration<double>(run_for);
      while (!g_stop && Clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(20));
      g_stop = true;
    });
    if (forge == "uav") {
      forge_uav(p, uav, burst, keep_alive, first, n);
    } else {
      forge_gs(p, uavs, burst, n);
    }
    timer.join();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "loopback_forge: error: %s\n", e.what());
    return 2;
  }
  std::printf("forged statuses=%d actions=%d commands=%d missions=%d states=%d\n", n.statuses,
              n.actions, n.commands, n.missions, n.states);
  return 0;
}
