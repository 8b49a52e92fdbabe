// A float32 multi-layer perceptron with a batched forward and backward pass, for the
// actors and critics of the trainer. Batches are matrices with one sample per column.
// The parameters live in one flat vector (per layer: W column-major, then b), so Adam,
// gradient clipping and the Polyak update are plain vector operations.
#pragma once

#include <Eigen/Core>

#include <vector>

#include "swarm/policy/actor.hpp"
#include "swarm/world/rng.hpp"

namespace swarm::trainer {

using policy::Activation;
using Matrix = Eigen::MatrixXf;
using Vector = Eigen::VectorXf;
// A read-only batch: a matrix or a block of rows of one (column-major, inner stride 1).
using ConstBatch = Eigen::Ref<const Matrix, 0, Eigen::OuterStride<>>;

class Mlp {
 public:
  Mlp() = default;
  // Hidden layers use ReLU; the output layer uses `out_act`.
  Mlp(int in, const std::vector<int>& hidden, int out, Activation out_act);

  int in_dim() const { return sizes_.front(); }
  int out_dim() const { return sizes_.back(); }
  int num_layers() const { return static_cast<int>(sizes_.size()) - 1; }
  int width(int layer_boundary) const { return sizes_[layer_boundary]; }
  Activation act(int layer) const { return layer + 1 == num_layers() ? out_act_ : Activation::kRelu; }
  Eigen::Index num_params() const { return params_.size(); }

  Vector& params() { return params_; }
  const Vector& params() const { return params_; }
  // Views of layer `l`'s weights (out x in) and bias into a flat vector shaped like params().
  Eigen::Map<Matrix> w(Vector& flat, int l) const;
  Eigen::Map<const Matrix> w(const Vector& flat, int l) const;
  Eigen::Map<Vector> b(Vector& flat, int l) const;
  Eigen::Map<const Vector> b(const Vector& flat, int l) const;

  // Glorot-uniform weights (TensorFlow's default, as in openai/maddpg), zero biases.
  void init(world::Rng& rng);

  // The network as a policy::Actor layer list (for model files).
  std::vector<policy::Layer> to_layers() const;

 private:
  std::vector<int> sizes_;  // in, hidden..., out
  std::vector<Eigen::Index> offsets_;  // start of layer l's W in params_
  Activation out_act_ = Activation::kLinear;
  Vector params_;
};

// Activations of one forward pass, kept for the backward pass. Configure once with a
// batch size (allocates); forward/backward with that batch size never allocate.
// Plain data, written by forward() and backward_pre().
struct MlpWork {
  void resize(const Mlp& net, int batch);
  const Matrix& out() const { return a.back(); }

  int batch = 0;
  std::vector<Matrix> a;      // a[l] = output of layer l (post-activation), l = 0..L-1
  Matrix z_out;               // output layer pre-activation (e.g. before tanh)
  std::vector<Matrix> delta;  // gradient w.r.t. layer l's pre-activation
  Vector ones;                // batch ones, for bias gradients
};

// out = net(x) with parameters `params` (net.params() or a target copy); x is (in x batch).
void forward(const Mlp& net, const Vector& params, MlpWork& work, const ConstBatch& x);
inline void forward(const Mlp& net, MlpWork& work, const ConstBatch& x) {
  forward(net, net.params(), work, x);
}

// Backward pass from dz, the loss gradient w.r.t. the output layer's PRE-activation,
// after forward(net, params, work, x) with the same x. If `grad` is given, the parameter
// gradient is ADDED to it. If `dx` is given, it receives the gradient w.r.t. input rows
// [dx_row0, dx_row0 + dx_rows) (dx_rows < 0: all rows); dx must be sized to match.
void backward_pre(const Mlp& net, const Vector& params, MlpWork& work, const ConstBatch& x,
                  const Matrix& dz, Vector* grad, Matrix* dx, int dx_row0 = 0, int dx_rows = -1);

// Same, from dy, the gradient w.r.t. the output (post-activation). `scratch` holds dz.
void backward(const Mlp& net, const Vector& params, MlpWork& work, const ConstBatch& x,
              const Matrix& dy, Matrix& scratch, Vector* grad, Matrix* dx, int dx_row0 = 0,
              int dx_rows = -1);

// Single-sample forward for acting in the environment (no allocation after construction).
class MlpRunner {
 public:
  explicit MlpRunner(const Mlp& net);
  void run(const float* in, float* out);

 private:
  const Mlp* net_;
  std::vector<Vector> buf_;
};

}  // namespace swarm::trainer
