// Evaluation statistics and the reference policies.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "swarm/policy/actor.hpp"
#include "swarm/trainer/rollout.hpp"
#include "swarm/world/config.hpp"

namespace st = swarm::trainer;
namespace sw = swarm::world;

TEST(TrainerEval, MeanAndConfidenceInterval) {
  const st::Stat s = st::stat_of({1.0, 2.0, 3.0, 4.0});
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  // sample sd = sqrt(5/3) = 1.2909944; 1.96 * sd / sqrt(4)
  EXPECT_NEAR(s.ci95, 1.2651745, 1e-6);
  EXPECT_EQ(st::stat_of({7.0}).ci95, 0.0);
  EXPECT_EQ(st::stat_of({}).mean, 0.0);
}

TEST(TrainerEval, ReferencePoliciesRankAsExpectedOnNavigate) {
  const sw::MissionParams p = sw::default_params(sw::Mission::kNavigate);
  st::JointPolicy random(st::PolicyKind::kRandom), noop(st::PolicyKind::kNoop), oracle(st::PolicyKind::kOracle);
  const st::EvalSummary r = st::evaluate(p, random, 3, 200);
  const st::EvalSummary n = st::evaluate(p, noop, 3, 200);
  const st::EvalSummary o = st::evaluate(p, oracle, 3, 200);
  // Literature: random about -230, no-op about -216; a scripted assignment does far better.
  EXPECT_NEAR(r.R.mean, -230.0, 20.0);
  EXPECT_NEAR(n.R.mean, -216.0, 20.0);
  EXPECT_GT(o.R.mean, n.R.mean + 50.0);
  EXPECT_GT(o.success_rate, r.success_rate);
  EXPECT_EQ(r.episodes, 200);
  // The same seed gives the same numbers; the no-op policy has no randomness of its own,
  // so its first episode equals a direct reset with the documented seed.
  EXPECT_EQ(st::evaluate(p, random, 3, 200).R.mean, r.R.mean);
  sw::Rng rng(sw::episode_seed(3, 0));
  const sw::State s0 = sw::reset(p, rng);
  double first_x = 0.0;
  st::rollout_episode(p, noop, 3, 0, [&](int step, const sw::State& s, const sw::Vec2*) {
    if (step == 0) first_x = s.p[0].x;
  });
  EXPECT_EQ(first_x, s0.p[0].x);
  const nlohmann::json j = nlohmann::json::parse(st::summary_json(o));
  EXPECT_EQ(j.at("policy"), "oracle");
  EXPECT_DOUBLE_EQ(j.at("R").at("mean").get<double>(), o.R.mean);
}

TEST(TrainerEval, RoundupCountsCapturesAndFirstCaptureStep) {
  const sw::MissionParams p = sw::default_params(sw::Mission::kRoundup);
  st::JointPolicy oracle(st::PolicyKind::kOracle), noop(st::PolicyKind::kNoop);
  const st::EvalSummary o = st::evaluate(p, oracle, 4, 100);
  const st::EvalSummary n = st::evaluate(p, noop, 4, 100);
  EXPECT_GT(o.captures.mean, n.captures.mean);
  EXPECT_GT(o.episodes_with_capture, 0);
  EXPECT_GE(o.first_capture_step.mean, 1.0);
  EXPECT_LE(o.first_capture_step.mean, 25.0);
  // Roundup success: at least one capture in the episode (world::episode_success).
  EXPECT_EQ(o.success_rate, o.episodes_with_capture / 100.0);
}

namespace {

swarm::policy::Actor roundup_actor(const sw::MissionParams& p, int i, std::uint64_t seed) {
  swarm::policy::ActorMeta meta;
  meta.mission = "roundup";
  meta.role = sw::to_string(sw::role_of(p, i));
  meta.agent_index = i;
  meta.num_agents = sw::num_agents(p);
  meta.obs_dim = sw::obs_dim(p, i);
  meta.algorithm = "random";
  meta.git_commit = "unknown";
  return swarm::policy::make_actor(meta, {16, 16}, seed);
}

// The u of every agent at step 1 of episode 0.
std::vector<sw::Vec2> first_actions(const sw::MissionParams& p, st::JointPolicy& pol) {
  std::vector<sw::Vec2> out;
  st::rollout_episode(p, pol, 5, 0, [&](int step, const sw::State& s, const sw::Vec2* u) {
    if (step == 1) out.assign(u, u + s.p.size());
  });
  return out;
}

}  // namespace

