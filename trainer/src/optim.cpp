#include "swarm/trainer/optim.hpp"

#include <cmath>

namespace swarm::trainer {

Adam::Adam(Eigen::Index n, double lr, double beta1, double beta2, double eps)
    : m_(Eigen::VectorXf::Zero(n)), v_(Eigen::VectorXf::Zero(n)), lr_(lr), beta1_(beta1),
      beta2_(beta2), eps_(eps) {}

void Adam::step(Eigen::VectorXf& params, const Eigen::VectorXf& grad) {
  ++t_;
  pow1_ *= beta1_;
  pow2_ *= beta2_;
  const float b1 = static_cast<float>(beta1_);
  const float b2 = static_cast<float>(beta2_);
  const float step_size = static_cast<float>(lr_ / (1.0 - pow1_));
  const float inv_bc2 = static_cast<float>(1.0 / std::sqrt(1.0 - pow2_));
  const float eps = static_cast<float>(eps_);
  m_ = b1 * m_ + (1.0f - b1) * grad;
  v_ = b2 * v_ + (1.0f - b2) * grad.cwiseProduct(grad);
  params.array() -= step_size * m_.array() / (v_.array().sqrt() * inv_bc2 + eps);
}

double clip_by_global_norm(Eigen::VectorXf& grad, double max_norm) {
  // Accumulate in double: 10^5 squared float terms lose precision in float.
  const double norm = std::sqrt(grad.cast<double>().squaredNorm());
  if (max_norm > 0.0 && norm > max_norm) grad *= static_cast<float>(max_norm / norm);
  return norm;
}

void polyak_update(Eigen::VectorXf& target, const Eigen::VectorXf& source, double tau) {
  const float t = static_cast<float>(tau);
  target = t * source + (1.0f - t) * target;
}

}  // namespace swarm::trainer
