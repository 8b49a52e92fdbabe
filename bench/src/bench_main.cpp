// swarm-bench: the runtime's speed in one run, one `key=value` per line.
//  raw_rtt_*    Fast DDS round trip of a StepStates out and an ActionCommand back between
//               this process and an echo child (same payloads and QoS as a step of a
//               3-UAV mission)
//  step3_*, step10_*  closed-loop lockstep step time (states out -> all actions in) of
//               swarm-groundstation with 3 / 10 swarm-onboard processes
//  step3_secure_*  the same with DDS Security (PKI-DH, AES-GCM; a keystore made with
//               scripts/swarm-keys, or --security DIR), and its ratio to the plain step3
//  deploy3_seconds, deploy3_secure_seconds  `swarm-ctl deploy` of the shipped navigate
//               models (about 80 KB each) to 3 idle swarm-onboard processes, until all 3
//               report them active (swarm-ctl's deploy_seconds: from its publishing, its
//               discovery of the UAVs included), plain and with DDS Security
//  inference_us actor forward pass per call (navigate actor, 64x64 hidden)
//  realtime10_missed  missed deadlines at 100 Hz, 10 UAVs, 1000 steps
// --scale instead (docs/scale.md): realtime missions of N = 10, 30, 50 UAVs at 100 and 10 Hz
// and 100 UAVs at 10 Hz (several per onboard process), one onboard process per UAV unless
// --uavs-per-process says otherwise (--rt-priority P: all of them under SCHED_FIFO):
//  scaleN_RATEhz_missed (the UAVs' missed deadlines), _gs_overruns (steps the ground
//               station itself started more than half a period late, apart from the UAVs'
//               misses), _step_median_us, _step_p99_us, _ready_s, _load1 (load average
//               before the run); where the time goes: _cpu_s (every process of the run,
//               start-up included), _gs_cpu_per_step_us (the ground station's CPU per step
//               while flying, all its threads), _gs_loop_cpu_s (its mission loop's thread),
//               _publish_us (median: build and write a step's states)
//  readyN_simple_s, readyN_server_s  start to every UAV ready (the first step can go) with
//               simple discovery and with the ground station as Discovery Server
// --shared DIR: the realtime missions are navigate30.yaml (100 and 10 Hz) and navigate100.yaml
// (10 Hz) flown by DIR/shared.actor, with _occupied (landmarks occupied / N at the last step).
// Models are random-weight actors made with swarm-model; everything runs on loopback.
#include "swarm/cli/parse.hpp"
#include "swarm/process/realtime.hpp"
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fcntl.h>
#include <sys/resource.h>
#include <signal.h>
#include <spawn.h>
#include <sys/utsname.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "swarm/dds/participant.hpp"
#include "swarm/policy/actor.hpp"

extern char** environ;

namespace fs = std::filesystem;
namespace fdds = eprosima::fastdds::dds;
using TopicId = swarm::dds::Participant::TopicId;
using Clock = std::chrono::steady_clock;

namespace {

std::string exe_dir() { return fs::read_symlink("/proc/self/exe").parent_path().string(); }

// Runs a program to its end, returning its stdout; throws when it cannot start.
std::string run_capture(const std::vector<std::string>& args, int* rc) {
  std::string cmd;
  for (const std::string& a : args) cmd += "'" + a + "' ";
  cmd += "2>/dev/null";
  std::FILE* p = popen(cmd.c_str(), "r");
  if (!p) throw std::runtime_error("cannot run " + args[0]);
  std::string out;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  *rc = pclose(p);
  return out;
}

std::map<std::string, std::string> key_values(const std::string& text) {
  std::map<std::string, std::string> kv;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto eq = line.find('=');
    if (eq != std::string::npos) kv[line.substr(0, eq)] = line.substr(eq + 1);
  }
  return kv;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * v.size()))];
}

