// swarm-trainer: train, evaluate and benchmark MADDPG / improved MADDPG / DDPG actors.
#include <sys/resource.h>
#include <unistd.h>

#include "swarm/cli/parse.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "swarm/policy/actor.hpp"
#include "swarm/policy/model_set.hpp"
#include "swarm/trainer/bench.hpp"
#include "swarm/trainer/config.hpp"
#include "swarm/plan/recon_config.hpp"
#include "swarm/trainer/recon_eval.hpp"
#include "swarm/trainer/reexample.hpp"
#include "swarm/trainer/rollout.hpp"
#include "swarm/trainer/shared.hpp"
#include "swarm/trainer/train.hpp"
#include "swarm/world/config.hpp"

#ifndef SWARM_GIT_COMMIT
#define SWARM_GIT_COMMIT "unknown"
#endif

namespace {

using namespace swarm;

// Episodes of the random and no-op baselines printed before a training run (about 0.2 s).
constexpr int kBaselineEpisodes = 300;

struct TrainArgs {
  std::string config;
  long long seed = -1;
  int episodes = 0;
  std::string out;
  int threads = 0;
  std::string resume;
  int stop_after = 0;
};

// A staged config (`stages:`): the shared actor's curriculum (trainer/shared.hpp).
int cmd_train_shared(const TrainArgs& a) {
  trainer::SharedConfig c = trainer::load_shared_config(a.config);
  if (a.episodes > 0) {
    throw std::runtime_error("--episodes: " + a.config + " is a staged config; set each stage's episodes in it");
  }
  if (a.seed >= 0) {
    c.train.seed = static_cast<std::uint64_t>(a.seed);
    c.train.config_text += "\n# swarm-trainer train command-line overrides: seed=" + std::to_string(a.seed) + "\n";
  }
  trainer::SharedTrainOptions o;
  o.out_dir = !a.resume.empty() ? a.resume
                                : (a.out.empty() ? "runs/" + std::filesystem::path(a.config).stem().string() : a.out);
  if (!a.resume.empty() && !a.out.empty() && a.out != a.resume) {
    throw std::runtime_error("--resume " + a.resume + " continues that directory; --out " + a.out + " differs");
  }
  o.resume = !a.resume.empty();
  o.stop_after = a.stop_after;
  o.git_commit = SWARM_GIT_COMMIT;
  std::string plan;
  for (const trainer::SharedStage& s : c.stages) {
    std::string uavs;
    for (const trainer::SharedMission& m : s.mix) uavs += (uavs.empty() ? "" : "+") + std::to_string(m.params.num_uavs);
    plan += (plan.empty() ? "" : ", ") + uavs + " UAVs x " + std::to_string(s.episodes);
  }
  std::fprintf(stderr, "%s a shared actor (%s, %s): %zu stages (%s episodes), seed %llu, output %s\n",
               o.resume ? "resuming" : "training", trainer::to_string(c.train.algorithm),
               world::to_string(c.stages[0].params.observation).c_str(), c.stages.size(), plan.c_str(),
               static_cast<unsigned long long>(c.train.seed), o.out_dir.c_str());
  const trainer::SharedTrainResult r = trainer::train_shared(c, o);
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  if (r.stopped) {
    std::fprintf(stderr, "checkpoint: %s/checkpoint.bin (episode %d; training time so far %.1f s)\n", o.out_dir.c_str(),
                 r.episodes, r.wall_s);
    return 0;
  }
  std::string stages;
  for (std::size_t k = 0; k < r.stage_wall_s.size(); ++k) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s%.1f", k ? ", " : "", r.stage_wall_s[k]);
    stages += buf;
  }
  std::fprintf(stderr,
               "done: %d episodes, %lld learning rounds, training time %.1f s = %.1f min (stages: %s s), peak RSS %.0f MiB; "
               "actor: %s\n",
               r.episodes, r.learning_rounds, r.wall_s, r.wall_s / 60.0, stages.c_str(), ru.ru_maxrss / 1024.0,
               policy::shared_model_path(o.out_dir).c_str());
  return 0;
}

