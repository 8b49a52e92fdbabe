// The MLP's backward pass against central finite differences, and its forward passes
// (batched, single-sample, exported layers) against each other.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "swarm/trainer/mlp.hpp"

namespace st = swarm::trainer;

namespace {

// loss = sum(c .* net(x)), in double.
double loss_of(const st::Mlp& net, const st::Vector& params, const st::Matrix& x, const st::Matrix& c) {
  st::MlpWork w;
  w.resize(net, static_cast<int>(x.cols()));
  st::forward(net, params, w, x);
  return (w.out().cast<double>().array() * c.cast<double>().array()).sum();
}

st::Matrix random_matrix(swarm::world::Rng& rng, int r, int c, double scale) {
  st::Matrix m(r, c);
  for (int j = 0; j < c; ++j)
    for (int i = 0; i < r; ++i) m(i, j) = static_cast<float>(rng.uniform(-scale, scale));
  return m;
}

// Smallest |pre-activation| of the hidden (ReLU) layers: finite differences are only
// valid when no perturbation moves a unit across its kink.
float min_hidden_margin(const st::Mlp& net, const st::Matrix& x) {
  st::Matrix a = x;
  float margin = 1e30f;
  for (int l = 0; l + 1 < net.num_layers(); ++l) {
    st::Matrix z = net.w(net.params(), l) * a;
    z.colwise() += net.b(net.params(), l);
    margin = std::min(margin, z.cwiseAbs().minCoeff());
    a = z.cwiseMax(0.0f);
  }
  return margin;
}

void check_gradients(swarm::policy::Activation out_act) {
  swarm::world::Rng rng(11);
  st::Mlp net(5, {7, 6}, 3, out_act);
  const int batch = 4;
  st::Matrix x, c;
  for (int attempt = 0;; ++attempt) {
    ASSERT_LT(attempt, 1000) << "no kink-free sample found";
    net.init(rng);
    for (int l = 0; l < net.num_layers(); ++l)
      for (int i = 0; i < net.b(net.params(), l).size(); ++i)
        net.b(net.params(), l)(i) = static_cast<float>(rng.uniform(-0.3, 0.3));
    x = random_matrix(rng, 5, batch, 1.0);
    c = random_matrix(rng, 3, batch, 1.0);
    if (min_hidden_margin(net, x) > 0.02f) break;
  }

  st::MlpWork w;
  w.resize(net, batch);
  st::forward(net, w, x);
  st::Vector grad = st::Vector::Zero(net.num_params());
  st::Matrix dx(5, batch), scratch;
  st::backward(net, net.params(), w, x, c, scratch, &grad, &dx);

  const float eps = 2e-3f;  // moves any pre-activation by well under the 0.02 margin
  int checked = 0;
  for (Eigen::Index k = 0; k < net.num_params(); ++k) {
    st::Vector p = net.params();
    p(k) += eps;
    const double up = loss_of(net, p, x, c);
    p(k) -= 2 * eps;
    const double down = loss_of(net, p, x, c);
    const double fd = (up - down) / (2.0 * eps);
    EXPECT_NEAR(grad(k), fd, 1e-3 + 1e-2 * std::abs(fd)) << "parameter " << k;
    ++checked;
  }
  EXPECT_EQ(checked, (5 + 1) * 7 + (7 + 1) * 6 + (6 + 1) * 3);
  for (int j = 0; j < batch; ++j) {
    for (int i = 0; i < 5; ++i) {
      st::Matrix xp = x;
      xp(i, j) += eps;
      const double up = loss_of(net, net.params(), xp, c);
      xp(i, j) -= 2 * eps;
      const double down = loss_of(net, net.params(), xp, c);
      const double fd = (up - down) / (2.0 * eps);
      EXPECT_NEAR(dx(i, j), fd, 1e-3 + 1e-2 * std::abs(fd)) << "input " << i << "," << j;
    }
  }
  // The partial input gradient (rows 2..3) equals the matching rows of the full one.
  st::Matrix dx_part(2, batch);
  st::backward(net, net.params(), w, x, c, scratch, nullptr, &dx_part, 2, 2);
  EXPECT_LT((dx_part - dx.middleRows(2, 2)).cwiseAbs().maxCoeff(), 1e-6f);
}

}  // namespace

TEST(TrainerMlp, BackwardMatchesFiniteDifferencesTanhOutput) { check_gradients(swarm::policy::Activation::kTanh); }

TEST(TrainerMlp, BackwardMatchesFiniteDifferencesLinearOutput) {
  check_gradients(swarm::policy::Activation::kLinear);
}

TEST(TrainerMlp, GradientAccumulatesIntoGivenVector) {
  swarm::world::Rng rng(3);
  st::Mlp net(4, {8}, 2, swarm::policy::Activation::kTanh);
  net.init(rng);
  st::Matrix x = random_matrix(rng, 4, 3, 1.0), dy = random_matrix(rng, 2, 3, 1.0), scratch;
  st::MlpWork w;
  w.resize(net, 3);
  st::forward(net, w, x);
  st::Vector once = st::Vector::Zero(net.num_params());
  st::backward(net, net.params(), w, x, dy, scratch, &once, nullptr);
  st::Vector twice = once;
  st::backward(net, net.params(), w, x, dy, scratch, &twice, nullptr);
  EXPECT_GT(once.norm(), 0.0f);
  EXPECT_LT((twice - 2.0f * once).cwiseAbs().maxCoeff(), 1e-6f);
}

TEST(TrainerMlp, SingleSampleBatchedAndExportedForwardsAgree) {
  swarm::world::Rng rng(5);
  st::Mlp net(18, {64, 64}, 2, swarm::policy::Activation::kTanh);
  net.init(rng);
  const st::Matrix x = random_matrix(rng, 18, 9, 2.0);
  st::MlpWork w;
  w.resize(net, 9);
  st::forward(net, w, x);
  st::MlpRunner runner(net);
  swarm::policy::Actor actor;
  actor.layers = net.to_layers();
  ASSERT_EQ(actor.layers.size(), 3u);
  EXPECT_EQ(actor.layers[0].act, swarm::policy::Activation::kRelu);
  EXPECT_EQ(actor.layers[2].act, swarm::policy::Activation::kTanh);
  for (int j = 0; j < 9; ++j) {
    float out[2];
    runner.run(x.col(j).data(), out);
    std::vector<float> in(x.col(j).data(), x.col(j).data() + 18);
    const std::vector<float> ref = swarm::policy::forward(actor, in);
    for (int k = 0; k < 2; ++k) {
      EXPECT_NEAR(out[k], w.out()(k, j), 1e-5f);
      EXPECT_NEAR(ref[k], w.out()(k, j), 1e-5f);
      EXPECT_LE(std::abs(out[k]), 1.0f);
    }
  }
}

TEST(TrainerMlp, GlorotInitIsBoundedAndSeeded) {
  swarm::world::Rng a(9), b(9);
  st::Mlp n1(10, {20}, 5, swarm::policy::Activation::kLinear), n2 = n1;
  n1.init(a);
  n2.init(b);
  EXPECT_EQ(n1.params(), n2.params());
  const float limit = std::sqrt(6.0f / 30.0f);
  EXPECT_LE(n1.w(n1.params(), 0).cwiseAbs().maxCoeff(), limit);
  EXPECT_GT(n1.w(n1.params(), 0).cwiseAbs().maxCoeff(), 0.5f * limit);
  EXPECT_EQ(n1.b(n1.params(), 0).cwiseAbs().maxCoeff(), 0.0f);
}