// The echo child: answers each StepStates with an ActionCommand of the same step.
int echo(swarm::dds::Options options, int count) {
  options.uav_id = 0;
  swarm::dds::Participant p(options);
  auto* w = p.writer(TopicId::kAction, swarm::dds::kActionWriterProfile);
  auto* r = p.reader(TopicId::kState, swarm::dds::kStateReaderProfile);
  swarm::msg::StepStates s;
  swarm::msg::ActionCommand a;
  fdds::SampleInfo info;
  const auto until = Clock::now() + std::chrono::seconds(60);
  int answered = 0;
  while (answered < count && Clock::now() < until) {
    if (!r->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 100000000))) continue;
    while (r->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      a.uav_id(s.uavs().empty() ? 0 : s.uavs().front().uav_id());
      a.step(s.step());
      w->write(&a);
      ++answered;
    }
  }
  return 0;
}

std::vector<double> raw_rtt(const swarm::dds::Options& options, int count) {
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  std::vector<std::string> args = {self, "--echo", "--count", std::to_string(count + 50),
                                   "--domain", std::to_string(options.domain), "--qos",
                                   options.qos_file};
  std::vector<char*> argv;
  for (std::string& s : args) argv.push_back(s.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, self.c_str(), nullptr, nullptr, argv.data(), environ) != 0) {
    throw std::runtime_error("cannot start the echo process");
  }
  std::vector<double> rtt;
  {
    swarm::dds::Participant p(options);
    auto* w = p.writer(TopicId::kState, swarm::dds::kStateWriterProfile);
    auto* r = p.reader(TopicId::kAction, swarm::dds::kActionReaderProfile);
    fdds::PublicationMatchedStatus pm;
    const auto until = Clock::now() + std::chrono::seconds(20);
    do {
      w->get_publication_matched_status(pm);
      std::this_thread::sleep_for(std::chrono::milliseconds(10));  // discovery poll, bounded
    } while (pm.current_count == 0 && Clock::now() < until);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // let the reverse path match
    swarm::msg::StepStates s;
    s.uavs().resize(3);  // the states of a 3-UAV step
    for (std::size_t k = 0; k < s.uavs().size(); ++k) {
      s.uavs()[k].uav_id(static_cast<std::uint16_t>(k));
    }
    swarm::msg::ActionCommand a;
    fdds::SampleInfo info;
    for (int i = 0; i < count + 50; ++i) {
      s.step(i);
      const auto t0 = Clock::now();
      w->write(&s);
      bool got = false;
      while (!got && r->wait_for_unread_message(eprosima::fastrtps::Duration_t(1, 0))) {
        while (r->take_next_sample(&a, &info) == ReturnCode_t::RETCODE_OK) {
          got = got || (info.valid_data && a.step() == i);
        }
      }
      const double us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
      if (got && i >= 50) rtt.push_back(us);  // the first 50: warm-up
    }
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return rtt;
}

std::string make_models(const fs::path& dir, int n) {
  fs::create_directories(dir);
  for (int i = 0; i < n; ++i) {
    int rc = 0;
    run_capture({exe_dir() + "/swarm-model", "random", "--out",
                 (dir / ("agent" + std::to_string(i) + ".actor")).string(), "--mission", "navigate",
                 "--role", "uav", "--agent", std::to_string(i), "--agents", std::to_string(n),
                 "--obs", std::to_string(4 + 2 * n + 4 * (n - 1)), "--seed", std::to_string(i + 1)},
                &rc);
    if (rc != 0) throw std::runtime_error("swarm-model random failed");
  }
  return dir.string();
}

// How a mission is launched beyond its size and mode (swarm-groundstation options).
struct Launch {
  double rate_hz = 100.0;
  int uavs_per_process = 1;
  bool discovery_server = false;
  int rt_priority = 0;  // swarm-groundstation --rt-priority (and so its UAVs); 0: not given
  // --shared DIR: DIR/shared.actor flies every UAV of the shipped config/missions/navigate<N>.yaml
  // (its world and local observation; its run: section replaced) instead of N random actors.
  std::string shared_models;
};