int cmd_train(const TrainArgs& a) {
  if (!a.resume.empty() && a.config.empty()) throw std::runtime_error("--resume: give the run's --config too");
  if (trainer::is_staged_config(a.config)) return cmd_train_shared(a);
  if (!a.resume.empty() || a.stop_after > 0) {
    throw std::runtime_error("--resume and --stop-after are for staged configs (stages:); " + a.config + " has none");
  }
  trainer::TrainConfig c = trainer::load_train_config(a.config);
  // Overrides are appended to the config text stored in the model files, so a model
  // says exactly how it was trained.
  std::string overrides;
  if (a.seed >= 0) {
    c.seed = static_cast<std::uint64_t>(a.seed);
    overrides += " seed=" + std::to_string(a.seed);
  }
  if (a.episodes > 0) {
    c.episodes = a.episodes;
    overrides += " episodes=" + std::to_string(a.episodes);
  }
  if (a.threads > 0) c.threads = a.threads;  // does not change the result
  if (!overrides.empty()) c.config_text += "\n# swarm-trainer train command-line overrides:" + overrides + "\n";
  trainer::TrainOptions o;
  o.out_dir = a.out.empty() ? "runs/" + std::filesystem::path(a.config).stem().string() : a.out;
  o.git_commit = SWARM_GIT_COMMIT;
  o.progress_tty = ::isatty(STDERR_FILENO) != 0;
  std::fprintf(stderr, "training %s on %s: %d episodes, seed %llu, output %s\n", trainer::to_string(c.algorithm),
               world::to_string(c.params.mission), c.episodes, static_cast<unsigned long long>(c.seed),
               o.out_dir.c_str());
  // What the curve is to be read against, and why it does not rise at first (issue 23).
  const trainer::TrainBaselines b = trainer::train_baselines(c, kBaselineEpisodes);
  std::fprintf(stderr,
               "baselines on episodes 0-%d of seed %llu%s: random R %.2f, no-op R %.2f (swarm-trainer eval "
               "--policy random|noop)\n",
               b.episodes - 1, static_cast<unsigned long long>(c.seed), c.shield.enabled ? ", with the shield" : "",
               b.random_R, b.noop_R);
  if (b.first_learning_episode <= c.episodes) {
    std::fprintf(stderr,
                 "learning starts after the warm-up of %d transitions: at env step %lld, in episode %d of %d "
                 "(until then the actors fly untrained, with exploration noise)\n",
                 c.warmup, b.first_learning_step, b.first_learning_episode, c.episodes);
  } else {
    std::fprintf(stderr,
                 "learning never starts: the warm-up of %d transitions (first learning round at env step %lld, "
                 "episode %d) is longer than the %d episodes; lower train.warmup or give more --episodes\n",
                 c.warmup, b.first_learning_step, b.first_learning_episode, c.episodes);
  }
  const trainer::TrainResult r = trainer::train(c, o);
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  std::fprintf(stderr, "done: %d episodes, %lld env steps, %lld learning rounds, %.1f s (%.1f s learning), peak RSS %.0f MiB\n",
               r.episodes, r.env_steps, r.learning_rounds, r.wall_s, r.learn_s, ru.ru_maxrss / 1024.0);
  if (c.shield.enabled) {
    std::fprintf(stderr, "trained with the shield (train.shield): it changed %llu actions, %.2f per episode\n",
                 static_cast<unsigned long long>(r.shield_interventions),
                 static_cast<double>(r.shield_interventions) / std::max(1, r.episodes));
  }
  return 0;
}

struct EvalArgs {
  std::string models;
  std::string mission;
  int episodes = 100;
  long long seed = 1;
  std::string policy = "actor";
  std::string json;
  std::string dump;
  std::string target = "own";  // roundup: own | flee
  std::string target_models;   // roundup: the targets' actors from another run
  std::string shield;  // "", on, off
  std::string lose;    // reconnaissance: UAV@STEP
  double spawn_separation = -1.0;  // m; < 0: the mission's world.spawn_separation
};

