// loopback_fault_gs: a misbehaving ground station for the loopback tests. It publishes one
// navigate mission for 3 UAVs that is well formed on the wire but whose state_timeout is
// infinite (or, with --bad counts, whose assignments do not match num_uavs), then stays
// up so the mission topic keeps it for late joiners. An onboard process must refuse it.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <limits>
#include <thread>

#include "swarm/dds/participant.hpp"

using TopicId = swarm::dds::Participant::TopicId;

int main(int argc, char** argv) {
  CLI::App app{"loopback_fault_gs: publishes a mission a UAV must refuse (test helper)"};
  std::string bad = "timeout";
  double run_for = 20.0;  // s, upper bound on the helper's life
  swarm::dds::Options options;
  app.add_option("--bad", bad, "what is wrong: timeout (infinite) | counts")
      ->check(CLI::IsMember({"timeout", "counts"}));
  app.add_option("--domain", options.domain, "DDS domain id");
  app.add_option("--qos", options.qos_file, "QoS profile XML");
  app.add_option("--topic-prefix", options.topic_prefix, "topic name prefix");
  app.add_option("--run-for", run_for, "s before exiting");
  CLI11_PARSE(app, argc, argv);
  try {
    options.qos_file = swarm::dds::find_qos_file(options.qos_file);
    swarm::dds::Participant p(options);
    auto* mission_w = p.writer(TopicId::kMission, swarm::dds::kMissionWriterProfile);
    swarm::link::MissionInfo m;
    m.mission_id = 4242;
    m.kind = swarm::world::Mission::kNavigate;
    m.num_uavs = 3;
    m.fixed = {{0.5, 0.5}, {-0.5, 0.5}, {0.0, -0.5}};
    for (int i = 0; i < 3; ++i) m.uavs.push_back({i, swarm::world::Role::kUav, ""});
    m.dt = 0.1;
    m.step_limit = 25;
    m.state_timeout = std::numeric_limits<double>::infinity();
    if (bad == "counts") {
      m.state_timeout = 1.0;
      m.num_uavs = 2;  // 3 assignments
    }
    swarm::msg::Mission sample;
    swarm::dds::to_msg(m, sample);
    mission_w->write(&sample);
    std::printf("published mission %u (bad %s)\n", m.mission_id, bad.c_str());
    std::fflush(stdout);
    // Transient local: the sample stays available while this writer lives.
    std::this_thread::sleep_for(std::chrono::duration<double>(run_for));
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "loopback_fault_gs: error: %s\n", e.what());
    return 2;
  }
}
