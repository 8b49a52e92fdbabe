// swarm-sim: the world on its own. `replay` runs a golden MPE episode through the world
// (and checks it), `bench` measures env steps per second, `rollout` runs one seeded
// episode of a mission file with random actions and prints what happened, `spawns` counts
// the resets whose agents start overlapping.
#include "swarm/cli/parse.hpp"
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <regex>
#include <string>
#include <vector>

#include "swarm/world/config.hpp"
#include "swarm/world/episode.hpp"
#include "swarm/world/world.hpp"

namespace sw = swarm::world;
using nlohmann::json;

namespace {

// The check is exact. Positions, velocities and rewards (double) must equal the golden
// file's float64 values bit for bit. Observations are float32 (MPE casts them, the golden
// file stores the float64 values before the cast): each must equal the float32 rounding of
// the golden value exactly, so it is within half a float32 ulp (|x| * 2^-24) of it.

int count_from(const std::string& env, const std::string& key, int def) {
  std::smatch m;
  if (std::regex_search(env, m, std::regex(key + "=(\\d+)"))) return std::stoi(m[1]);
  return def;
}

struct Golden {
  sw::MissionParams params;
  sw::State init;
  std::vector<std::vector<sw::Vec2>> actions;  // per step, per agent: u
  json doc;
};

Golden load_golden(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open file");
  Golden g;
  try {
    g.doc = json::parse(in);
    const std::string scenario = g.doc.at("scenario").get<std::string>();
    const std::string env = g.doc.value("pettingzoo_env", std::string());
    const auto& agents = g.doc.at("init").at("agents");
    const auto& fixed = g.doc.at("init").at("landmarks");
    const int n = static_cast<int>(agents.size());
    if (scenario == "spread") {
      g.params = sw::default_params(sw::Mission::kNavigate);
      g.params.num_uavs = n;
      g.params.num_landmarks = static_cast<int>(fixed.size());
    } else if (scenario == "tag") {
      g.params = sw::default_params(sw::Mission::kRoundup);
      g.params.num_uavs = count_from(env, "num_adversaries", 3);
      g.params.num_targets = n - g.params.num_uavs;
      g.params.num_obstacles = static_cast<int>(fixed.size());
    } else {
      throw std::runtime_error("scenario '" + scenario + "' is neither spread nor tag");
    }
    sw::validate(g.params);
    if (sw::num_agents(g.params) != n) throw std::runtime_error("agent count mismatch");
    for (const auto& a : agents) {
      g.init.p.push_back({a.at("p").at(0).get<double>(), a.at("p").at(1).get<double>()});
      g.init.v.push_back({a.at("v").at(0).get<double>(), a.at("v").at(1).get<double>()});
    }
    for (const auto& l : fixed) g.init.fixed.push_back({l.at(0).get<double>(), l.at(1).get<double>()});
    for (const auto& step : g.doc.at("actions")) {
      if (static_cast<int>(step.size()) != n) throw std::runtime_error("actions: wrong agent count");
      std::vector<sw::Vec2> u;
      for (const auto& a : step) {
        const std::vector<double> a5 = a.get<std::vector<double>>();
        if (a5.size() != 5) throw std::runtime_error("actions: expected 5 floats per agent");
        u.push_back(sw::mpe_action_to_u(a5.data()));
      }
      g.actions.push_back(std::move(u));
    }
  } catch (const json::exception& e) {
    throw std::runtime_error(path + ": not a golden episode file: " + e.what());
  }
  return g;
}

json vecs(const std::vector<sw::Vec2>& xs) {
  json out = json::array();
  for (const auto& x : xs) out.push_back({x.x, x.y});
  return out;
}

// The largest disagreement with the golden file seen in one kind of field, and where.
struct Worst {
  double err = 0.0;
  std::string where = "none";
  void see(double got, double want, const std::string& what) {
    if (got == want) return;
    double e = std::abs(got - want);
    if (!(e > 0.0) || !std::isfinite(e)) e = INFINITY;  // a NaN or an infinity
    if (e > err) {
      err = e;
      where = what;
    }
  }
};

int run_replay(const std::string& path, bool check) {
  const Golden g = load_golden(path);
  const sw::MissionParams& p = g.params;
  sw::State s = g.init;
  const int n = sw::num_agents(p);
  std::vector<float> obs;
  std::vector<double> rew(n);
  Worst state;      // p, v, rew: bit-exact
  Worst obs_cast;   // obs against float32(golden): bit-exact
  Worst obs_raw;    // obs against the float64 golden value: reported, bounded by the cast
  const json* steps = check ? &g.doc.at("steps") : nullptr;
  if (check && steps->size() != g.actions.size()) {
    std::cerr << path << ": steps and actions differ in length\n";
    return 2;
  }
  std::cout.precision(17);
  for (std::size_t k = 0; k < g.actions.size(); ++k) {
    sw::step(p, s, g.actions[k].data());
    sw::observe_all(p, s, obs);
    sw::rewards(p, s, sw::RewardScheme::kStandard, rew.data());
    json row;
    row["t"] = k + 1;
    row["p"] = vecs(s.p);
    row["v"] = vecs(s.v);
    json obs_rows = json::array();
    std::size_t off = 0;
    for (int i = 0; i < n; ++i) {
      const int d = sw::obs_dim(p, i);
      obs_rows.push_back(std::vector<double>(obs.begin() + off, obs.begin() + off + d));
      off += d;
    }
    row["obs"] = obs_rows;
    row["rew"] = rew;
    std::cout << row.dump() << "\n";
    if (!check) continue;
    const json& want = (*steps)[k];
    const std::string at = "step " + std::to_string(k + 1) + " ";
    for (int i = 0; i < n; ++i) {
      const std::string ag = "agent " + std::to_string(i) + " ";
      for (int c = 0; c < 2; ++c) {
        const std::string axis = c == 0 ? "x" : "y";
        state.see(c == 0 ? s.p[i].x : s.p[i].y, want.at("p").at(i).at(c).get<double>(),
                  at + ag + "p." + axis);
        state.see(c == 0 ? s.v[i].x : s.v[i].y, want.at("v").at(i).at(c).get<double>(),
                  at + ag + "v." + axis);
      }
      state.see(rew[i], want.at("rew").at(i).get<double>(), at + ag + "rew");
      const auto& wobs = want.at("obs").at(i);
      if (static_cast<int>(wobs.size()) != sw::obs_dim(p, i)) {
        std::cerr << path << ": " << at << ag << "obs has " << wobs.size()
                  << " values, the world builds " << sw::obs_dim(p, i) << "\n";
        return 1;
      }
      for (std::size_t j = 0; j < wobs.size(); ++j) {
        const double got = obs_rows[i][j].get<double>();
        const double golden = wobs[j].get<double>();
        const std::string field = at + ag + "obs[" + std::to_string(j) + "]";
        obs_cast.see(got, static_cast<double>(static_cast<float>(golden)), field);
        obs_raw.see(got, golden, field);
      }
    }
  }
  if (!check) return 0;
  const bool ok = state.err == 0.0 && obs_cast.err == 0.0;
  std::fprintf(stderr,
               "%s: %s; p, v, rew: worst error %.3g at %s (must be 0); obs vs float32(golden): "
               "worst error %.3g at %s (must be 0); obs vs float64 golden: worst %.3g at %s\n",
               path.c_str(), ok ? "PASS" : "FAIL", state.err, state.where.c_str(), obs_cast.err,
               obs_cast.where.c_str(), obs_raw.err, obs_raw.where.c_str());
  return ok ? 0 : 1;
}

// Env steps per second on one core: reset every episode_length steps, observations and
// standard rewards every step, actions drawn beforehand so the RNG is not measured.
double bench_case(const sw::MissionParams& p, double seconds) {
  sw::Rng rng(42);
  const int n = sw::num_agents(p);
  constexpr int kActionSets = 64;
  std::vector<sw::Vec2> actions(kActionSets * n);
  for (auto& a : actions) a = {rng.uniform(-1, 1), rng.uniform(-1, 1)};
  std::vector<float> obs;
  std::vector<double> rew(n);
  sw::State s = sw::reset(p, rng);
  sw::observe_all(p, s, obs);
  // Accumulated into a volatile so the optimiser cannot drop the measured work.
  volatile double sink = 0.0;
  long long steps = 0;
  const auto start = std::chrono::steady_clock::now();
  double elapsed = 0.0;
  while (elapsed < seconds) {
    for (int i = 0; i < 1000; ++i) {
      if (s.t == p.episode_length) s = sw::reset(p, rng);
      sw::step(p, s, &actions[(steps % kActionSets) * n]);
      sw::observe_all(p, s, obs);
      sw::rewards(p, s, sw::RewardScheme::kStandard, rew.data());
      sink = sink + rew[0] + obs[0];
      ++steps;
    }
    elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return steps / elapsed;
}

int run_bench(double seconds) {
  struct Case {
    std::string name;
    sw::MissionParams params;
  };
  std::vector<Case> cases;
  cases.push_back({"navigate N=3", sw::default_params(sw::Mission::kNavigate)});
  cases.push_back({"roundup 3+1+2", sw::default_params(sw::Mission::kRoundup)});
  for (int n : {30, 100}) {
    sw::MissionParams p = sw::default_params(sw::Mission::kNavigate);
    p.num_uavs = p.num_landmarks = n;
    cases.push_back({"navigate N=" + std::to_string(n), p});
  }
  for (const auto& c : cases) {
    std::printf("%s: %.0f steps/s\n", c.name.c_str(), bench_case(c.params, seconds));
    std::fflush(stdout);
  }
  return 0;
}

int run_rollout(const std::string& path, std::uint64_t seed) {
  const sw::MissionFile mf = sw::load_mission_file(path);
  const sw::MissionParams& p = mf.params;
  sw::Rng rng(seed);
  sw::State s = sw::reset(p, rng);
  const int n = sw::num_agents(p);
  std::vector<sw::Vec2> u(n);
  std::vector<double> rew(n);
  std::printf("%s: mission %s, %d agents, %d %s, seed %llu, random actions\n", path.c_str(),
              sw::to_string(p.mission), n, sw::num_fixed(p),
              p.mission == sw::Mission::kNavigate ? "landmarks" : "obstacles",
              static_cast<unsigned long long>(seed));
  double total_r = 0.0;
  for (int k = 0; k < p.episode_length; ++k) {
    for (auto& a : u) a = {rng.uniform(-1, 1), rng.uniform(-1, 1)};
    sw::step(p, s, u.data());
    sw::rewards(p, s, rew.data());
    const sw::StepMetrics m = sw::metrics(p, s);
    total_r += m.literature_reward;
    // Only the mission kind's figures: landmarks for navigate, obstacles and captures for roundup.
    if (p.mission == sw::Mission::kNavigate) {
      std::printf("step %2d  D=%.3f  uav_collisions=%d  occupied=%d  r0=%.3f\n", s.t, m.nearest_sum,
                  m.uav_collisions, m.landmarks_occupied, rew[0]);
    } else {
      std::printf("step %2d  D=%.3f  uav_collisions=%d  obstacle_contacts=%d  captures=%d  r0=%.3f\n",
                  s.t, m.nearest_sum, m.uav_collisions, m.obstacle_contacts, m.captures, rew[0]);
    }
  }
  std::printf("episode return R (literature scale) = %.3f\n", total_r);
  return 0;
}

// `spawns`: resets 0..n-1 by the seed rule of swarm-trainer eval (world/episode.hpp); how
// many start with at least one UAV pair overlapping (world::metrics, the spawn_overlaps of
// eval). separation >= 0 overrides world.spawn_separation.
int run_spawns(const std::string& path, int n, std::uint64_t seed, double separation) {
  sw::MissionParams p = sw::load_mission_file(path).params;
  if (separation >= 0.0) {
    p.spawn_separation = separation;
    sw::validate(p);
  }
  int with = 0;
  long pairs = 0;
  for (int e = 0; e < n; ++e) {
    sw::Rng rng(sw::episode_seed(seed, static_cast<std::uint64_t>(e)));
    const sw::State s = sw::reset(p, rng);
    const int overlapping = sw::metrics(p, s).uav_collisions;
    with += overlapping > 0;
    pairs += overlapping;
  }
  std::printf("%s: %d UAVs of radius %.3g m spawned in U[-%.3g, %.3g]^2 m, spawn_separation %.3g m; %d resets "
              "(seed %llu, episode e resets with Rng((seed << 32) + e)): %d start with a UAV pair overlapping "
              "(%.1f %%), %.3f overlapping pairs per reset\n",
              path.c_str(), p.num_uavs, p.uav.size, p.agent_spawn, p.agent_spawn, p.spawn_separation, n,
              static_cast<unsigned long long>(seed), with, 100.0 * with / n, static_cast<double>(pairs) / n);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"swarm-sim: the simulated world (MPE2 physics) on its own"};
  app.require_subcommand(1);

  auto* replay = app.add_subcommand("replay", "Replay a golden MPE episode (JSON) through the world");
  std::string file;
  bool check = false;
  replay->add_option("FILE", file, "golden episode file")->required();
  replay->add_flag("--check", check,
                   "compare with the file's steps, exactly: non-zero exit naming the worst field "
                   "unless p, v, rew equal the file's and every obs equals float32 of the file's");

  auto* bench = app.add_subcommand("bench", "Env steps per second, one core");
  double seconds = 1.0;
  bench->add_option("--seconds", seconds, "time per case, s")
      ->capture_default_str()
      ->check(CLI::Range(0.05, 60.0));

  auto* rollout = app.add_subcommand("rollout", "One seeded episode of a mission with random actions");
  std::string mission;
  std::uint64_t seed = 1;
  rollout->add_option("--mission", mission, "mission YAML file")->required();
  rollout->add_option("--seed", seed, "reset and action seed")->capture_default_str();

  auto* spawns = app.add_subcommand("spawns", "How many resets of a mission start with UAVs overlapping");
  std::string spawns_mission;
  int resets = 10000;
  std::uint64_t spawns_seed = 100000;
  double separation = -1.0;
  spawns->add_option("--mission", spawns_mission, "mission YAML file")->required();
  spawns->add_option("--resets", resets, "resets counted")->capture_default_str()->check(CLI::Range(1, 100000000));
  spawns->add_option("--seed", spawns_seed, "seed, as swarm-trainer eval --seed")->capture_default_str();
  spawns->add_option("--spawn-separation", separation,
                     "m between the agents at reset (overrides world.spawn_separation; 0: MPE spawns)")
      ->check(CLI::Range(0.0, 100.0));

  SWARM_CLI_PARSE(app, argc, argv);
  try {
    if (*replay) return run_replay(file, check);
    if (*bench) return run_bench(seconds);
    if (*rollout) return run_rollout(mission, seed);
    if (*spawns) return run_spawns(spawns_mission, resets, spawns_seed, separation);
  } catch (const std::exception& e) {
    std::cerr << "swarm-sim: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