// The shipped mission file config/missions/NAME.yaml (found relative to build/bin) without its
// run: section and the comment above it.
std::string shipped_mission_without_run(const std::string& name) {
  const fs::path file = (fs::path(exe_dir()) / ".." / ".." / "config" / "missions" / (name + ".yaml"))
                            .lexically_normal();
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open (swarm-bench --shared flies it)");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  s = s.substr(0, s.find("\nrun:"));
  const std::size_t comment = s.rfind("\n# `run:`");
  return (comment == std::string::npos ? s : s.substr(0, comment)) + "\n";
}

std::map<std::string, std::string> mission(const fs::path& tmp, int n, const std::string& mode,
                                           int steps, int domain, const std::string& qos,
                                           const std::string& keystore = "",
                                           const Launch& launch = {}) {
  const bool shared = !launch.shared_models.empty();
  const fs::path models = shared ? fs::path(launch.shared_models) : tmp / ("models" + std::to_string(n));
  if (!shared && !fs::exists(models / ("agent" + std::to_string(n - 1) + ".actor"))) make_models(models, n);
  const fs::path yaml = tmp / ("mission" + std::to_string(n) + mode + (shared ? "_shared" : "") + ".yaml");
  fs::create_directories(tmp);
  std::ofstream(yaml) << (shared ? shipped_mission_without_run("navigate" + std::to_string(n))
                                 : "mission: navigate\nworld:\n  uavs: " + std::to_string(n) +
                                       "\n  landmarks: " + std::to_string(n) + "\n")
                      << "run:\n  mode: " << mode << "\n  rate_hz: " << launch.rate_hz
                      << "\n  steps: " << steps << "\n  ready_timeout: 120\n";
  int rc = 0;
  std::vector<std::string> args = {exe_dir() + "/swarm-groundstation", "--mission", yaml.string(),
                                   "--launch-onboard", "--models", models.string(), "--domain",
                                   std::to_string(domain), "--qos", qos};
  if (!keystore.empty()) args.insert(args.end(), {"--security", keystore});
  if (launch.uavs_per_process > 1) {
    args.insert(args.end(), {"--uavs-per-process", std::to_string(launch.uavs_per_process)});
  }
  if (launch.discovery_server) args.insert(args.end(), {"--discovery", "server"});
  if (launch.rt_priority > 0) args.insert(args.end(), {"--rt-priority", std::to_string(launch.rt_priority)});
  const std::string out = run_capture(args, &rc);
  return key_values(out);
}

// The keystore for the secure figures: --security DIR, else a new one made in `tmp` by
// scripts/swarm-keys (found relative to build/bin); "" when neither is there.
std::string bench_keystore(const std::string& given, const fs::path& tmp) {
  if (!given.empty()) return given;
  const fs::path tool = fs::path(exe_dir()) / ".." / ".." / "scripts" / "swarm-keys";
  std::error_code ec;
  if (!fs::exists(tool, ec)) return "";
  fs::create_directories(tmp);
  const std::string ks = (tmp / "keys").string();
  int rc = 0;
  run_capture({tool.lexically_normal().string(), "init", ks, "--uavs", "10"}, &rc);
  return rc == 0 ? ks : "";
}

// CPU seconds of the waited-for children (and theirs: the onboard processes of a run).
double children_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double load1() {
  double l = -1.0;
  if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &l) != 1) l = -1.0;
    std::fclose(f);
  }
  return l;
}

std::string machine() {
  std::ifstream in("/proc/cpuinfo");
  std::string line, model = "?";
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  }
  return model + ", " + std::to_string(std::thread::hardware_concurrency()) + " cores";
}