// Roundup: --target flee or --target-models DIR replace the targets' policy.
void apply_target(const EvalArgs& a, const world::MissionParams& params, trainer::JointPolicy& pol) {
  if (a.target == "own" && a.target_models.empty()) return;
  if (params.mission != world::Mission::kRoundup)
    throw std::runtime_error("eval: --target and --target-models are for roundup (this mission has no target)");
  if (a.target == "flee") {
    pol.set_target_flee();
    return;
  }
  std::vector<policy::Actor> targets;
  if (params.group_size > 0) {
    // In groups: the target actor of a group_size-pursuer world flies every target.
    const std::string path = policy::model_path(a.target_models, params.group_size);
    if (!std::filesystem::exists(path)) throw std::runtime_error(path + ": no such target model (--target-models)");
    targets.push_back(policy::load_actor(path));
    if (targets.back().meta.obs_dim != world::group_obs_dim(params, params.num_uavs))
      throw std::runtime_error(path + ": obs_dim " + std::to_string(targets.back().meta.obs_dim) +
                               " but a target of this mission's groups sees " +
                               std::to_string(world::group_obs_dim(params, params.num_uavs)));
    pol.set_target_models(targets);
    return;
  }
  for (int i = params.num_uavs; i < world::num_agents(params); ++i) {
    const std::string path = policy::model_path(a.target_models, i);
    if (!std::filesystem::exists(path)) throw std::runtime_error(path + ": no such target model (--target-models)");
    targets.push_back(policy::load_actor(path));
    if (targets.back().meta.obs_dim != world::obs_dim(params, i))
      throw std::runtime_error(path + ": obs_dim " + std::to_string(targets.back().meta.obs_dim) +
                               " but the mission gives " + std::to_string(world::obs_dim(params, i)) +
                               " for target agent " + std::to_string(i));
  }
  pol.set_target_models(targets);
}

// --dump DIR: DIR/trajectories.csv with its header (empty without --dump). close_dump()
// reports a failed write (a full disk) instead of leaving the file cut short unsaid.
struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using DumpFile = std::unique_ptr<std::FILE, FileCloser>;

std::string dump_path(const std::string& dir) { return (std::filesystem::path(dir) / "trajectories.csv").string(); }

DumpFile open_dump(const std::string& dir) {
  if (dir.empty()) return nullptr;
  std::filesystem::create_directories(dir);
  DumpFile f(std::fopen(dump_path(dir).c_str(), "w"));
  if (!f) throw std::runtime_error(dump_path(dir) + ": cannot open for writing");
  trainer::write_dump_header(f.get());
  return f;
}

void close_dump(DumpFile f, const std::string& dir) {
  if (!f) return;
  std::FILE* raw = f.release();
  const bool failed = std::ferror(raw) != 0;
  if (std::fclose(raw) != 0 || failed) throw std::runtime_error(dump_path(dir) + ": writing failed");
}

