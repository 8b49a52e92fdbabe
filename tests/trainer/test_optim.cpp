// Adam against hand-computed values, clipping by global norm, the Polyak update.
#include <gtest/gtest.h>

#include <cmath>

#include "swarm/trainer/optim.hpp"

namespace st = swarm::trainer;

TEST(TrainerOptim, AdamFirstStepsMatchHandComputedValues) {
  // Step 1: m = 0.1 g, v = 0.001 g^2, so m_hat = g, v_hat = g^2 and every parameter moves
  // by lr * sign(g) (eps aside): p = [1 - 0.1, -2 + 0.1, 0.5 - 0.1].
  Eigen::VectorXf p(3), g(3);
  p << 1.0f, -2.0f, 0.5f;
  g << 0.5f, -1.0f, 4.0f;
  st::Adam adam(3, 0.1);
  adam.step(p, g);
  EXPECT_NEAR(p(0), 0.9f, 1e-6f);
  EXPECT_NEAR(p(1), -1.9f, 1e-6f);
  EXPECT_NEAR(p(2), 0.4f, 1e-6f);
  // Step 2 with g2 = [-0.45, 0.2, 4]:
  //  m = 0.9*0.1*g1 + 0.1*g2 = [0, -0.07, 0.4];  m_hat = m / 0.19
  //  v = 0.999*0.001*g1^2 + 0.001*g2^2 = [.., 0.001039, 0.016]; v_hat = v / 0.001999
  //  p -= 0.1 * m_hat / (sqrt(v_hat) + 1e-8)
  Eigen::VectorXf g2(3);
  g2 << -0.45f, 0.2f, 4.0f;
  adam.step(p, g2);
  EXPECT_NEAR(p(0), 0.9f, 1e-6f);  // m = 0: no move
  EXPECT_NEAR(p(1), -1.9f - 0.1f * (-0.07f / 0.19f) / std::sqrt(0.001039f / 0.001999f), 1e-5f);
  EXPECT_NEAR(p(1), -1.848894f, 1e-5f);
  EXPECT_NEAR(p(2), 0.3f, 1e-5f);  // constant gradient: m_hat = 4, v_hat = 16
  EXPECT_EQ(adam.steps(), 2);
}

TEST(TrainerOptim, ClipByGlobalNormScalesDownOnly) {
  Eigen::VectorXf g(2);
  g << 3.0f, 4.0f;
  EXPECT_DOUBLE_EQ(st::clip_by_global_norm(g, 1.0), 5.0);
  EXPECT_NEAR(g(0), 0.6f, 1e-6f);
  EXPECT_NEAR(g(1), 0.8f, 1e-6f);
  g << 0.3f, 0.4f;
  EXPECT_NEAR(st::clip_by_global_norm(g, 1.0), 0.5, 1e-6);
  EXPECT_FLOAT_EQ(g(0), 0.3f);
  g << 30.0f, 40.0f;
  st::clip_by_global_norm(g, 0.0);  // off
  EXPECT_FLOAT_EQ(g(1), 40.0f);
}

TEST(TrainerOptim, PolyakMovesTargetByTau) {
  Eigen::VectorXf target(2), source(2);
  target << 1.0f, -1.0f;
  source << 3.0f, 1.0f;
  st::polyak_update(target, source, 0.25);
  EXPECT_FLOAT_EQ(target(0), 1.5f);
  EXPECT_FLOAT_EQ(target(1), -0.5f);
  for (int k = 0; k < 200; ++k) st::polyak_update(target, source, 0.25);
  EXPECT_NEAR(target(0), 3.0f, 1e-5f);
  st::polyak_update(target, Eigen::VectorXf::Zero(2), 1.0);
  EXPECT_EQ(target(0), 0.0f);
}