TEST(TrainerEval, TargetFleeAndCrossPlayReplaceOnlyTheTarget) {
  const sw::MissionParams p = sw::default_params(sw::Mission::kRoundup);
  const int t = p.num_uavs;  // the target's index
  st::JointPolicy oracle(st::PolicyKind::kOracle);
  const auto scripted = first_actions(p, oracle);
  st::JointPolicy noop(st::PolicyKind::kNoop);
  noop.set_target_flee();
  const auto flee = first_actions(p, noop);
  for (int i = 0; i < t; ++i) EXPECT_EQ(flee[i].x, 0.0) << "pursuer " << i << " must stay noop";
  EXPECT_EQ(flee[t].x, scripted[t].x);  // the target flies the oracle's fleeing rule
  EXPECT_EQ(flee[t].y, scripted[t].y);
  EXPECT_NE(flee[t].x, 0.0);

  std::vector<swarm::policy::Actor> own, other;
  for (int i = 0; i <= t; ++i) own.push_back(roundup_actor(p, i, 10 + i));
  other.push_back(roundup_actor(p, t, 99));
  st::JointPolicy mine(own), cross(own);
  cross.set_target_models(other);
  const auto a = first_actions(p, mine), b = first_actions(p, cross);
  for (int i = 0; i < t; ++i) EXPECT_EQ(a[i].x, b[i].x) << "pursuer " << i;
  EXPECT_NE(a[t].x, b[t].x);  // another run's target flies differently
  EXPECT_EQ(st::evaluate(p, cross, 5, 3).target, "models");
  EXPECT_EQ(st::evaluate(p, noop, 5, 3).target, "flee");
  // The oracle's own target is the scripted fleeing one: --target flee changes nothing.
  st::JointPolicy chase(st::PolicyKind::kOracle), chase_flee(st::PolicyKind::kOracle);
  chase_flee.set_target_flee();
  EXPECT_EQ(st::evaluate(p, chase, 5, 50).captures.mean, st::evaluate(p, chase_flee, 5, 50).captures.mean);
  EXPECT_THROW(cross.set_target_models({}), std::invalid_argument);
}

// A version-1 model file (tests/data/models) stores the mission file as read and the
// training config that overrode it (episode_length: 7, reward: paper): the overrides apply.
TEST(TrainerEval, VersionOneModelGetsItsTrainingOverrides) {
  const swarm::policy::Actor a =
      swarm::policy::load_actor(SWARM_SOURCE_DIR "/tests/data/models/v1_navigate_overridden.actor");
  ASSERT_EQ(a.meta.format_version, 1u);
  const sw::MissionParams p = st::params_from_meta(a.meta, "v1.actor");
  EXPECT_EQ(p.episode_length, 7);
  EXPECT_EQ(p.reward, sw::RewardScheme::kPaper);
  EXPECT_EQ(p.num_uavs, 3);
  // A version-2 file's mission text is the effective world itself: read as written.
  swarm::policy::ActorMeta v2 = a.meta;
  v2.format_version = 2;
  sw::MissionParams q = sw::default_params(sw::Mission::kNavigate);
  q.episode_length = 9;
  v2.mission_config = sw::mission_yaml(q, "test");
  const sw::MissionParams r = st::params_from_meta(v2, "v2.actor");
  EXPECT_EQ(r.episode_length, 9);  // the train_config's 7 is not applied again
  EXPECT_EQ(r.reward, sw::RewardScheme::kStandard);
}

TEST(TrainerEval, ShieldOffIsTheActionsAloneAndOnCutsAvoidableCollisions) {
  const sw::MissionParams p = sw::default_params(sw::Mission::kNavigate);
  st::JointPolicy oracle(st::PolicyKind::kOracle);
  const st::EvalSummary plain = st::evaluate(p, oracle, 5, 300);
  swarm::shield::Params off;
  off.enabled = false;
  off.margin = 0.3;  // ignored when off
  const st::EvalSummary o = st::evaluate(p, oracle, 5, 300, nullptr, off);
  EXPECT_EQ(o.R.mean, plain.R.mean);
  EXPECT_EQ(o.collisions.mean, plain.collisions.mean);
  EXPECT_EQ(o.shield_interventions.mean, 0.0);
  swarm::shield::Params on;
  on.enabled = true;
  const st::EvalSummary s = st::evaluate(p, oracle, 5, 300, nullptr, on);
  // Spawn overlaps depend on the resets only; the shield removes most of the rest.
  EXPECT_EQ(s.spawn_overlaps.mean, plain.spawn_overlaps.mean);
  EXPECT_GT(plain.avoidable_collisions.mean, 0.5);
  EXPECT_LT(s.avoidable_collisions.mean, 0.25 * plain.avoidable_collisions.mean);
  EXPECT_GT(s.shield_interventions.mean, 0.0);
  EXPECT_NEAR(plain.avoidable_collisions.mean, plain.collisions.mean - plain.spawn_overlaps.mean, 1e-12);
  const nlohmann::json j = nlohmann::json::parse(st::summary_json(s));
  EXPECT_EQ(j.at("shield").at("enabled"), true);
  EXPECT_DOUBLE_EQ(j.at("shield_interventions").at("mean").get<double>(), s.shield_interventions.mean);
  EXPECT_DOUBLE_EQ(j.at("spawn_overlaps").at("mean").get<double>(), s.spawn_overlaps.mean);
  EXPECT_DOUBLE_EQ(j.at("avoidable_collisions").at("mean").get<double>(), s.avoidable_collisions.mean);
}

