#include "swarm/trainer/rollout.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "swarm/trainer/oracle.hpp"
#include "swarm/world/config.hpp"

namespace swarm::trainer {

const char* to_string(PolicyKind k) {
  switch (k) {
    case PolicyKind::kActor: return "actor";
    case PolicyKind::kRandom: return "random";
    case PolicyKind::kNoop: return "noop";
    case PolicyKind::kOracle: return "oracle";
  }
  return "?";
}

PolicyKind policy_kind_from_string(const std::string& s) {
  if (s == "actor") return PolicyKind::kActor;
  if (s == "random") return PolicyKind::kRandom;
  if (s == "noop") return PolicyKind::kNoop;
  if (s == "oracle") return PolicyKind::kOracle;
  throw std::invalid_argument("unknown policy '" + s + "' (actor, random, noop, oracle)");
}

world::Vec2 actor_action(const world::MissionParams& p, int agent, const world::AgentsView& view,
                         policy::ActorRunner& runner, float* obs_scratch) {
  float a[world::kActDim];
  world::observe(p, agent, view, obs_scratch);
  runner.run(obs_scratch, a);
  return {static_cast<double>(a[0]), static_cast<double>(a[1])};
}

world::Vec2 group_action(const world::MissionParams& p, const world::Groups& g, int agent, const world::AgentsView& view,
                         policy::ActorRunner& runner, float* obs_scratch) {
  float a[world::kActDim];
  if (agent < p.num_uavs) {
    world::observe_group(p, g, agent, view, obs_scratch);
  } else {
    world::observe_target_group(p, g, agent, view, obs_scratch);
  }
  runner.run(obs_scratch, a);
  return {static_cast<double>(a[0]), static_cast<double>(a[1])};
}

JointPolicy::JointPolicy(PolicyKind kind) : kind_(kind) {
  if (kind == PolicyKind::kActor) throw std::invalid_argument("JointPolicy: actor policy needs actors");
}

JointPolicy::JointPolicy(const std::vector<policy::Actor>& actors) : kind_(PolicyKind::kActor) {
  std::size_t widest = 0;
  for (const auto& a : actors) {
    runners_.emplace_back(a);
    widest = std::max(widest, static_cast<std::size_t>(a.meta.obs_dim));
  }
  obs_.resize(widest);
}

void JointPolicy::set_target_flee() {
  target_ = Target::kFlee;
  target_runners_.clear();
}

void JointPolicy::set_target_models(const std::vector<policy::Actor>& targets) {
  if (targets.empty()) throw std::invalid_argument("JointPolicy: no target actors");
  target_ = Target::kModels;
  target_runners_.clear();
  std::size_t widest = obs_.size();
  for (const auto& a : targets) {
    target_runners_.emplace_back(a);
    widest = std::max(widest, static_cast<std::size_t>(a.meta.obs_dim));
  }
  obs_.resize(widest);
}

void JointPolicy::override_targets(const world::MissionParams& p, const world::State& s, world::Vec2* u,
                                   const world::Groups* groups) {
  const int n = world::num_agents(p);
  const int first = p.mission == world::Mission::kRoundup ? p.num_uavs : n;
  if (target_ == Target::kFlee) {
    scripted_.resize(static_cast<std::size_t>(n));
    oracle_actions(p, s, scripted_.data());
    for (int i = first; i < n; ++i) u[i] = scripted_[i];
    return;
  }
  const world::AgentsView view{s.p.data(), s.v.data(), s.fixed.data()};
  if (groups != nullptr) {
    for (int i = first; i < n; ++i) u[i] = group_action(p, *groups, i, view, target_runners_.at(0), obs_.data());
    return;
  }
  if (static_cast<int>(target_runners_.size()) != n - first)
    throw std::invalid_argument("JointPolicy: " + std::to_string(target_runners_.size()) +
                                " target actors for " + std::to_string(n - first) + " targets");
  for (int i = first; i < n; ++i) u[i] = actor_action(p, i, view, target_runners_[i - first], obs_.data());
}

void JointPolicy::act(const world::MissionParams& p, const world::State& s, world::Rng& rng, world::Vec2* u,
                      const world::Groups* groups) {
  if (p.group_size > 0 && groups == nullptr) throw std::invalid_argument("JointPolicy: a mission in groups needs its groups");
  if (p.group_size == 0) groups = nullptr;
  act_own(p, s, rng, u, groups);
  if (target_ != Target::kOwn) override_targets(p, s, u, groups);
}

void JointPolicy::act_own(const world::MissionParams& p, const world::State& s, world::Rng& rng, world::Vec2* u,
                          const world::Groups* groups) {
  const int n = world::num_agents(p);
  switch (kind_) {
    case PolicyKind::kActor: {
      if (groups != nullptr) {
        const int g = p.group_size;
        if (world::navigate_groups(p) && static_cast<int>(runners_.size()) != g)
          throw std::invalid_argument("JointPolicy: " + std::to_string(runners_.size()) + " actors, a mission in groups of " +
                                      std::to_string(g) + " flies those of " + std::to_string(g) + " UAVs");
        if (!world::navigate_groups(p) && static_cast<int>(runners_.size()) != g + 1)
          throw std::invalid_argument("JointPolicy: " + std::to_string(runners_.size()) + " actors, a mission in groups of " +
                                      std::to_string(g) + " flies those of " + std::to_string(g) + " pursuers and a target");
        const world::AgentsView view{s.p.data(), s.v.data(), s.fixed.data()};
        for (int i = 0; i < n; ++i) {
          const int actor = i < p.num_uavs ? groups->slot_of[static_cast<std::size_t>(i)] : g;
          u[i] = group_action(p, *groups, i, view, runners_[static_cast<std::size_t>(actor)], obs_.data());
        }
        break;
      }
      if (static_cast<int>(runners_.size()) != n)
        throw std::invalid_argument("JointPolicy: " + std::to_string(runners_.size()) + " actors for " +
                                    std::to_string(n) + " agents");
      const world::AgentsView view{s.p.data(), s.v.data(), s.fixed.data()};
      for (int i = 0; i < n; ++i) u[i] = actor_action(p, i, view, runners_[i], obs_.data());
      break;
    }
    case PolicyKind::kRandom:
      for (int i = 0; i < n; ++i) {
        u[i].x = rng.uniform(-1.0, 1.0);
        u[i].y = rng.uniform(-1.0, 1.0);
      }
      break;
    case PolicyKind::kNoop:
      for (int i = 0; i < n; ++i) u[i] = {0.0, 0.0};
      break;
    case PolicyKind::kOracle:
      oracle_actions(p, s, u);
      break;
  }
}

namespace {

// The pairs that overlap in the reset state, followed until they first separate: under the
// speed cap a deep spawn overlap can take a few steps to clear whatever anyone does.
class SpawnContacts {
 public:
  SpawnContacts(const world::MissionParams& p, const world::State& s) {
    const double uav_dmin = 2.0 * p.uav.size;
    for (int a = 0; a < p.num_uavs; ++a) {
      for (int b = a + 1; b < p.num_uavs; ++b) {
        if (world::norm(s.p[a] - s.p[b]) < uav_dmin) pairs_.push_back({a, b, false});
      }
      if (p.mission != world::Mission::kRoundup) continue;
      for (int k = 0; k < p.num_obstacles; ++k) {
        if (world::norm(s.p[a] - s.fixed[k]) < p.uav.size + p.obstacle_size) pairs_.push_back({a, k, true});
      }
    }
  }
  // After each step: counts the pairs still in their first contact.
  void count(const world::MissionParams& p, const world::State& s, int& uav_steps, int& obstacle_steps) {
    for (Pair& q : pairs_) {
      if (q.a < 0) continue;
      const bool overlap = q.fixed ? world::norm(s.p[q.a] - s.fixed[q.b]) < p.uav.size + p.obstacle_size
                                   : world::norm(s.p[q.a] - s.p[q.b]) < 2.0 * p.uav.size;
      if (!overlap) {
        q.a = -1;  // separated: any later contact is a new one
        continue;
      }
      ++(q.fixed ? obstacle_steps : uav_steps);
    }
  }

