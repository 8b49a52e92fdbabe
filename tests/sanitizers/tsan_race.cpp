// tsan_race: proves that the ThreadSanitizer build, with tests/sanitizers/tsan.supp, still
// reports a data race in the project's own code when one side of it runs on a Fast DDS
// listener thread (as every listener of ours does). Built only in that build; run by
// tsan_race_test.sh.
//
// The process spawns a copy of itself as the writer (`--role writer`), which publishes
// mission samples until it gets SIGTERM. The reader's listener stores the id of each sample
// it takes in a global that main polls until it sees the id:
//   --mode race   a plain uint32_t, written by the listener thread and read by main with no
//                 synchronisation: a real data race, which TSan must report (exit 66);
//   --mode inversion  the id through std::atomic, but the listener locks mutex A then B (for
//                 its first sample only) and main, after it saw the id, B then A: a lock-order
//                 inversion (a potential deadlock), which TSan must report (exit 66) although
//                 the library's own inversions are suppressed. The two nested sections never
//                 overlap (the id is stored after the listener's, which never runs again), so
//                 the program cannot really deadlock: the writer keeps publishing, and a
//                 listener locking A then B for every sample once deadlocked with main under
//                 load (the test's timeout, on a clean-clone CI run);
//   --mode clean  the id through std::atomic, no nested locks: no report may appear (exit
//                 0), so the suppressions leave both processes clean.
// Exit status without TSan's: 0 seen, 1 not seen within --timeout, 2 usage or DDS error,
// 3 the listener ran on main's thread (the check would prove nothing), 4 the writer failed.
#include <CLI/CLI.hpp>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "swarm/dds/participant.hpp"

extern char** environ;

namespace {

using TopicId = swarm::dds::Participant::TopicId;
namespace fdds = eprosima::fastdds::dds;

constexpr std::uint32_t kMissionId = 4711;

std::uint32_t g_racy_id = 0;               // --mode race: no synchronisation at all
std::atomic<std::uint32_t> g_safe_id{0};   // --mode clean
std::atomic<bool> g_on_main_thread{false};
std::mutex g_a;
std::mutex g_b;
std::thread::id g_main_thread;
bool g_race = true;
bool g_inversion = false;

volatile sig_atomic_t g_stop = 0;
void on_term(int) { g_stop = 1; }

class RaceListener : public fdds::DataReaderListener {
 public:
  void on_data_available(fdds::DataReader* reader) override {
    fdds::SampleInfo info;
    while (reader->take_next_sample(&sample_, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      if (std::this_thread::get_id() == g_main_thread) g_on_main_thread = true;
      if (g_race) {
        g_racy_id = sample_.mission_id();  // the race: main reads this without a lock
      } else {
        if (g_inversion && !inverted_) {
          std::lock_guard<std::mutex> a(g_a);
          std::lock_guard<std::mutex> b(g_b);  // A then B
          inverted_ = true;
        }
        g_safe_id.store(sample_.mission_id());
      }
    }
  }

 private:
  swarm::msg::Mission sample_;
  bool inverted_ = false;  // the listener's nested section ran (on one Fast DDS thread)
};

int run_writer(const swarm::dds::Options& options) {
  signal(SIGTERM, on_term);
  swarm::dds::Participant p(options);
  auto* w = p.writer(TopicId::kMission, swarm::dds::kMissionWriterProfile);
  swarm::link::MissionInfo m;
  m.mission_id = kMissionId;
  m.kind = swarm::world::Mission::kNavigate;
  m.num_uavs = 1;
  m.fixed = {{0.5, 0.5}};
  m.uavs.push_back({0, swarm::world::Role::kUav, ""});
  m.dt = 0.1;
  m.step_limit = 25;
  m.state_timeout = 1.0;
  swarm::msg::Mission sample;
  swarm::dds::to_msg(m, sample);
  for (int i = 0; i < 1200 && !g_stop; ++i) {  // at most 60 s
    w->write(&sample);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return 0;
}

int run_reader(const swarm::dds::Options& options, const std::vector<std::string>& writer_args,
               double timeout, const std::string& mode) {
  g_main_thread = std::this_thread::get_id();
  std::vector<char*> argv;
  for (const auto& a : writer_args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t child = 0;
  if (posix_spawn(&child, "/proc/self/exe", nullptr, nullptr, argv.data(), environ) != 0) {
    std::fprintf(stderr, "tsan_race: error: cannot start the writer\n");
    return 2;
  }
  int status = 1;
  {
    RaceListener listener;
    swarm::dds::Participant p(options);
    auto* r = p.reader(TopicId::kMission, swarm::dds::kMissionReaderProfile, &listener,
                       fdds::StatusMask::data_available());
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::duration<double>(timeout);
    while (std::chrono::steady_clock::now() < deadline) {
      const std::uint32_t seen = g_race ? g_racy_id : g_safe_id.load();
      if (seen == kMissionId) {
        if (g_inversion) {
          std::lock_guard<std::mutex> b(g_b);
          std::lock_guard<std::mutex> a(g_a);  // B then A: the inversion
        }
        status = 0;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    r->set_listener(nullptr);
  }
  kill(child, SIGTERM);
  int child_status = 0;
  waitpid(child, &child_status, 0);
  if (status != 0) {
    std::fprintf(stderr, "tsan_race: no sample within %.0f s\n", timeout);
    return status;
  }
  if (g_on_main_thread) {
    std::fprintf(stderr, "tsan_race: the listener ran on main's thread\n");
    return 3;
  }
  if (!WIFEXITED(child_status) || WEXITSTATUS(child_status) != 0) {
    std::fprintf(stderr, "tsan_race: the writer failed (status %d)\n", child_status);
    return 4;
  }
  std::printf("tsan_race: listener thread stored mission %u, main saw it (mode %s)\n",
              kMissionId,
              mode.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"tsan_race: a deliberate data race between a Fast DDS listener and main "
               "(ThreadSanitizer check of the suppressions; test helper)"};
  std::string mode = "race";
  std::string role = "reader";
  double timeout = 30.0;
  swarm::dds::Options options;
  app.add_option("--mode", mode,
                 "race (plain variable) | inversion (nested locks in both orders) | clean")
      ->check(CLI::IsMember({"race", "inversion", "clean"}));
  app.add_option("--role", role, "reader (starts the writer) | writer")
      ->check(CLI::IsMember({"reader", "writer"}));
  app.add_option("--domain", options.domain, "DDS domain id");
  app.add_option("--qos", options.qos_file, "QoS profile XML");
  app.add_option("--topic-prefix", options.topic_prefix, "topic name prefix");
  app.add_option("--timeout", timeout, "s to wait for the sample");
  CLI11_PARSE(app, argc, argv);
  g_race = mode == "race";
  g_inversion = mode == "inversion";
  try {
    options.qos_file = swarm::dds::find_qos_file(options.qos_file);
    if (role == "writer") return run_writer(options);
    const std::vector<std::string> writer_args = {
        argv[0], "--role", "writer", "--domain", std::to_string(options.domain), "--qos",
        options.qos_file, "--topic-prefix", options.topic_prefix};
    return run_reader(options, writer_args, timeout, mode);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tsan_race: error: %s\n", e.what());
    return 2;
  }
}
