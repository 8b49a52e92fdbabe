// The MADDPG / DDPG learner on fixed minibatches: critic regression, actor ascent,
// network shapes, and determinism across thread counts.
#include <gtest/gtest.h>

#include <vector>

#include "swarm/trainer/learner.hpp"
#include "swarm/world/world.hpp"

namespace st = swarm::trainer;
namespace sw = swarm::world;

namespace {

st::TrainConfig small_config(st::Algorithm algo, sw::Mission mission = sw::Mission::kNavigate) {
  st::TrainConfig c;
  c.algorithm = algo;
  c.params = sw::default_params(mission);
  c.actor_hidden = {32, 32};
  c.critic_hidden = {32, 32};
  c.batch_size = 64;
  c.lr_actor = 1e-3;
  c.lr_critic = 1e-3;
  c.grad_clip = 0.0;
  return c;
}

std::vector<int> dims_of(const sw::MissionParams& p) {
  std::vector<int> d;
  for (int i = 0; i < sw::num_agents(p); ++i) d.push_back(sw::obs_dim(p, i));
  return d;
}

st::Matrix random_batch(const st::Learner& l, int cols, std::uint64_t seed) {
  sw::Rng rng(seed);
  st::Matrix b(l.batch_rows(), cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < b.rows(); ++i) b(i, j) = static_cast<float>(rng.uniform(-1.0, 1.0));
  return b;
}

void fill_buffer(st::ReplayBuffer& buf, const st::Learner& l, int n, std::uint64_t seed) {
  const st::Matrix b = random_batch(l, n, seed);
  for (int j = 0; j < n; ++j) {
    const float* c = b.col(j).data();
    buf.add(c, c + l.obs_total(), c + l.obs_total() + 2 * l.num_agents(), c + l.obs_total() + 3 * l.num_agents());
  }
}

}  // namespace

TEST(TrainerLearner, CriticInputsAreCentralisedOrIndependent) {
  const auto nav = small_config(st::Algorithm::kMaddpg);
  st::Learner maddpg(nav, dims_of(nav.params), 1);
  EXPECT_EQ(maddpg.critic(0).in_dim(), 3 * 18 + 3 * 2);
  EXPECT_EQ(maddpg.actor(0).in_dim(), 18);
  EXPECT_EQ(maddpg.actor(0).out_dim(), 2);
  const auto dd = small_config(st::Algorithm::kDdpg);
  st::Learner ddpg(dd, dims_of(dd.params), 1);
  EXPECT_EQ(ddpg.critic(1).in_dim(), 18 + 2);
  const auto tag = small_config(st::Algorithm::kImproved, sw::Mission::kRoundup);
  st::Learner roundup(tag, dims_of(tag.params), 1);
  ASSERT_EQ(roundup.num_agents(), 4);  // the target learns too
  EXPECT_EQ(roundup.actor(3).in_dim(), 14);
  EXPECT_EQ(roundup.critic(3).in_dim(), 3 * 16 + 14 + 4 * 2);
}

TEST(TrainerLearner, CriticLossFallsOnAFixedBatch) {
  for (auto algo : {st::Algorithm::kMaddpg, st::Algorithm::kDdpg}) {
    const auto c = small_config(algo);
    st::Learner l(c, dims_of(c.params), 2);
    const st::Matrix batch = random_batch(l, c.batch_size, 3);
    const double before = l.critic_loss(1, batch);
    double last = before;
    for (int k = 0; k < 400; ++k) last = l.critic_step(1, batch);
    EXPECT_GT(before, 0.0);
    EXPECT_LT(last, 0.2 * before) << st::to_string(algo);
    EXPECT_NEAR(l.critic_loss(1, batch), last, 0.05 * before);
  }
}