int cmd_eval(const EvalArgs& a) {
  const trainer::PolicyKind kind = trainer::policy_kind_from_string(a.policy);
  std::vector<policy::Actor> actors;
  world::MissionParams params;
  bool have_params = false;
  world::MissionFile mission;
  if (!a.mission.empty()) {
    mission = world::load_mission_file(a.mission);
    params = mission.params;
    have_params = true;
  }
  const bool shared = !a.models.empty() && std::filesystem::exists(policy::shared_model_path(a.models));
  if (shared) {
    // One actor for every UAV (issue 19): flown at the mission's N when its observation fits.
    const std::string path = policy::shared_model_path(a.models);
    if (std::filesystem::exists(policy::model_path(a.models, 0))) {
      throw std::runtime_error(a.models + ": holds both shared.actor and agent0.actor; keep one kind of model per folder");
    }
    const policy::Actor actor = policy::load_actor(path);
    if (!policy::is_shared(actor.meta)) throw std::runtime_error(path + ": role " + actor.meta.role + ", not shared");
    const world::MissionFile trained = trainer::mission_from_meta(actor.meta, path);
    if (!have_params) {
      mission = trained;
      params = mission.params;
      have_params = true;
    }
    if (params.mission != world::Mission::kNavigate || params.group_size > 0) {
      throw std::runtime_error(path + ": a shared actor flies navigate missions without groups");
    }
    if (params.observation != trained.params.observation) {
      throw std::runtime_error(path + ": trained on the observation " + world::to_string(trained.params.observation) +
                               ", but " + (a.mission.empty() ? std::string("the mission") : a.mission) + " gives " +
                               world::to_string(params.observation));
    }
    actors.assign(static_cast<std::size_t>(params.num_uavs), actor);
  } else if (!a.models.empty()) {
    // agent0.actor, agent1.actor, ... until the first missing one.
    for (int i = 0; std::filesystem::exists(policy::model_path(a.models, i)); ++i)
      actors.push_back(policy::load_actor(policy::model_path(a.models, i)));
    if (actors.empty()) throw std::runtime_error(a.models + ": no agent0.actor in this directory");
    if (!have_params) {
      mission = trainer::mission_from_meta(actors[0].meta, policy::model_path(a.models, 0));
      params = mission.params;
      have_params = true;
    }
  }
  if (!have_params) throw std::runtime_error("eval: give --models DIR or --mission FILE");
  if (a.spawn_separation >= 0.0) {
    params.spawn_separation = a.spawn_separation;
    try {
      world::validate(params);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(std::string("eval: --spawn-separation: world.") + e.what());
    }
  }
  const int n = world::num_agents(params);
  if (kind == trainer::PolicyKind::kActor && world::navigate_groups(params)) {
    // Navigate in groups: the actors of a group_size-UAV navigate world, UAV `slot` of each
    // group flying agent<slot>.actor on its group observation (world/groups.hpp).
    const int g = params.group_size;
    policy::require_agent_count(a.models, policy::model_files(a.models), g,
                                (a.mission.empty() ? std::string("the mission stored in the models") : a.mission) +
                                    " flies " + std::to_string(n) + " UAVs in groups of " + std::to_string(g) +
                                    "; each group");
    for (int i = 0; i < g; ++i) {
      if (actors[i].meta.obs_dim != world::group_obs_dim(params, 0))
        throw std::runtime_error(policy::model_path(a.models, i) + ": obs_dim " + std::to_string(actors[i].meta.obs_dim) +
                                 " but its group observation has " + std::to_string(world::group_obs_dim(params, 0)));
    }
  } else if (kind == trainer::PolicyKind::kActor && params.group_size > 0) {
    // In groups: the actors of a group_size-pursuer, one-target world (slot order, then the
    // target), each on its group observation (world/groups.hpp).
    const int g = params.group_size;
    if (static_cast<int>(actors.size()) != g + 1)
      throw std::runtime_error(a.models + ": " + std::to_string(actors.size()) + " actor files, a mission in groups of " +
                               std::to_string(g) + " needs those of " + std::to_string(g) + " pursuers and a target");
    for (int i = 0; i <= g; ++i) {
      const int dim = world::group_obs_dim(params, i < g ? 0 : params.num_uavs);
      if (actors[i].meta.obs_dim != dim)
        throw std::runtime_error(policy::model_path(a.models, i) + ": obs_dim " + std::to_string(actors[i].meta.obs_dim) +
                                 " but its group observation has " + std::to_string(dim));
    }
  } else if (kind == trainer::PolicyKind::kActor && shared) {
    // Checked above: every UAV flies the shared actor.
  } else if (kind == trainer::PolicyKind::kActor) {
    // Navigate flies one actor per UAV trained for the same N: models for another N are
    // refused, naming both counts (issue 11 part 3).
    if (params.mission == world::Mission::kNavigate) {
      policy::require_agent_count(a.models, policy::model_files(a.models), n,
                                  a.mission.empty() ? "the mission stored in the models" : a.mission);
    } else if (static_cast<int>(actors.size()) != n) {
      throw std::runtime_error(a.models + ": " + std::to_string(actors.size()) + " actor files for " +
                               std::to_string(n) + " agents");
    }
    for (int i = 0; i < n; ++i) {
      if (actors[i].meta.obs_dim != world::obs_dim(params, i))
        throw std::runtime_error(policy::model_path(a.models, i) + ": obs_dim " +
                                 std::to_string(actors[i].meta.obs_dim) + " but the mission gives " +
                                 std::to_string(world::obs_dim(params, i)));
    }
  }
  // The mission's `shield:` section (off when absent); --shield on|off overrides `enabled`.
  shield::Params shield_params = shield::parse_params(mission.shield, mission.path);
  if (!a.shield.empty()) shield_params.enabled = a.shield == "on";
  // What is flown, in the words swarm-groundstation prints for its mission file (issue 23):
  // a model stores its world only, so without --mission the shield is off and every
  // collision counts, which is not what the ground station flies.
  const std::string settings = shield::describe(shield_params, mission.success);
  if (!a.mission.empty()) {
    std::fprintf(stderr, "swarm-trainer eval: settings from %s: %s\n", a.mission.c_str(),
                 settings.c_str());
  } else if (kind == trainer::PolicyKind::kActor || !a.models.empty()) {
    std::fprintf(stderr,
                 "swarm-trainer eval: settings from the world stored in %s (a model keeps no "
                 "shield: or success: "
                 "section): %s; the ground station flies its mission file's: give --mission FILE "
                 "to fly the same\n",
                 a.models.c_str(), settings.c_str());
  }
  trainer::JointPolicy pol = kind == trainer::PolicyKind::kActor ? trainer::JointPolicy(actors)
                                                                  : trainer::JointPolicy(kind);
  apply_target(a, params, pol);
  if (const std::optional<plan::ReconSpec> recon = plan::recon_of(mission)) {
    // Reconnaissance: the planned points are the landmarks; coverage figures (docs/missions.md).
    int lose_uav = -1, lose_step = 0;
    if (!a.lose.empty()) {
      char tail = 0;
      if (std::sscanf(a.lose.c_str(), "%d@%d%c", &lose_uav, &lose_step, &tail) != 2 || lose_uav < 0 ||
          lose_uav >= params.num_uavs || params.num_uavs < 2 || lose_step < 0 ||
          lose_step >= params.episode_length)
        throw std::runtime_error("eval: --lose " + a.lose + ": give UAV@STEP, a UAV of the " +
                                 std::to_string(params.num_uavs) + " and a step below " +
                                 std::to_string(params.episode_length));
    }
    DumpFile dump = open_dump(a.dump);
    const trainer::ReconEvalSummary s = trainer::evaluate_recon(
        params, *recon, pol, static_cast<std::uint64_t>(a.seed), a.episodes, shield_params, mission.success,
        lose_uav, lose_step, dump.get());
    close_dump(std::move(dump), a.dump);
    std::fputs(trainer::recon_table(s).c_str(), stdout);
    if (!a.json.empty()) {
      std::ofstream out(a.json);
      if (!out) throw std::runtime_error(a.json + ": cannot open for writing");
      out << trainer::recon_json(s);
    }
    return 0;
  }
  if (!a.lose.empty()) throw std::runtime_error("eval: --lose is for reconnaissance missions");
  DumpFile dump = open_dump(a.dump);
  trainer::EvalSummary s =
      trainer::evaluate(params, pol, static_cast<std::uint64_t>(a.seed), a.episodes, dump.get(), shield_params,
                        mission.success);
  s.target_models = a.target_models;
  s.rule_of_mission_file = !a.mission.empty();
  close_dump(std::move(dump), a.dump);
  std::fputs(trainer::summary_table(s).c_str(), stdout);
  if (!a.json.empty()) {
    std::ofstream out(a.json);
    if (!out) throw std::runtime_error(a.json + ": cannot open for writing");
    out << trainer::summary_json(s);
  }
  return 0;
}

