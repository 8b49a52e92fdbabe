// loopback_fault_uav: a misbehaving UAV for the loopback tests. It reports itself ready
// and active like swarm-onboard, then answers every step sample with actions the ground
// station must reject: one from an unknown uav id, one with NaN, one out of range.
#include <CLI/CLI.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "swarm/dds/participant.hpp"

namespace fdds = eprosima::fastdds::dds;
using TopicId = swarm::dds::Participant::TopicId;

int main(int argc, char** argv) {
  CLI::App app{"loopback_fault_uav: sends invalid actions (test helper)"};
  int uav = 0;
  double run_for = 30.0;  // s, upper bound on the helper's life
  swarm::dds::Options options;
  app.add_option("--uav", uav, "UAV id to impersonate")->required();
  app.add_option("--domain", options.domain, "DDS domain id");
  app.add_option("--qos", options.qos_file, "QoS profile XML");
  app.add_option("--topic-prefix", options.topic_prefix, "topic name prefix");
  app.add_option("--run-for", run_for, "s before giving up");
  CLI11_PARSE(app, argc, argv);
  try {
    options.qos_file = swarm::dds::find_qos_file(options.qos_file);
    options.uav_id = uav;
    swarm::dds::Participant p(options);
    auto* action_w = p.writer(TopicId::kAction, swarm::dds::kActionWriterProfile);
    auto* status_w = p.writer(TopicId::kAgentStatus, swarm::dds::kStatusWriterProfile);
    auto* state_r = p.reader(TopicId::kState, swarm::dds::kStateReaderProfile);
    auto* mission_r = p.reader(TopicId::kMission, swarm::dds::kMissionReaderProfile);

    swarm::link::AgentStatusMsg st;
    st.uav_id = uav;
    st.state = swarm::link::Lifecycle::kReady;
    st.role = "uav";
    swarm::msg::AgentStatus st_msg;
    swarm::dds::to_msg(st, st_msg);
    status_w->write(&st_msg);

    std::uint32_t mission_id = 0;
    int step_limit = 0, answered = -1;
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(run_for);
    swarm::msg::Mission m;
    swarm::msg::StepStates s;
    fdds::SampleInfo info;
    while (std::chrono::steady_clock::now() < until && (step_limit == 0 || answered + 1 < step_limit)) {
      state_r->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 20000000));
      status_w->assert_liveliness();  // manual liveliness, as swarm-onboard does
      while (mission_r->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data || m.command() != swarm::msg::COMMAND_START) continue;
        mission_id = m.mission_id();
        step_limit = m.step_limit();
        st.mission_id = mission_id;
        st.state = swarm::link::Lifecycle::kActive;
        swarm::dds::to_msg(st, st_msg);
        status_w->write(&st_msg);
      }
      while (state_r->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data || s.mission_id() != mission_id || s.step() <= answered) continue;
        const bool mine =
            std::any_of(s.uavs().begin(), s.uavs().end(),
                        [uav](const swarm::msg::UavState& u) { return u.uav_id() == uav; });
        if (!mine) continue;
        swarm::link::ActionMsg a;
        a.mission_id = mission_id;
        a.step = s.step();
        swarm::msg::ActionCommand out;
        a.uav_id = 99;  // not in the mission
        a.ax = 0.5f;
        swarm::dds::to_msg(a, out);
        action_w->write(&out);
        a.uav_id = uav;
        a.ax = std::numeric_limits<float>::quiet_NaN();
        swarm::dds::to_msg(a, out);
        action_w->write(&out);
        a.ax = 5.0f;  // outside [-1, 1]
        swarm::dds::to_msg(a, out);
        action_w->write(&out);
        answered = s.step();
      }
    }
    std::fprintf(stderr, "loopback_fault_uav: answered up to step %d\n", answered);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "loopback_fault_uav: error: %s\n", e.what());
    return 2;
  }
}
