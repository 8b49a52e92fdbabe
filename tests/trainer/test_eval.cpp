// Evaluation statistics and the reference policies.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "swarm/trainer/rollout.hpp"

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
  sw::Rng rng(st::episode_seed(3, 0));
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
  EXPECT_EQ(o.success_rate, 0.0);  // success is a navigate notion
}
