// Optimisation steps on flat float32 parameter vectors: Adam, gradient clipping by
// global norm, and the Polyak (soft) target update.
#pragma once

#include <Eigen/Core>

namespace swarm::trainer {

// Adam (Kingma & Ba), in PyTorch's form:
//   m = b1 m + (1-b1) g;  v = b2 v + (1-b2) g^2;
//   p -= lr / (1-b1^t) * m / (sqrt(v) / sqrt(1-b2^t) + eps)
class Adam {
 public:
  Adam() = default;
  Adam(Eigen::Index n, double lr, double beta1 = 0.9, double beta2 = 0.999, double eps = 1e-8);
  void step(Eigen::VectorXf& params, const Eigen::VectorXf& grad);
  int steps() const { return t_; }
  double lr() const { return lr_; }
  // The moments and step count, for checkpoints (lr and betas come from the config).
  struct Snapshot {
    Eigen::VectorXf m, v;
    double pow1 = 1.0, pow2 = 1.0;
    int t = 0;
  };
  Snapshot snapshot() const { return {m_, v_, pow1_, pow2_, t_}; }
  void restore(const Snapshot& s) {
    m_ = s.m;
    v_ = s.v;
    pow1_ = s.pow1;
    pow2_ = s.pow2;
    t_ = s.t;
  }

 private:
  Eigen::VectorXf m_, v_;
  double lr_ = 1e-3, beta1_ = 0.9, beta2_ = 0.999, eps_ = 1e-8;
  double pow1_ = 1.0, pow2_ = 1.0;  // beta1^t, beta2^t
  int t_ = 0;
};

// Scales grad so its L2 norm is at most max_norm (no-op when max_norm <= 0). Returns the
// norm before clipping.
double clip_by_global_norm(Eigen::VectorXf& grad, double max_norm);

// target = tau * source + (1 - tau) * target.
void polyak_update(Eigen::VectorXf& target, const Eigen::VectorXf& source, double tau);

}  // namespace swarm::trainer