// `reexample DIR...`: each folder's agent<i>.actor files rewritten with new examples
// (reexample.hpp); the folder's files are all chosen before any is written.
int cmd_reexample(const std::vector<std::string>& dirs, int episodes, std::uint64_t seed) {
  for (const std::string& dir : dirs) {
    const std::vector<std::string> files = policy::model_files(dir);
    std::vector<policy::Actor> actors;
    std::vector<std::string> old_sums;
    for (const std::string& f : files) {
      const std::vector<std::uint8_t> bytes = policy::read_model_file(f);
      actors.push_back(policy::decode_actor(bytes, f));
      old_sums.push_back(policy::actor_checksum(bytes));
    }
    const std::vector<policy::Actor> fresh = trainer::reexample(actors, dir, seed, episodes);
    for (std::size_t i = 0; i < fresh.size(); ++i) {
      policy::save_actor(files[i], fresh[i]);
      const trainer::Saturation was = trainer::example_saturation(actors[i].meta);
      const trainer::Saturation now = trainer::example_saturation(fresh[i].meta);
      std::printf("%s: %zu examples, format version %u (was %zu, version %u); outputs unsaturated (|y| < 0.9) %zu "
                  "of %zu (was %zu of %zu); checksum %s -> %s\n",
                  files[i].c_str(), fresh[i].meta.num_examples(), fresh[i].meta.format_version,
                  actors[i].meta.num_examples(), actors[i].meta.format_version, now.unsaturated, now.outputs,
                  was.unsaturated, was.outputs, old_sums[i].c_str(),
                  policy::actor_checksum(policy::read_model_file(files[i])).c_str());
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"swarm-trainer: MADDPG / improved MADDPG / DDPG for the swarm missions"};
  app.require_subcommand(1);

  TrainArgs ta;
  CLI::App* train = app.add_subcommand("train", "train actors from a config/train/*.yaml file");
  train->add_option("--config", ta.config, "training config YAML")->required()->check(CLI::ExistingFile);
  train->add_option("--seed", ta.seed, "seed (overrides train.seed)")->check(CLI::Range(0LL, 2147483647LL));
  train->add_option("--episodes", ta.episodes, "episodes (overrides train.episodes)")->check(CLI::Range(1, 100000000));
  train->add_option("--out", ta.out, "output directory (default runs/<config name>)");
  train->add_option("--threads", ta.threads, "learner threads (overrides train.threads)")->check(CLI::Range(1, 64));
  train->add_option("--resume", ta.resume,
                    "staged config: continue the run in DIR from its checkpoint.bin (the same result as an "
                    "uninterrupted run)")
      ->check(CLI::ExistingDirectory);
  train->add_option("--stop-after", ta.stop_after,
                    "staged config: write a checkpoint and stop after this many episodes in all (SIGINT and "
                    "SIGTERM stop the same way)")
      ->check(CLI::Range(1, 100000000));

  EvalArgs ea;
  CLI::App* eval = app.add_subcommand("eval", "evaluate deterministic actors (or a reference policy)");
  eval->add_option("--models", ea.models, "directory with agent<i>.actor files, or one shared.actor that every UAV flies");
  eval->add_option("--mission", ea.mission, "mission file (default: the one stored in the models)");
  eval->add_option("--episodes", ea.episodes, "episodes")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000000));
  eval->add_option("--seed", ea.seed, "seed: episode e resets with Rng((seed << 32) + e)")
      ->capture_default_str()
      ->check(CLI::Range(0LL, 4294967295LL));
  eval->add_option("--policy", ea.policy, "actor | random | noop | oracle")
      ->capture_default_str()
      ->check(CLI::IsMember({"actor", "random", "noop", "oracle"}));
  eval->add_option("--json", ea.json, "write the summary as JSON to this file");
  auto* target_opt = eval->add_option("--target", ea.target,
                                      "roundup: who flies the target: own (the models' target) | flee (scripted)")
                          ->capture_default_str()
                          ->check(CLI::IsMember({"own", "flee"}));
  eval->add_option("--target-models", ea.target_models,
                   "roundup: fly the target with DIR's target actor (cross-play with another run)")
      ->check(CLI::ExistingDirectory)
      ->excludes(target_opt);
  eval->add_option("--dump", ea.dump, "write DIR/trajectories.csv (episode,step,uav,x,y,vx,vy,ax,ay)");
  eval->add_option("--shield", ea.shield, "on | off: the collision shield (overrides the mission's shield.enabled)")
      ->check(CLI::IsMember({"on", "off"}));
  eval->add_option("--spawn-separation", ea.spawn_separation,
                   "m between the agents at reset (overrides the mission's world.spawn_separation; 0: MPE spawns)")
      ->check(CLI::Range(0.0, 100.0));
  eval->add_option("--lose", ea.lose,
                   "reconnaissance: UAV@STEP flies the failsafe from STEP on, the others a re-plan");

  swarm::trainer::BenchOptions bo;
  CLI::App* bench = app.add_subcommand("bench", "speed: env steps/s, learning-round time, projected run time");
  bench->add_option("--threads", bo.threads, "learner threads")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  bench->add_option("--rounds", bo.rounds, "learning rounds timed per size")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));

  std::vector<std::string> rx_dirs;
  int rx_episodes = 20;
  std::uint64_t rx_seed = 1;
  CLI::App* rx = app.add_subcommand(
      "reexample",
      "rewrite the examples of model files (docs/model-format.md): chosen again from the observations of "
      "episodes of the world stored in them, flown by them; weights and the other fields unchanged (a "
      "version-1 file becomes version 2 with the same world)");
  rx->add_option("DIR", rx_dirs, "model folders, each with agent0.actor, agent1.actor, ...")
      ->required()
      ->check(CLI::ExistingDirectory);
  rx->add_option("--episodes", rx_episodes, "episodes observed per folder")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  rx->add_option("--seed", rx_seed, "episode seed (episode e resets with Rng((seed << 32) + e)) and example seed")
      ->capture_default_str()
      ->check(CLI::Range(0ULL, 4294967295ULL));

  SWARM_CLI_PARSE(app, argc, argv);
  try {
    if (*rx) return cmd_reexample(rx_dirs, rx_episodes, rx_seed);
    if (*train) return cmd_train(ta);
    if (*eval) return cmd_eval(ea);
    if (*bench) return swarm::trainer::run_bench(bo);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swarm-trainer: %s\n", e.what());
    return 1;
  }
  return 0;
}
