#include "swarm/trainer/recon_eval.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>

#include "swarm/shield/floor.hpp"

namespace swarm::trainer {
namespace {

// One episode with UAV `lost` flying the failsafe from step `at` on and the others a
// re-plan made then (kept clear of it), the ground station's rule (groundstation/recon.hpp).
// Calls `sink` like rollout_episode; returns the metrics and the re-plan's fraction.
EpisodeStats episode_with_loss(const world::MissionParams& p, const plan::ReconSpec& spec,
                               const plan::Plan& first, JointPolicy& policy, std::uint64_t seed,
                               std::uint64_t episode, shield::TeamShield* shield, int lost, int at,
                               const StepSink& sink, double& replanned) {
  const int n = world::num_agents(p);
  world::Rng rng(world::episode_seed(seed, episode));
  world::State s = world::reset(p, rng);
  s.fixed = first.points;
  std::vector<world::Vec2> u(static_cast<std::size_t>(n));
  std::vector<double> r(static_cast<std::size_t>(n));
  EpisodeStats out;
  out.start(n);
  out.floor = world::spawn_floor(p, s);
  if (shield != nullptr) shield->reset();
  sink(0, s, nullptr);
  replanned = first.planned_fraction;
  // In groups (world/groups.hpp): assigned on the planned points, as rollout_episode does;
  // at the re-plan the groups keep their members and their landmarks are matched again.
  world::Groups groups;
  if (p.group_size > 0) groups = world::assign_groups(p, s);
  const world::Groups* gp = p.group_size > 0 ? &groups : nullptr;
  for (int t = 1; t <= p.episode_length; ++t) {
    if (t - 1 == at) {  // the step boundary after the loss
      const std::vector<world::Vec2> parked{s.p[static_cast<std::size_t>(lost)]};
      const plan::Plan re = plan::plan_for(spec, p.num_uavs - 1, parked);
      s.fixed = plan::replan_places(re.points, parked);
      replanned = re.planned_fraction;
      if (gp != nullptr) world::relandmark_groups(p, s, groups);
    }
    policy.act(p, s, rng, u.data(), gp);
    if (shield != nullptr) out.shield_interventions += shield->apply(s, u.data());
    if (t - 1 >= at) u[static_cast<std::size_t>(lost)] = {0.0, 0.0};
    world::step(p, s, u.data());
    sink(t, s, u.data());
    world::rewards(p, s, r.data());
    out.add(t, world::metrics(p, s), r.data());
  }
  return out;
}

}  // namespace

ReconEvalSummary evaluate_recon(const world::MissionParams& p, const plan::ReconSpec& spec,
                                JointPolicy& policy, std::uint64_t seed, int n,
                                const shield::Params& shield_params,
                                const world::SuccessRule& success, int lose_uav, int lose_step,
                                std::FILE* dump_csv) {
  ReconEvalSummary sum;
  sum.policy = to_string(policy.kind());
  sum.seed = seed;
  sum.episodes = n;
  sum.uavs = p.num_uavs;
  sum.group_size = p.group_size;
  sum.spawn_separation = p.spawn_separation;
  sum.episode_length = p.episode_length;
  sum.radius = spec.radius;
  sum.shield = shield_params;
  sum.plan = plan::plan_for(spec, p.num_uavs);
  const plan::AreaGrid grid(spec.area, spec.options.eval_grid);
  std::unique_ptr<shield::TeamShield> shield;
  if (shield_params.enabled) shield = std::make_unique<shield::TeamShield>(p, shield_params);
  std::vector<double> covered, ratio, col, beyond, interventions, replans, crowd, beyond_crowd;
  sum.lose_uav = lose_uav;
  sum.lose_step = lose_step;
  std::vector<unsigned char> live(static_cast<std::size_t>(p.num_uavs), 1);
  sum.course.assign(static_cast<std::size_t>(p.episode_length) + 1, 0.0);
  int goals = 0, safe = 0, free = 0, free_crowd = 0;
  for (int e = 0; e < n; ++e) {
    double last = 0.0;
    const StepSink sink = [&](int step, const world::State& s, const world::Vec2* u) {
      if (dump_csv != nullptr) {  // --dump: the rows of swarm-trainer eval's trajectories.csv
        for (std::size_t i = 0; i < s.p.size(); ++i) {
          const world::Vec2 a = u != nullptr ? u[i] : world::Vec2{};
          std::fputs(world::trajectory_row(e, step, static_cast<int>(i), s.p[i], s.v[i], a).c_str(), dump_csv);
        }
      }
      if (lose_uav >= 0) live[static_cast<std::size_t>(lose_uav)] = step > lose_step ? 0 : 1;
      last = grid.covered(s.p.data(), p.num_uavs, spec.radius, live.data());
      sum.course[static_cast<std::size_t>(step)] += last / n;
    };
    double planned = sum.plan.planned_fraction;
    const EpisodeStats st =
        lose_uav >= 0
            ? episode_with_loss(p, spec, sum.plan, policy, seed, static_cast<std::uint64_t>(e),
                                shield.get(), lose_uav, lose_step, sink, planned)
            : rollout_episode(p, policy, seed, static_cast<std::uint64_t>(e), sink, shield.get(),
                              &sum.plan.points);
    replans.push_back(planned);
    covered.push_back(last);
    const double r = planned > 0.0 ? last / planned : 0.0;
    ratio.push_back(r);
    col.push_back(st.collisions);
    const int counted = world::counted_collisions(st, st.floor, world::SuccessRule{0, 0, true});
    beyond.push_back(counted);
    {
      world::Rng rng(world::episode_seed(seed, static_cast<std::uint64_t>(e)));
      const int forced = shield::crowd_floor(p, world::reset(p, rng));  // the episode's reset state
      crowd.push_back(forced);
      beyond_crowd.push_back(std::max(0, st.collisions - forced));
      free_crowd += st.collisions <= forced ? 1 : 0;
    }
    interventions.push_back(st.shield_interventions);
    const bool goal = r >= kReconGoalShare;
    goals += goal ? 1 : 0;
    safe += goal && world::counted_collisions(st, st.floor, success) <= success.max_collisions ? 1 : 0;
    free += counted == 0 ? 1 : 0;
  }
  sum.covered = stat_of(covered);
  sum.replanned = stat_of(replans);
  sum.ratio = stat_of(ratio);
  sum.covered_min = covered.empty() ? 0.0 : *std::min_element(covered.begin(), covered.end());
  sum.ratio_min = ratio.empty() ? 0.0 : *std::min_element(ratio.begin(), ratio.end());
  sum.collisions = stat_of(col);
  sum.collisions_beyond_floor = stat_of(beyond);
  sum.crowd_floor_steps = stat_of(crowd);
  sum.collisions_beyond_crowd_floor = stat_of(beyond_crowd);
  sum.beyond_crowd_free_rate = n > 0 ? static_cast<double>(free_crowd) / n : 0.0;
  sum.shield_interventions = stat_of(interventions);
  sum.goal_rate = n > 0 ? static_cast<double>(goals) / n : 0.0;
  sum.safe_goal_rate = n > 0 ? static_cast<double>(safe) / n : 0.0;
  sum.collision_free_rate = n > 0 ? static_cast<double>(free) / n : 0.0;
  return sum;
}

std::string recon_table(const ReconEvalSummary& s) {
  char buf[2048];
  std::string points;
  for (const world::Vec2& q : s.plan.points) {
    char b[48];
    std::snprintf(b, sizeof b, " (%.3f, %.3f)", q.x, q.y);
    points += b;
  }
  if (s.lose_uav >= 0) {
    std::snprintf(buf, sizeof buf,
                  "  uav %d lost at step %d: the others re-planned, planned_fraction %.4f +- %.4f\n",
                  s.lose_uav, s.lose_step, s.replanned.mean, s.replanned.ci95);
    points += "\n" + std::string(buf);
    points.pop_back();
  }
  char sep[64] = "";
  if (s.spawn_separation > 0) std::snprintf(sep, sizeof sep, ", spawned %.2f m apart", s.spawn_separation);
  const std::string spawn = sep;
  std::snprintf(
      buf, sizeof buf,
      "mission reconnaissance, %d UAVs%s%s, footprint %.3f m, policy %s, shield %s, %d episodes of %d "
      "steps, seed %llu\n"
      "  planned points      %s\n"
      "  planned_fraction    %.4f (Lloyd alone %.4f)\n"
      "  covered_fraction    %.4f +- %.4f (min %.4f), at the last step\n"
      "  covered / planned   %.4f +- %.4f (min %.4f); >= %.2f in %.3f of the episodes\n"
      "  collisions          %.3f / episode, %.3f beyond the spawn floor; collision-free %.3f\n"
      "  crowd floor         %.3f / episode forced, %.3f beyond it; none beyond in %.3f\n"
      "  shield              %.2f interventions / episode\n"
      "  goal + safe         %.3f (covered >= %.2f x planned, collisions within the success rule)\n",
      s.uavs, s.group_size > 0 ? (" in groups of " + std::to_string(s.group_size)).c_str() : "", spawn.c_str(), s.radius,
      s.policy.c_str(), s.shield.enabled ? "on" : "off", s.episodes,
      s.episode_length, static_cast<unsigned long long>(s.seed), points.c_str(),
      s.plan.planned_fraction, s.plan.lloyd_fraction, s.covered.mean, s.covered.ci95,
      s.covered_min, s.ratio.mean, s.ratio.ci95, s.ratio_min, kReconGoalShare, s.goal_rate,
      s.collisions.mean, s.collisions_beyond_floor.mean, s.collision_free_rate,
      s.crowd_floor_steps.mean, s.collisions_beyond_crowd_floor.mean, s.beyond_crowd_free_rate,
      s.shield_interventions.mean, s.safe_goal_rate, kReconGoalShare);
  return buf;
}

std::string recon_json(const ReconEvalSummary& s) {
  auto stat = [](const Stat& st) { return nlohmann::json{{"mean", st.mean}, {"ci95", st.ci95}}; };
  nlohmann::json j;
  j["mission"] = "reconnaissance";
  j["policy"] = s.policy;
  j["seed"] = s.seed;
  j["episodes"] = s.episodes;
  j["episode_length"] = s.episode_length;
  j["uavs"] = s.uavs;
  if (s.group_size > 0) j["group_size"] = s.group_size;
  if (s.spawn_separation > 0) j["spawn_separation"] = s.spawn_separation;
  j["footprint_radius"] = s.radius;
  nlohmann::json points = nlohmann::json::array();
  for (const world::Vec2& q : s.plan.points) points.push_back({q.x, q.y});
  j["points"] = points;
  j["planned_fraction"] = s.plan.planned_fraction;
  j["lloyd_fraction"] = s.plan.lloyd_fraction;
  j["covered_fraction"] = stat(s.covered);
  j["covered_fraction"]["min"] = s.covered_min;
  j["covered_over_planned"] = stat(s.ratio);
  j["covered_over_planned"]["min"] = s.ratio_min;
  j["goal_share"] = kReconGoalShare;
  j["goal_rate"] = s.goal_rate;
  j["safe_goal_rate"] = s.safe_goal_rate;
  j["covered_fraction_course"] = s.course;
  j["collisions"] = stat(s.collisions);
  j["collisions_beyond_floor"] = stat(s.collisions_beyond_floor);
  j["collision_free_rate"] = s.collision_free_rate;
  j["crowd_floor_steps"] = stat(s.crowd_floor_steps);
  j["collisions_beyond_crowd_floor"] = stat(s.collisions_beyond_crowd_floor);
  j["beyond_crowd_floor_free_rate"] = s.beyond_crowd_free_rate;
  j["shield_interventions"] = stat(s.shield_interventions);
  if (s.lose_uav >= 0) {
    j["lost_uav"] = s.lose_uav;
    j["lost_at_step"] = s.lose_step;
    j["replanned_fraction"] = stat(s.replanned);
  }
  j["shield"] = {{"enabled", s.shield.enabled}, {"margin", s.shield.margin}, {"horizon", s.shield.horizon},
                 {"contacts", s.shield.contacts}, {"crowd", s.shield.crowd}};
  return j.dump(2) + "\n";
}

}  // namespace swarm::trainer
