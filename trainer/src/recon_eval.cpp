#include "swarm/trainer/recon_eval.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <memory>

namespace swarm::trainer {

ReconEvalSummary evaluate_recon(const world::MissionParams& p, const plan::ReconSpec& spec,
                                JointPolicy& policy, std::uint64_t seed, int n,
                                const shield::Params& shield_params,
                                const world::SuccessRule& success) {
  ReconEvalSummary sum;
  sum.policy = to_string(policy.kind());
  sum.seed = seed;
  sum.episodes = n;
  sum.uavs = p.num_uavs;
  sum.episode_length = p.episode_length;
  sum.radius = spec.radius;
  sum.shield = shield_params;
  sum.plan = plan::plan_for(spec, p.num_uavs);
  const plan::AreaGrid grid(spec.area, spec.options.eval_grid);
  std::unique_ptr<shield::TeamShield> shield;
  if (shield_params.enabled) shield = std::make_unique<shield::TeamShield>(p, shield_params);
  std::vector<double> covered, ratio, col, beyond, interventions;
  sum.course.assign(static_cast<std::size_t>(p.episode_length) + 1, 0.0);
  int goals = 0, safe = 0, free = 0;
  for (int e = 0; e < n; ++e) {
    double last = 0.0;
    const StepSink sink = [&](int step, const world::State& s, const world::Vec2*) {
      last = grid.covered(s.p.data(), p.num_uavs, spec.radius);
      sum.course[static_cast<std::size_t>(step)] += last / n;
    };
    const EpisodeStats st = rollout_episode(p, policy, seed, static_cast<std::uint64_t>(e), sink,
                                            shield.get(), &sum.plan.points);
    covered.push_back(last);
    const double r = sum.plan.planned_fraction > 0.0 ? last / sum.plan.planned_fraction : 0.0;
    ratio.push_back(r);
    col.push_back(st.collisions);
    const int counted = world::counted_collisions(st, st.floor, world::SuccessRule{0, 0, true});
    beyond.push_back(counted);
    interventions.push_back(st.shield_interventions);
    const bool goal = r >= kReconGoalShare;
    goals += goal ? 1 : 0;
    safe += goal && world::counted_collisions(st, st.floor, success) <= success.max_collisions ? 1 : 0;
    free += counted == 0 ? 1 : 0;
  }
  sum.covered = stat_of(covered);
  sum.ratio = stat_of(ratio);
  sum.covered_min = covered.empty() ? 0.0 : *std::min_element(covered.begin(), covered.end());
  sum.ratio_min = ratio.empty() ? 0.0 : *std::min_element(ratio.begin(), ratio.end());
  sum.collisions = stat_of(col);
  sum.collisions_beyond_floor = stat_of(beyond);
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
  std::snprintf(
      buf, sizeof buf,
      "mission reconnaissance, %d UAVs, footprint %.3f m, policy %s, shield %s, %d episodes of %d "
      "steps, seed %llu\n"
      "  planned points      %s\n"
      "  planned_fraction    %.4f (Lloyd alone %.4f)\n"
      "  covered_fraction    %.4f +- %.4f (min %.4f), at the last step\n"
      "  covered / planned   %.4f +- %.4f (min %.4f); >= %.2f in %.3f of the episodes\n"
      "  collisions          %.3f / episode, %.3f beyond the spawn floor; collision-free %.3f\n"
      "  shield              %.2f interventions / episode\n"
      "  goal + safe         %.3f (covered >= %.2f x planned, collisions within the success rule)\n",
      s.uavs, s.radius, s.policy.c_str(), s.shield.enabled ? "on" : "off", s.episodes,
      s.episode_length, static_cast<unsigned long long>(s.seed), points.c_str(),
      s.plan.planned_fraction, s.plan.lloyd_fraction, s.covered.mean, s.covered.ci95,
      s.covered_min, s.ratio.mean, s.ratio.ci95, s.ratio_min, kReconGoalShare, s.goal_rate,
      s.collisions.mean, s.collisions_beyond_floor.mean, s.collision_free_rate,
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
  j["shield_interventions"] = stat(s.shield_interventions);
  j["shield"] = {{"enabled", s.shield.enabled}, {"margin", s.shield.margin}, {"horizon", s.shield.horizon}};
  return j.dump(2) + "\n";
}

}  // namespace swarm::trainer
