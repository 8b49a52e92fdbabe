// The replay ring: column layout, overwrite when full, uniform seeded sampling.
#include <gtest/gtest.h>

#include <vector>

#include "swarm/trainer/replay.hpp"

namespace st = swarm::trainer;

namespace {
// Transition k: obs = [k, k+0.5], act = [-k, -k, -k, -k], rew = [10k, 20k], next = [k+1, k+1.5].
void add_transition(st::ReplayBuffer& b, int k) {
  const float obs[2] = {float(k), float(k) + 0.5f};
  const float act[4] = {-float(k), -float(k), -float(k), -float(k)};
  const float rew[2] = {10.0f * k, 20.0f * k};
  const float next[2] = {float(k) + 1, float(k) + 1.5f};
  b.add(obs, act, rew, next);
}
}  // namespace

TEST(TrainerReplay, ColumnLayoutAndRingOverwrite) {
  st::ReplayBuffer b(5, 2, 2, 2);
  EXPECT_EQ(b.rows(), 2 + 4 + 2 + 2);
  EXPECT_EQ(b.act_row(), 2);
  EXPECT_EQ(b.rew_row(), 6);
  EXPECT_EQ(b.next_obs_row(), 8);
  for (int k = 0; k < 3; ++k) add_transition(b, k);
  EXPECT_EQ(b.size(), 3);
  Eigen::MatrixXf batch(b.rows(), 1);
  const std::int64_t idx1[1] = {1};
  b.gather(idx1, 1, batch);
  EXPECT_FLOAT_EQ(batch(0, 0), 1.0f);
  EXPECT_FLOAT_EQ(batch(1, 0), 1.5f);
  EXPECT_FLOAT_EQ(batch(b.act_row() + 3, 0), -1.0f);
  EXPECT_FLOAT_EQ(batch(b.rew_row() + 1, 0), 20.0f);
  EXPECT_FLOAT_EQ(batch(b.next_obs_row() + 1, 0), 2.5f);
  const std::int64_t bad[1] = {3};
  EXPECT_THROW(b.gather(bad, 1, batch), std::out_of_range);
  for (int k = 3; k < 8; ++k) add_transition(b, k);  // 8 added, capacity 5
  EXPECT_EQ(b.size(), 5);
  // Slots 0..2 now hold transitions 5..7, slots 3..4 hold 3..4.
  std::vector<float> seen;
  for (std::int64_t j = 0; j < 5; ++j) {
    b.gather(&j, 1, batch);
    seen.push_back(batch(0, 0));
  }
  EXPECT_EQ(seen, (std::vector<float>{5, 6, 7, 3, 4}));
}

TEST(TrainerReplay, SamplingIsUniformOverFilledSlotsAndSeeded) {
  st::ReplayBuffer b(100, 2, 2, 2);
  for (int k = 0; k < 10; ++k) add_transition(b, k);  // only 10 of 100 slots filled
  swarm::world::Rng rng(42), rng2(42);
  Eigen::MatrixXf batch(b.rows(), 20000), batch2(b.rows(), 20000);
  b.sample(rng, batch);
  b.sample(rng2, batch2);
  EXPECT_EQ(batch, batch2);
  std::vector<int> count(10, 0);
  for (Eigen::Index j = 0; j < batch.cols(); ++j) {
    const int k = static_cast<int>(batch(0, j));
    ASSERT_GE(k, 0);
    ASSERT_LT(k, 10);
    // A sampled column is a whole transition, never a mix of two.
    EXPECT_FLOAT_EQ(batch(b.next_obs_row(), j), k + 1.0f);
    ++count[k];
  }
  // 2000 expected per slot; 5 sigma is about 212.
  for (int c : count) {
    EXPECT_GT(c, 1750);
    EXPECT_LT(c, 2250);
  }
}