// The kernel, and how many of the kernel's DAMON monitors run: their passes cost the
// missions of one process per UAV deadlines on some VMs (docs/scale.md, "Missed deadlines
// in bursts"). "absent" without DAMON's sysfs interface.
std::string kernel_and_damon() {
  utsname u{};
  const std::string kernel = uname(&u) == 0 ? u.release : "?";
  const fs::path dir = "/sys/kernel/mm/damon/admin/kdamonds";
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return "kernel=" + kernel + "\ndamon=absent";
  int on = 0, all = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    std::ifstream in(e.path() / "state");
    std::string state;
    if (!(in >> state)) continue;  // nr_kdamonds is a file, not a monitor
    ++all;
    on += state == "on" ? 1 : 0;
  }
  return "kernel=" + kernel + "\ndamon=" + std::to_string(on) + " of " + std::to_string(all) +
         " kdamonds on";
}

// A progress line on stderr as each section starts (stdout keeps the key=value figures):
// "swarm-bench: [3/8] ... (12.0 s so far)". The whole run takes tens of seconds.
class Progress {
 public:
  explicit Progress(int sections) : sections_(sections), t0_(std::chrono::steady_clock::now()) {}
  void section(const std::string& what) {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    std::fprintf(stderr, "swarm-bench: [%d/%d] %s (%.1f s so far)\n", ++done_, sections_,
                 what.c_str(), s);
  }

 private:
  int sections_, done_ = 0;
  std::chrono::steady_clock::time_point t0_;
};

// --scale: the realtime missions of docs/scale.md, one key=value line per figure.
int scale(const fs::path& tmp, const swarm::dds::Options& options, int steps, int per_process,
          int rt_priority, const std::string& shared) {
  std::printf("machine=%s\n%s\nload1_start=%.2f\nrt_priority=%d\n", machine().c_str(),
              kernel_and_damon().c_str(), load1(), rt_priority);
  std::fflush(stdout);
  int domain = options.domain;
  struct Case {
    int n;
    double rate;
    int per_process;
  };
  std::vector<Case> cases;
  // --shared: navigate30.yaml and navigate100.yaml, whose landmarks a trained actor may cover.
  for (int n : shared.empty() ? std::vector<int>{10, 30, 50} : std::vector<int>{30}) {
    for (double rate : {100.0, 10.0}) cases.push_back({n, rate, per_process});
  }
  cases.push_back({100, 10.0, std::max(per_process, 10)});
  Progress progress(static_cast<int>(cases.size()) + 6);
  for (const Case& c : cases) {
    const std::string key = "scale" + std::to_string(c.n) + "_" +
                            std::to_string(static_cast<int>(c.rate)) + "hz";
    progress.section("realtime mission, " + std::to_string(c.n) + " UAVs at " +
                     std::to_string(static_cast<int>(c.rate)) + " Hz, " + std::to_string(steps) +
                     " steps");
    const double load = load1();
    Launch launch;
    launch.rate_hz = c.rate;
    launch.uavs_per_process = c.per_process;
    launch.rt_priority = rt_priority;
    launch.shared_models = shared;
    const double cpu0 = children_cpu_s();
    auto r = mission(tmp, c.n, "realtime", steps, domain++, options.qos_file, "", launch);
    const double cpu = children_cpu_s() - cpu0;
    std::printf("%s_uavs_per_process=%d\n%s_steps=%s\n%s_missed=%s\n%s_gs_overruns=%s\n"
                "%s_step_median_us=%s\n%s_step_p99_us=%s\n%s_ready_s=%s\n%s_load1=%.2f\n",
                key.c_str(), c.per_process, key.c_str(), r["steps"].c_str(), key.c_str(),
                r["missed_deadlines"].c_str(), key.c_str(), r["gs_overruns"].c_str(),
                key.c_str(), r["step_median_us"].c_str(),
                key.c_str(), r["step_p99_us"].c_str(), key.c_str(), r["ready_s"].c_str(),
                key.c_str(), load);
    std::printf("%s_cpu_s=%.2f\n%s_gs_cpu_per_step_us=%s\n%s_gs_loop_cpu_s=%s\n"
                "%s_publish_us=%s\n",
                key.c_str(), cpu, key.c_str(), r["cpu_per_step_us"].c_str(), key.c_str(),
                r["loop_cpu_s"].c_str(), key.c_str(), r["phase_publish_us_median"].c_str());
    if (!shared.empty() && !r["landmarks_occupied"].empty()) {
      // Landmarks occupied at the last step (summary.json's metrics.landmarks_occupied) / N.
      std::printf("%s_occupied=%.3f\n", key.c_str(), std::stod(r["landmarks_occupied"]) / c.n);
    }
    if (r["outcome"] == "error" || r["outcome"].empty()) {
      std::printf("%s_error=%s\n", key.c_str(), r["error"].empty() ? "no result" : r["error"].c_str());
    }
    std::fflush(stdout);
  }
  // Ready time alone: short lockstep missions, simple discovery against the server.
  for (int n : {10, 30, 50}) {
    for (bool server : {false, true}) {
      Launch launch;
      launch.uavs_per_process = per_process;
      launch.discovery_server = server;
      launch.rt_priority = rt_priority;
      progress.section("ready time, " + std::to_string(n) + " UAVs, " +
                       (server ? "Discovery Server" : "simple discovery"));
      auto r = mission(tmp, n, "lockstep", 10, domain++, options.qos_file, "", launch);
      std::printf("ready%d_%s_s=%s\n", n, server ? "server" : "simple",
                  r["ready_s"].empty() ? "error" : r["ready_s"].c_str());
      std::fflush(stdout);
    }
  }
  std::printf("load1_end=%.2f\n", load1());
  return 0;
}