TEST(TrainerEval, SuccessRuleCountsCollisions) {
  const sw::MissionParams p = sw::default_params(sw::Mission::kNavigate);
  st::EpisodeStats e;
  e.start(sw::num_agents(p));
  e.steps = p.episode_length;
  e.landmarks_occupied = p.num_landmarks;  // the goal met
  e.collisions = 1;
  sw::SuccessRule strict;  // at most 0 collisions
  EXPECT_FALSE(st::safe_success(p, e, strict));
  sw::SuccessRule lenient;
  lenient.max_collisions = 1;
  EXPECT_TRUE(st::safe_success(p, e, lenient));
  e.landmarks_occupied = p.num_landmarks - 1;
  EXPECT_FALSE(st::safe_success(p, e, lenient));
}

// Several targets in groups of three (world/groups.hpp) with the shipped 3-pursuer actors.
namespace {

std::vector<swarm::policy::Actor> shipped_roundup() {
  std::vector<swarm::policy::Actor> v;
  for (int i = 0; i < 4; ++i) v.push_back(swarm::policy::load_actor(swarm::policy::model_path(SWARM_SOURCE_DIR "/models/roundup", i)));
  return v;
}

}  // namespace

TEST(TrainerEvalGroups, OneGroupFliesAsTheWholeWorld) {
  // k = 1 in one group of three: the same episodes, bit for bit, as without groups.
  sw::MissionParams flat = sw::load_mission_file(SWARM_SOURCE_DIR "/config/missions/roundup_1target.yaml").params;
  sw::MissionParams grouped = flat;
  flat.group_size = 0;
  const auto actors = shipped_roundup();
  st::JointPolicy a(actors), b(actors);
  for (std::uint64_t e = 0; e < 20; ++e) {
    const st::EpisodeStats x = st::rollout_episode(flat, a, 3, e);
    const st::EpisodeStats y = st::rollout_episode(grouped, b, 3, e);
    EXPECT_EQ(x.returns, y.returns) << "episode " << e;
    EXPECT_EQ(x.captures, y.captures);
    EXPECT_EQ(x.last_strike_step, y.last_strike_step);
    EXPECT_EQ(y.reassignments, 0);
  }
}

TEST(TrainerEvalGroups, TwoTargetsAreStruckAndGroupsReassigned) {
  const sw::MissionFile m = sw::load_mission_file(SWARM_SOURCE_DIR "/config/missions/roundup_2targets.yaml");
  st::JointPolicy pol(shipped_roundup());
  pol.set_target_flee();
  const st::EvalSummary s = st::evaluate(m.params, pol, 1, 40, nullptr, {}, m.success);
  EXPECT_GT(s.all_struck_rate, 0.3);  // 3-pursuer actors on their group's observation catch both
  EXPECT_GT(s.targets_struck.mean, 1.0);
  EXPECT_LE(s.targets_struck.mean, 2.0);
  EXPECT_GT(s.reassignments.mean, 0.0);  // a struck target's group moved to the other one
  EXPECT_GT(s.last_strike_step.mean, 0.0);
  EXPECT_DOUBLE_EQ(s.success_rate, s.all_struck_rate);  // with strike, the goal is every target struck
  const nlohmann::json j = nlohmann::json::parse(st::summary_json(s));
  EXPECT_EQ(j["all_struck"].get<double>(), s.all_struck_rate);
  EXPECT_EQ(j["targets_struck"]["mean"].get<double>(), s.targets_struck.mean);
  // The 3-pursuer actors only: 8 actor files do not fly a mission in groups.
  auto eight = shipped_roundup();
  for (int i = 0; i < 4; ++i) eight.push_back(eight[i]);
  st::JointPolicy wrong(eight);
  EXPECT_THROW(st::evaluate(m.params, wrong, 1, 1), std::invalid_argument);
}
