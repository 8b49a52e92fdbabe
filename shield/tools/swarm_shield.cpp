// swarm-shield: the collision shield's benchmark. Times Shield::filter() per call for
// navigate with N = 3, 10, 30 UAVs and roundup (3 pursuers, 2 obstacles), over random
// scenes drawn with the project's Rng (reproducible): every call, and the calls that had
// to search (the actor's action was unsafe), which are the slow ones. Each scene's call is
// timed kRepeats times and the fastest kept, so a preempted call on a loaded machine does
// not count as the shield's time.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "swarm/cli/parse.hpp"
#include "swarm/shield/shield.hpp"
#include "swarm/world/rng.hpp"

namespace sh = swarm::shield;
namespace sw = swarm::world;

namespace {

constexpr int kRepeats = 5;

struct Times {
  std::vector<double> all, searched;  // ns per call
};

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

// Scenes: the standard arena scaled so that the density of UAVs stays that of N = 3, speeds
// up to 1.5 m/s, full-range actions; each scene is filtered by agent 0, twice (the second
// call has a previous view, so the others' velocities are estimated).
Times run(const sw::MissionParams& p, const sh::Params& sp, int scenes, std::uint64_t seed) {
  sw::Rng rng(seed);
  const int n = sw::num_agents(p);
  const double half = p.agent_spawn * std::sqrt(std::max(1.0, p.num_uavs / 3.0));
  std::vector<sw::Vec2> pos(n), vel(n), prev(n), fixed(sw::num_fixed(p));
  sh::Shield shield(p, 0, sp);
  Times t;
  t.all.reserve(scenes);
  volatile double sink = 0.0;
  for (int k = 0; k < scenes; ++k) {
    for (int i = 0; i < n; ++i) {
      pos[i] = {rng.uniform(-half, half), rng.uniform(-half, half)};
      vel[i] = {rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)};
      prev[i] = pos[i] - vel[i] * p.dt;
    }
    for (auto& f : fixed) f = {rng.uniform(-0.9 * half, 0.9 * half), rng.uniform(-0.9 * half, 0.9 * half)};
    const sw::Vec2 u{rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)};
    const sw::AgentsView view{pos.data(), vel.data(), fixed.data()};
    double ns = 1e300;
    for (int r = 0; r < kRepeats; ++r) {
      shield.reset();
      shield.filter(0, sw::AgentsView{prev.data(), vel.data(), fixed.data()}, u);
      const auto t0 = std::chrono::steady_clock::now();
      const sw::Vec2 out = shield.filter(1, view, u);
      const auto t1 = std::chrono::steady_clock::now();
      sink = sink + out.x;
      ns = std::min(ns, std::chrono::duration<double, std::nano>(t1 - t0).count());
    }
    t.all.push_back(ns);
    if (!(shield.last_clearance() >= 0.0) || shield.last_changed()) t.searched.push_back(ns);
  }
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"swarm-shield: benchmark of the collision shield (time per Shield::filter call)"};
  app.require_subcommand(1);
  int scenes = 20000;
  std::uint64_t seed = 1;
  sh::Params sp;
  sp.enabled = true;
  CLI::App* bench = app.add_subcommand("bench", "time filter() for navigate N = 3, 10, 30 and roundup");
  bench->add_option("--scenes", scenes, "random scenes per case")->check(CLI::Range(100, 10000000));
  bench->add_option("--seed", seed, "scene seed");
  bench->add_option("--margin", sp.margin, "shield margin, m")->check(CLI::Range(0.0, 10.0));
  bench->add_option("--horizon", sp.horizon, "shield horizon, steps")->check(CLI::Range(1, sh::kMaxHorizon));
  bench->add_flag("--contacts", sp.contacts, "predict the contact forces (shield.contacts)");
  bench->add_flag("--crowd", sp.crowd, "the crowd option (shield.crowd; implies --contacts)");
  SWARM_CLI_PARSE(app, argc, argv);

  std::printf("shield margin %.3f m, horizon %d steps%s, %d scenes per case (seed %llu)\n", sp.margin,
              sp.horizon, sp.crowd ? ", crowd" : sp.contacts ? ", contacts" : "", scenes,
              static_cast<unsigned long long>(seed));
  std::printf("%-22s %10s %10s %10s %10s | %9s %10s %10s\n", "case", "mean us", "p50 us", "p99 us",
              "max us", "searched", "mean us", "p99 us");
  struct Case {
    const char* name;
    sw::MissionParams p;
  };
  std::vector<Case> cases;
  for (int n : {3, 6, 10, 30}) {
    if (n == 6 && !sp.crowd) continue;  // the crowd option's mission size (reconnaissance6.yaml)
    sw::MissionParams p = sw::default_params(sw::Mission::kNavigate);
    p.num_uavs = n;
    p.num_landmarks = n;
    cases.push_back({n == 3 ? "navigate N=3" : n == 6 ? "navigate N=6" : n == 10 ? "navigate N=10" : "navigate N=30", p});
  }
  cases.push_back({"roundup 3+1, 2 obst.", sw::default_params(sw::Mission::kRoundup)});
  for (const Case& c : cases) {
    const Times t = run(c.p, sp, scenes, seed);
    std::printf("%-22s %10.3f %10.3f %10.3f %10.3f | %8.1f%% %10.3f %10.3f\n", c.name, mean(t.all) / 1e3,
                percentile(t.all, 0.5) / 1e3, percentile(t.all, 0.99) / 1e3, percentile(t.all, 1.0) / 1e3,
                100.0 * static_cast<double>(t.searched.size()) / static_cast<double>(t.all.size()),
                mean(t.searched) / 1e3, percentile(t.searched, 0.99) / 1e3);
  }
  return 0;
}