 private:
  struct Pair {
    int a, b;
    bool fixed;
  };
  std::vector<Pair> pairs_;
};

}  // namespace

EpisodeStats rollout_episode(const world::MissionParams& p, JointPolicy& policy, std::uint64_t seed,
                             std::uint64_t episode, const StepSink& sink, shield::TeamShield* shield,
                             const std::vector<world::Vec2>* places) {
  const int n = world::num_agents(p);
  world::Rng rng(world::episode_seed(seed, episode));
  world::State s = world::reset(p, rng);
  if (places != nullptr) {
    if (places->size() != s.fixed.size())
      throw std::invalid_argument("rollout: " + std::to_string(places->size()) + " places for " +
                                  std::to_string(s.fixed.size()) + " landmarks");
    s.fixed = *places;
  }
  std::vector<world::Vec2> u(static_cast<std::size_t>(n));
  std::vector<double> r(static_cast<std::size_t>(n));
  EpisodeStats out;
  out.start(n);
  if (sink) sink(0, s, nullptr);
  const world::StepMetrics spawn = world::metrics(p, s);
  out.spawn_overlaps = spawn.uav_collisions;
  out.spawn_obstacle_overlaps = spawn.obstacle_contacts;
  SpawnContacts spawn_contacts(p, s);
  out.floor = world::spawn_floor(p, s);
  if (shield != nullptr) shield->reset();
  world::Groups groups;
  if (p.group_size > 0) groups = world::assign_groups(p, s);
  const world::Groups* gp = p.group_size > 0 ? &groups : nullptr;
  for (int t = 1; t <= p.episode_length; ++t) {
    policy.act(p, s, rng, u.data(), gp);
    if (shield != nullptr) out.shield_interventions += shield->apply(s, u.data());
    world::step(p, s, u.data());
    if (sink) sink(t, s, u.data());
    world::rewards(p, s, r.data());
    out.add(t, world::metrics(p, s), r.data());
    spawn_contacts.count(p, s, out.spawn_contact_steps, out.spawn_obstacle_contact_steps);
    if (world::all_targets_struck(p, s)) break;  // strike: the episode ends with its last target
    if (gp != nullptr && world::reassign_struck(p, s, groups)) ++out.reassignments;  // a step boundary
  }
  return out;
}

Stat stat_of(const std::vector<double>& xs) {
  Stat st;
  if (xs.empty()) return st;
  double sum = 0.0;
  for (double x : xs) sum += x;
  st.mean = sum / static_cast<double>(xs.size());
  if (xs.size() > 1) {
    double ss = 0.0;
    for (double x : xs) ss += (x - st.mean) * (x - st.mean);
    const double sd = std::sqrt(ss / static_cast<double>(xs.size() - 1));
    st.ci95 = 1.96 * sd / std::sqrt(static_cast<double>(xs.size()));
  }
  return st;
}

void write_dump_header(std::FILE* f) { std::fputs(world::kTrajectoryCsvHeader, f); }

bool safe_success(const world::MissionParams& p, const EpisodeStats& st, const world::SuccessRule& rule) {
  return world::mission_success(p, st, st.floor, rule);  // the ground station's rule (world/episode.hpp)
}

EvalSummary evaluate(const world::MissionParams& p, JointPolicy& policy, std::uint64_t seed, int n,
                     std::FILE* dump_csv, const shield::Params& shield_params,
                     const world::SuccessRule& success) {
  EvalSummary sum;
  sum.mission = world::to_string(p.mission);
  sum.policy = to_string(policy.kind());
  sum.target = policy.target() == JointPolicy::Target::kOwn    ? "own"
               : policy.target() == JointPolicy::Target::kFlee ? "flee"
                                                               : "models";
  sum.seed = seed;
  sum.episodes = n;
  sum.episode_length = p.episode_length;
  sum.shield = shield_params;
  sum.success = success;
  std::unique_ptr<shield::TeamShield> shield;
  if (shield_params.enabled) shield = std::make_unique<shield::TeamShield>(p, shield_params);
  std::vector<double> R, d, col, obs, lm, cap, first, spawn, spawn_obs, avoid, avoid_obs, interventions;
  std::vector<double> spawn_steps, spawn_obs_steps, beyond, beyond_obs;
  std::vector<double> floor_steps, floor_obs_steps, beyond_floor, beyond_floor_obs;
  int successes = 0;
  int safe_successes = 0;
  std::vector<double> struck, last_strike, reassign;
  for (int e = 0; e < n; ++e) {
    StepSink sink;
    if (dump_csv != nullptr) {
      sink = [&](int step, const world::State& s, const world::Vec2* u) {
        for (std::size_t i = 0; i < s.p.size(); ++i) {
          const world::Vec2 a = u != nullptr ? u[i] : world::Vec2{};
          std::fputs(world::trajectory_row(e, step, static_cast<int>(i), s.p[i], s.v[i], a).c_str(), dump_csv);
        }
      };
    }
    const EpisodeStats st = rollout_episode(p, policy, seed, static_cast<std::uint64_t>(e), sink, shield.get());
    R.push_back(st.R);
    d.push_back(st.d_per_step());
    col.push_back(st.collisions);
    obs.push_back(st.obstacle_contacts);
    lm.push_back(st.landmarks_occupied);
    cap.push_back(st.captures);
    if (st.first_capture_step >= 0) first.push_back(st.first_capture_step);
    successes += world::episode_success(p, st) ? 1 : 0;
    safe_successes += safe_success(p, st, success) ? 1 : 0;
    spawn.push_back(st.spawn_overlaps);
    spawn_obs.push_back(st.spawn_obstacle_overlaps);
    avoid.push_back(st.collisions - st.spawn_overlaps);
    avoid_obs.push_back(st.obstacle_contacts - st.spawn_obstacle_overlaps);
    interventions.push_back(st.shield_interventions);
    spawn_steps.push_back(st.spawn_contact_steps);
    spawn_obs_steps.push_back(st.spawn_obstacle_contact_steps);
    beyond.push_back(st.collisions - st.spawn_contact_steps);
    beyond_obs.push_back(st.obstacle_contacts - st.spawn_obstacle_contact_steps);
    floor_steps.push_back(st.floor.uav_steps);
    floor_obs_steps.push_back(st.floor.obstacle_steps);
    beyond_floor.push_back(st.collisions - st.floor.uav_steps);
    beyond_floor_obs.push_back(st.obstacle_contacts - st.floor.obstacle_steps);
    struck.push_back(st.targets_struck);
    reassign.push_back(st.reassignments);
    if (world::all_struck(p, st)) last_strike.push_back(st.last_strike_step);
  }
  sum.targets_struck = stat_of(struck);
  sum.last_strike_step = stat_of(last_strike);
  sum.reassignments = stat_of(reassign);
  sum.episodes_all_struck = static_cast<int>(last_strike.size());
  sum.all_struck_rate = n > 0 ? static_cast<double>(last_strike.size()) / n : 0.0;
  sum.spawn_floor_steps = stat_of(floor_steps);
  sum.spawn_obstacle_floor_steps = stat_of(floor_obs_steps);
  sum.collisions_beyond_floor = stat_of(beyond_floor);
  sum.obstacle_contacts_beyond_floor = stat_of(beyond_floor_obs);
  sum.spawn_overlaps = stat_of(spawn);
  sum.spawn_obstacle_overlaps = stat_of(spawn_obs);
  sum.avoidable_collisions = stat_of(avoid);
  sum.avoidable_obstacle_contacts = stat_of(avoid_obs);
  sum.shield_interventions = stat_of(interventions);
  sum.spawn_contact_steps = stat_of(spawn_steps);
  sum.spawn_obstacle_contact_steps = stat_of(spawn_obs_steps);
  sum.collisions_beyond_spawn_contact = stat_of(beyond);
  sum.obstacle_contacts_beyond_spawn_contact = stat_of(beyond_obs);
  sum.safe_success_rate = n > 0 ? static_cast<double>(safe_successes) / n : 0.0;
  sum.R = stat_of(R);
  sum.d_per_step = stat_of(d);
  sum.collisions = stat_of(col);
  sum.obstacle_contacts = stat_of(obs);
  sum.landmarks_occupied = stat_of(lm);
  sum.captures = stat_of(cap);
  sum.first_capture_step = stat_of(first);
  sum.episodes_with_capture = static_cast<int>(first.size());
  sum.success_rate = n > 0 ? static_cast<double>(successes) / n : 0.0;
  return sum;
}

std::string summary_json(const EvalSummary& s) {
  auto stat = [](const Stat& st) { return nlohmann::json{{"mean", st.mean}, {"ci95", st.ci95}}; };
  nlohmann::json j;
  j["mission"] = s.mission;
  j["policy"] = s.policy;
  if (s.mission == "roundup") {
    j["target"] = s.target;
    if (!s.target_models.empty()) j["target_models"] = s.target_models;
  }
  j["seed"] = s.seed;
  j["episodes"] = s.episodes;
  j["episode_length"] = s.episode_length;
  j["R"] = stat(s.R);
  j["D_per_step"] = stat(s.d_per_step);
  j["collisions"] = stat(s.collisions);
  j["spawn_overlaps"] = stat(s.spawn_overlaps);
  j["avoidable_collisions"] = stat(s.avoidable_collisions);
  j["obstacle_contacts"] = stat(s.obstacle_contacts);
  j["spawn_obstacle_overlaps"] = stat(s.spawn_obstacle_overlaps);
  j["avoidable_obstacle_contacts"] = stat(s.avoidable_obstacle_contacts);
  j["spawn_contact_steps"] = stat(s.spawn_contact_steps);
  j["spawn_obstacle_contact_steps"] = stat(s.spawn_obstacle_contact_steps);
  j["collisions_beyond_spawn_contact"] = stat(s.collisions_beyond_spawn_contact);
  j["obstacle_contacts_beyond_spawn_contact"] = stat(s.obstacle_contacts_beyond_spawn_contact);
  j["spawn_floor_steps"] = stat(s.spawn_floor_steps);
  j["spawn_obstacle_floor_steps"] = stat(s.spawn_obstacle_floor_steps);
  j["collisions_beyond_floor"] = stat(s.collisions_beyond_floor);
  j["obstacle_contacts_beyond_floor"] = stat(s.obstacle_contacts_beyond_floor);
  j["shield"] = {{"enabled", s.shield.enabled}, {"margin", s.shield.margin}, {"horizon", s.shield.horizon},
                 {"contacts", s.shield.contacts}, {"crowd", s.shield.crowd}};
  j["shield_interventions"] = stat(s.shield_interventions);
  j["landmarks_occupied"] = stat(s.landmarks_occupied);
  j["success_rate"] = s.success_rate;
  j["safe_success_rate"] = s.safe_success_rate;
  j["success_rule"] = {{"max_collisions", s.success.max_collisions},
                       {"max_obstacle_contacts", s.success.max_obstacle_contacts},
                       {"count", s.success.avoidable_only ? "avoidable" : "all"}};
  j["captures"] = stat(s.captures);
  j["first_capture_step"] = stat(s.first_capture_step);
  j["first_capture_step"]["episodes_with_capture"] = s.episodes_with_capture;
  // Roundup with strike: targets struck per episode, all_struck the rate of episodes with
  // every target struck, last_strike_step the step of the last strike in those episodes.
  j["targets_struck"] = stat(s.targets_struck);
  j["all_struck"] = s.all_struck_rate;
  j["last_strike_step"] = stat(s.last_strike_step);
  j["last_strike_step"]["episodes_all_struck"] = s.episodes_all_struck;
  j["reassignments"] = stat(s.reassignments);
  return j.dump(2) + "\n";
}

std::string summary_table(const EvalSummary& s) {
  std::ostringstream os;
  char line[160];
  std::snprintf(line, sizeof line, "%s, policy %s, %d episodes, seed %llu%s%s, shield %s\n", s.mission.c_str(),
                s.policy.c_str(), s.episodes, static_cast<unsigned long long>(s.seed),
                s.mission == "roundup" ? ", target " : "", s.mission == "roundup" ? s.target.c_str() : "",
                s.shield.enabled ? "on" : "off");
  os << line;
  auto row = [&](const char* name, const Stat& st) {
    std::snprintf(line, sizeof line, "  %-28s %12.4f +- %.4f\n", name, st.mean, st.ci95);
    os << line;
  };
  row("R (literature scale)", s.R);
  row("D per step (m)", s.d_per_step);
  row("UAV-UAV collisions / ep", s.collisions);
  row("  of which spawn overlaps", s.spawn_overlaps);
  row("  avoidable", s.avoidable_collisions);
  row("  beyond the spawn contact", s.collisions_beyond_spawn_contact);
  row("  beyond the spawn floor", s.collisions_beyond_floor);
  // Only the mission kind's figures: landmarks for navigate; obstacles and captures for roundup.
  const bool navigate = s.mission == "navigate";
  if (!navigate) {
    row("obstacle contacts / ep", s.obstacle_contacts);
    row("  of which spawn overlaps", s.spawn_obstacle_overlaps);
    row("  avoidable", s.avoidable_obstacle_contacts);
    row("  beyond the spawn contact", s.obstacle_contacts_beyond_spawn_contact);
    row("  beyond the spawn floor", s.obstacle_contacts_beyond_floor);
  }
  row("shield interventions / ep", s.shield_interventions);
  if (navigate) row("landmarks occupied (last)", s.landmarks_occupied);
  std::snprintf(line, sizeof line, "  %-28s %12.4f\n", "success rate (goal)", s.success_rate);
  os << line;
  // The ground station's rule (world::mission_success): a mission's outcome over DDS, when
  // the rule is the mission file's; the stored world's default rule is not that one.
  const char* whose =
      s.rule_of_mission_file ? "the ground station's rule" : "the stored world's rule";
  if (navigate) {
    std::snprintf(line, sizeof line, "  %-28s %12.4f  (%s: at most %d %scollisions)\n",
                  "success rate (goal + safe)", s.safe_success_rate, whose,
                  s.success.max_collisions, s.success.avoidable_only ? "avoidable " : "");
  } else {
    std::snprintf(
        line, sizeof line, "  %-28s %12.4f  (%s: at most %d %scollisions, %d obstacle contacts)\n",
        "success rate (goal + safe)", s.safe_success_rate, whose, s.success.max_collisions,
        s.success.avoidable_only ? "avoidable " : "", s.success.max_obstacle_contacts);
  }
  os << line;
  if (navigate) return os.str();
  row("captures / ep", s.captures);
  std::snprintf(line, sizeof line, "  %-28s %12.4f +- %.4f  (%d episodes with a capture)\n", "first capture step",
                s.first_capture_step.mean, s.first_capture_step.ci95, s.episodes_with_capture);
  os << line;
  row("targets struck / ep", s.targets_struck);
  std::snprintf(line, sizeof line, "  %-28s %12.4f  (%d of %d episodes)\n", "all targets struck", s.all_struck_rate,
                s.episodes_all_struck, s.episodes);
  os << line;
  row("  step of the last strike", s.last_strike_step);
  row("group reassignments / ep", s.reassignments);
  return os.str();
}

namespace {

// Version 1 model files store the mission file as read; the trainer then overrode the reward
// scheme (and margin) and the episode length from the training config (stored too). Applies those
// overrides as load_train_config did, so an old model is evaluated in the world it was
// trained in.
void apply_v1_overrides(const policy::ActorMeta& meta, const std::string& what,
                        world::MissionParams& p) {
  YAML::Node root;
  try {
    root = YAML::Load(meta.train_config);
  } catch (const YAML::Exception& e) {
    throw world::ConfigError(what + ": train_config: " + e.what());
  }
  if (!root.IsMap()) return;
  const YAML::Node train = root["train"];
  if (!train || !train.IsMap()) return;
  world::MapReader t(train, what + " (train_config)", "train");
  const std::string algorithm =
      t.get_choice("algorithm", "maddpg", {"maddpg", "improved", "ddpg"});
  p.reward = world::reward_scheme_from_string(t.get_choice(
      "reward", algorithm == "improved" ? "paper" : world::to_string(p.reward),
      {"standard", "paper", "alloc"}));
  p.reward_margin = t.get_double("reward_margin", p.reward_margin, 0.0, 1.0);
  p.reward_margin_ramp = t.get_bool("reward_margin_ramp", p.reward_margin_ramp);
  p.episode_length = t.get_int("episode_length", p.episode_length, 1, 100000);
  world::validate(p);
}

}  // namespace

world::MissionFile mission_from_meta(const policy::ActorMeta& meta, const std::string& what) {
  YAML::Node root;
  try {
    root = YAML::Load(meta.mission_config);
  } catch (const YAML::Exception& e) {
    throw world::ConfigError(what + ": mission_config: " + e.what());
  }
  world::MissionFile f = world::parse_mission(root, what + " (mission_config)");
  if (meta.format_version < 2) apply_v1_overrides(meta, what, f.params);
  return f;
}

world::MissionParams params_from_meta(const policy::ActorMeta& meta, const std::string& what) {
  return mission_from_meta(meta, what).params;
}

}  // namespace swarm::trainer