pid_t spawn_logged(std::vector<std::string> args, const std::string& log) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, args[0].c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw std::runtime_error("cannot start " + args[0]);
  return pid;
}

bool log_has(const std::string& log, const std::string& text) {
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str().find(text) != std::string::npos;
}

// swarm-ctl deploy of the shipped navigate models to 3 idle onboard processes (started
// with old random models); its deploy_seconds, or "" when it did not deploy all 3.
std::string deploy3(const fs::path& tmp, int domain, const std::string& qos,
                    const std::string& keystore) {
  const fs::path shipped = fs::path(exe_dir()) / ".." / ".." / "models" / "navigate";
  std::error_code ec;
  if (!fs::exists(shipped / "agent0.actor", ec)) return "";
  const fs::path dir = tmp / ("deploy" + std::to_string(domain));
  fs::create_directories(dir / "store");
  const std::string old = make_models(dir / "old", 3);
  const std::string ctl = exe_dir() + "/swarm-ctl";
  const std::string key = (dir / "operator").string();
  int rc = 0;
  run_capture({ctl, "keygen", "--out", key}, &rc);
  if (rc != 0) throw std::runtime_error("swarm-ctl keygen failed");
  std::vector<std::string> dds = {"--domain", std::to_string(domain), "--qos", qos,
                                  "--topic-prefix", "swarm_bench_deploy"};
  if (!keystore.empty()) dds.insert(dds.end(), {"--security", keystore});
  std::vector<pid_t> uavs;
  for (int i = 0; i < 3; ++i) {
    std::vector<std::string> a = {exe_dir() + "/swarm-onboard", "--uav", std::to_string(i),
                                  "--model", old + "/agent" + std::to_string(i) + ".actor",
                                  "--operator-key", key + ".pub", "--model-store",
                                  (dir / "store").string()};
    a.insert(a.end(), dds.begin(), dds.end());
    uavs.push_back(spawn_logged(a, (dir / ("uav" + std::to_string(i) + ".log")).string()));
  }
  // Idle and ready first: the figure is the deployment, not the processes' start.
  const auto until = Clock::now() + std::chrono::seconds(30);
  for (int i = 0; i < 3; ++i) {
    const std::string log = (dir / ("uav" + std::to_string(i) + ".log")).string();
    while (!log_has(log, "; ready") && Clock::now() < until) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));  // poll, bounded
    }
  }
  std::vector<std::string> a = {ctl};
  a.insert(a.end(), dds.begin(), dds.end());
  a.insert(a.end(), {"--timeout", "20", "deploy", "--version", "1", "--models", shipped.lexically_normal().string(),
                     "--key", key + ".key"});
  const auto kv = key_values(run_capture(a, &rc));
  for (pid_t pid : uavs) kill(pid, SIGTERM);
  for (pid_t pid : uavs) waitpid(pid, nullptr, 0);
  const auto it = kv.find("deployed");
  if (it == kv.end() || it->second != "3/3") return "";
  return kv.count("deploy_seconds") ? kv.at("deploy_seconds") : "";
}