TEST(TrainerLearner, ActorStepsRaiseTheCriticsValue) {
  const auto c = small_config(st::Algorithm::kMaddpg);
  st::Learner l(c, dims_of(c.params), 4);
  const st::Matrix batch = random_batch(l, c.batch_size, 5);
  const st::Vector critic_before = l.critic(0).params();
  const double first = l.actor_step(0, batch);
  double last = first;
  for (int k = 0; k < 100; ++k) last = l.actor_step(0, batch);
  // The loss is -mean Q(o, mu(o)) (+ a tiny regulariser): it must fall.
  EXPECT_LT(last, first - 1e-3);
  EXPECT_EQ(l.critic(0).params(), critic_before);  // actor steps never touch the critic
}

TEST(TrainerLearner, UpdateIsDeterministicAndIndependentOfThreads) {
  for (bool shared : {false, true}) {
    auto c = small_config(st::Algorithm::kMaddpg);
    c.shared_batch = shared;
    st::Learner one(c, dims_of(c.params), 9);
    c.threads = 2;
    st::Learner two(c, dims_of(c.params), 9);
    st::ReplayBuffer buf(500, 3, one.obs_total(), 2);
    fill_buffer(buf, one, 500, 6);
    const st::Vector start = one.actor(2).params();
    for (int k = 0; k < 3; ++k) {
      one.update(buf);
      two.update(buf);
    }
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(one.actor(i).params(), two.actor(i).params()) << "shared " << shared;
      EXPECT_EQ(one.critic(i).params(), two.critic(i).params()) << "shared " << shared;
    }
    EXPECT_GT((one.actor(2).params() - start).norm(), 0.0f);
  }
}

TEST(TrainerLearner, SharedTargetActionsEqualPerAgentOnes) {
  // With the same minibatch, the shared path (target actions computed once) and the
  // per-agent path give the same critic step.
  auto c = small_config(st::Algorithm::kMaddpg);
  st::Learner per_agent(c, dims_of(c.params), 12);
  const st::Matrix batch = random_batch(per_agent, c.batch_size, 13);
  c.shared_batch = true;
  st::Learner shared(c, dims_of(c.params), 12);
  EXPECT_EQ(per_agent.critic_loss(0, batch), shared.critic_loss(0, batch));
  st::ReplayBuffer buf(c.batch_size, 3, shared.obs_total(), 2);
  fill_buffer(buf, shared, c.batch_size, 13);
  shared.update(buf);
  EXPECT_GT(shared.last_critic_loss(0), 0.0);
  EXPECT_NE(shared.critic(0).params(), per_agent.critic(0).params());
}

TEST(TrainerLearner, ActorGradientThroughTheCriticMatchesFiniteDifferences) {
  // The composed actor loss -mean Q(o, .., mu_i(o_i), ..) + reg * mean z^2, for an agent
  // whose action is not the first critic input block, centralised and independent.
  for (auto algo : {st::Algorithm::kMaddpg, st::Algorithm::kDdpg}) {
    auto c = small_config(algo);
    c.actor_hidden = {8};
    c.critic_hidden = {8};
    c.batch_size = 16;
    c.actor_reg = 0.1;  // large enough that a wrong regulariser gradient shows
    st::Learner l(c, dims_of(c.params), 21);
    const st::Matrix batch = random_batch(l, c.batch_size, 22);
    l.actor_gradient(2, batch);
    const st::Vector grad = l.actor_grad(2);
    ASSERT_GT(grad.norm(), 0.0f);
    const float eps = 1e-3f;
    int bad = 0;
    for (Eigen::Index k = 0; k < grad.size(); ++k) {
      const float keep = l.actor_params(2)(k);
      l.actor_params(2)(k) = keep + eps;
      const double up = l.actor_loss(2, batch);
      l.actor_params(2)(k) = keep - eps;
      const double down = l.actor_loss(2, batch);
      l.actor_params(2)(k) = keep;
      const double fd = (up - down) / (2.0 * eps);
      // ReLU kinks can spoil a few differences; a wrong formula spoils most.
      if (std::abs(grad(k) - fd) > 2e-3 + 5e-2 * std::abs(fd)) ++bad;
    }
    EXPECT_LE(bad, grad.size() / 20) << st::to_string(algo) << ": " << bad << " of " << grad.size();
  }
}