double inference_us(const fs::path& tmp) {
  const swarm::policy::Actor actor =
      swarm::policy::load_actor(make_models(tmp / "models3", 3) + "/agent0.actor");
  swarm::policy::ActorRunner runner(actor);
  std::vector<float> obs(runner.obs_dim(), 0.1f);
  float act[2];
  constexpr int kCalls = 200000;
  const auto t0 = Clock::now();
  for (int i = 0; i < kCalls; ++i) {
    obs[0] = static_cast<float>(i % 7) * 0.01f;  // vary the input so nothing is hoisted
    runner.run(obs.data(), act);
  }
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / kCalls;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "swarm-bench: DDS round trip, closed-loop step time (plain and secure), deploy time, "
      "inference time"};
  swarm::dds::Options options;
  options.domain = 200;
  bool is_echo = false;
  int count = 2000;
  int steps = 1000;
  app.add_option("--domain", options.domain, "DDS domain id (bench uses D..D+4)")
      ->capture_default_str()
      ->check(CLI::Range(0, 228));
  app.add_option("--security", options.keystore,
                 "keystore for the secure figures (default: a new one made with scripts/swarm-keys)");
  app.add_option("--qos", options.qos_file, "QoS profile XML");
  app.add_option("--count", count, "round trips to measure")->capture_default_str();
  app.add_option("--steps", steps, "closed-loop steps per measurement")->capture_default_str();
  app.add_flag("--echo", is_echo, "internal: run as the echo process");
  bool scale_run = false;
  int per_process = 1;
  CLI::Option* scale_flag = app.add_flag("--scale", scale_run,
               "instead: realtime missions of 10, 30, 50 and 100 UAVs and the ready times with "
               "simple discovery and the Discovery Server (docs/scale.md; about 15 min, uses "
               "domains D..D+13)");
  app.add_option("--uavs-per-process", per_process,
                 "--scale: UAVs per swarm-onboard process (the 100-UAV case: at least 10)")
      ->capture_default_str()
      ->check(CLI::Range(1, 128));
  int rt_priority = 0;
  app.add_option("--rt-priority", rt_priority,
                 "--scale: fly every mission with swarm-groundstation --rt-priority P (SCHED_FIFO "
                 "for the ground station and its UAVs; needs root or CAP_SYS_NICE)")
      ->check(CLI::Range(swarm::process::kMinRtPriority, swarm::process::kMaxRtPriority))
      ->needs(scale_flag);
  std::string shared;
  app.add_option("--shared", shared,
                 "--scale: the realtime missions are config/missions/navigate30.yaml and "
                 "navigate100.yaml flown by DIR/shared.actor (a shared actor of their observation), "
                 "with scaleN_RATEhz_occupied (landmarks occupied / N at the last step)")
      ->check(CLI::ExistingDirectory)
      ->needs(scale_flag);
  SWARM_CLI_PARSE(app, argc, argv);
  try {
    options.qos_file = swarm::dds::find_qos_file(options.qos_file);
    options.topic_prefix = "swarm_bench";
    const std::string given_keystore = options.keystore;  // for the missions only
    options.keystore.clear();
    if (is_echo) return echo(options, count);

    const fs::path tmp = fs::temp_directory_path() / ("swarm-bench-" + std::to_string(getpid()));
    if (scale_run) {
      if (options.domain > 232 - 13) {
        std::fprintf(stderr, "swarm-bench: --scale uses domains D..D+12: give --domain <= 219\n");
        return 2;
      }
      const int rc = scale(tmp, options, steps, per_process, rt_priority, shared);
      fs::remove_all(tmp);
      return rc;
    }
    if (given_keystore.empty()) {
      std::fprintf(stderr, "swarm-bench: making a DDS Security keystore for the secure figures "
                           "(scripts/swarm-keys init)\n");
    }
    const std::string keystore = bench_keystore(given_keystore, tmp);
    Progress progress(keystore.empty() ? 6 : 8);
    progress.section("DDS round trip, " + std::to_string(count) + " samples");
    const std::vector<double> rtt = raw_rtt(options, count);
    std::printf("raw_rtt_median_us=%.1f\nraw_rtt_p99_us=%.1f\nraw_rtt_samples=%zu\n",
                percentile(rtt, 0.5), percentile(rtt, 0.99), rtt.size());
    std::fflush(stdout);
    progress.section("closed loop, 3 UAVs, lockstep, " + std::to_string(steps) + " steps");
    auto s3 = mission(tmp, 3, "lockstep", steps, options.domain + 1, options.qos_file);
    std::printf("step3_median_us=%s\nstep3_p99_us=%s\n", s3["step_median_us"].c_str(),
                s3["step_p99_us"].c_str());
    std::fflush(stdout);
    if (keystore.empty()) {
      std::printf("step3_secure=skipped (no --security DIR and no scripts/swarm-keys)\n");
    } else {
      progress.section("closed loop, 3 UAVs, lockstep, with DDS Security");
      auto sec = mission(tmp, 3, "lockstep", steps, options.domain + 4, options.qos_file,
                         keystore);
      std::printf("step3_secure_median_us=%s\nstep3_secure_p99_us=%s\n",
                  sec["step_median_us"].c_str(), sec["step_p99_us"].c_str());
      const double plain = std::atof(s3["step_median_us"].c_str());
      const double secure = std::atof(sec["step_median_us"].c_str());
      if (plain > 0.0 && secure > 0.0) std::printf("step3_secure_ratio=%.2f\n", secure / plain);
    }
    std::fflush(stdout);
    progress.section("deploy of 3 models over the air");
    const std::string deployed = deploy3(tmp, options.domain + 1, options.qos_file, "");
    std::printf("deploy3_seconds=%s\n", deployed.empty() ? "failed" : deployed.c_str());
    if (!keystore.empty()) {
      progress.section("deploy of 3 models over the air, with DDS Security");
      const std::string sec = deploy3(tmp, options.domain + 4, options.qos_file, keystore);
      std::printf("deploy3_secure_seconds=%s\n", sec.empty() ? "failed" : sec.c_str());
    }
    std::fflush(stdout);
    progress.section("closed loop, 10 UAVs, lockstep, " + std::to_string(steps) + " steps");
    auto s10 = mission(tmp, 10, "lockstep", steps, options.domain + 2, options.qos_file);
    std::printf("step10_median_us=%s\nstep10_p99_us=%s\n", s10["step_median_us"].c_str(),
                s10["step_p99_us"].c_str());
    std::fflush(stdout);
    progress.section("actor inference time");
    std::printf("inference_us=%.3f\n", inference_us(tmp));
    std::fflush(stdout);
    progress.section("realtime mission, 10 UAVs at 100 Hz, " + std::to_string(steps) + " steps");
    auto rt = mission(tmp, 10, "realtime", steps, options.domain + 3, options.qos_file);
    std::printf("realtime10_100hz_steps=%s\nrealtime10_100hz_missed=%s\n", rt["steps"].c_str(),
                rt["missed_deadlines"].c_str());
    fs::remove_all(tmp);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swarm-bench: error: %s\n", e.what());
    return 2;
  }
}
