#include "swarm/trainer/mlp.hpp"

#include <cmath>
#include <stdexcept>

namespace swarm::trainer {

Mlp::Mlp(int in, const std::vector<int>& hidden, int out, Activation out_act) : out_act_(out_act) {
  sizes_.push_back(in);
  for (int h : hidden) sizes_.push_back(h);
  sizes_.push_back(out);
  Eigen::Index total = 0;
  for (std::size_t l = 0; l + 1 < sizes_.size(); ++l) {
    if (sizes_[l] <= 0 || sizes_[l + 1] <= 0) throw std::invalid_argument("Mlp: layer sizes must be > 0");
    offsets_.push_back(total);
    total += static_cast<Eigen::Index>(sizes_[l + 1]) * (sizes_[l] + 1);
  }
  params_ = Vector::Zero(total);
}

Eigen::Map<Matrix> Mlp::w(Vector& flat, int l) const {
  return {flat.data() + offsets_[l], sizes_[l + 1], sizes_[l]};
}
Eigen::Map<const Matrix> Mlp::w(const Vector& flat, int l) const {
  return {flat.data() + offsets_[l], sizes_[l + 1], sizes_[l]};
}
Eigen::Map<Vector> Mlp::b(Vector& flat, int l) const {
  return {flat.data() + offsets_[l] + static_cast<Eigen::Index>(sizes_[l + 1]) * sizes_[l], sizes_[l + 1]};
}
Eigen::Map<const Vector> Mlp::b(const Vector& flat, int l) const {
  return {flat.data() + offsets_[l] + static_cast<Eigen::Index>(sizes_[l + 1]) * sizes_[l], sizes_[l + 1]};
}

void Mlp::init(world::Rng& rng) {
  for (int l = 0; l < num_layers(); ++l) {
    const double limit = std::sqrt(6.0 / (sizes_[l] + sizes_[l + 1]));
    auto wl = w(params_, l);
    for (Eigen::Index j = 0; j < wl.cols(); ++j)
      for (Eigen::Index i = 0; i < wl.rows(); ++i) wl(i, j) = static_cast<float>(rng.uniform(-limit, limit));
    b(params_, l).setZero();
  }
}

std::vector<policy::Layer> Mlp::to_layers() const {
  std::vector<policy::Layer> layers;
  for (int l = 0; l < num_layers(); ++l) layers.push_back({w(params_, l), b(params_, l), act(l)});
  return layers;
}

void MlpWork::resize(const Mlp& net, int batch_size) {
  batch = batch_size;
  const int n = net.num_layers();
  a.resize(n);
  delta.resize(n);
  for (int l = 0; l < n; ++l) {
    a[l].resize(net.width(l + 1), batch_size);
    delta[l].resize(net.width(l + 1), batch_size);
  }
  z_out.resize(net.out_dim(), batch_size);
  ones = Vector::Ones(batch_size);
}

void forward(const Mlp& net, const Vector& params, MlpWork& work, const ConstBatch& x) {
  const int n = net.num_layers();
  for (int l = 0; l < n; ++l) {
    Matrix& a = work.a[l];
    if (l == 0) {
      a.noalias() = net.w(params, l) * x;
    } else {
      a.noalias() = net.w(params, l) * work.a[l - 1];
    }
    a.colwise() += net.b(params, l);
    switch (net.act(l)) {
      case Activation::kRelu:
        if (l + 1 == n) work.z_out = a;
        a = a.cwiseMax(0.0f);
        break;
      case Activation::kTanh:
        work.z_out = a;
        a = a.array().tanh();
        break;
      case Activation::kLinear:
        if (l + 1 == n) work.z_out = a;
        break;
    }
  }
}

void backward_pre(const Mlp& net, const Vector& params, MlpWork& work, const ConstBatch& x,
                  const Matrix& dz, Vector* grad, Matrix* dx, int dx_row0, int dx_rows) {
  const int n = net.num_layers();
  for (int l = n - 1; l >= 0; --l) {
    const Matrix& d = (l == n - 1) ? dz : work.delta[l];
    if (grad != nullptr) {
      auto gw = net.w(*grad, l);
      if (l == 0) {
        gw.noalias() += d * x.transpose();
      } else {
        gw.noalias() += d * work.a[l - 1].transpose();
      }
      // Bias gradient = row sums, as a GEMV with a ones vector (rowwise().sum() of a
      // column-major matrix walks it with a stride and was 15% of a learning round).
      net.b(*grad, l).noalias() += d * work.ones;
    }
    if (l > 0) {
      Matrix& prev = work.delta[l - 1];
      prev.noalias() = net.w(params, l).transpose() * d;
      // Hidden layers are ReLU: the derivative is 1 where the output was positive.
      // (A plain loop: GCC turns it into compare+and; Eigen's select() stayed scalar with
      // a branch per element.)
      const float* act = work.a[l - 1].data();
      float* g = prev.data();
      for (Eigen::Index k = 0, n_el = prev.size(); k < n_el; ++k) g[k] = act[k] > 0.0f ? g[k] : 0.0f;
    } else if (dx != nullptr) {
      const auto w0 = net.w(params, 0);
      if (dx_rows < 0) {
        dx->noalias() = w0.transpose() * d;
      } else {
        dx->noalias() = w0.middleCols(dx_row0, dx_rows).transpose() * d;
      }
    }
  }
}

void backward(const Mlp& net, const Vector& params, MlpWork& work, const ConstBatch& x,
              const Matrix& dy, Matrix& scratch, Vector* grad, Matrix* dx, int dx_row0, int dx_rows) {
  const Matrix& out = work.out();
  switch (net.act(net.num_layers() - 1)) {
    case Activation::kLinear:
      scratch = dy;
      break;
    case Activation::kTanh:
      scratch = dy.array() * (1.0f - out.array().square());
      break;
    case Activation::kRelu:
      scratch = (out.array() > 0.0f).select(dy, 0.0f);
      break;
  }
  backward_pre(net, params, work, x, scratch, grad, dx, dx_row0, dx_rows);
}

MlpRunner::MlpRunner(const Mlp& net) : net_(&net) {
  for (int l = 0; l < net.num_layers(); ++l) buf_.emplace_back(net.width(l + 1));
}

void MlpRunner::run(const float* in, float* out) {
  const Mlp& net = *net_;
  const int n = net.num_layers();
  for (int l = 0; l < n; ++l) {
    Vector& y = buf_[l];
    if (l == 0) {
      y.noalias() = net.w(net.params(), 0) * Eigen::Map<const Vector>(in, net.in_dim());
    } else {
      y.noalias() = net.w(net.params(), l) * buf_[l - 1];
    }
    y += net.b(net.params(), l);
    switch (net.act(l)) {
      case Activation::kRelu: y = y.cwiseMax(0.0f); break;
      case Activation::kTanh: y = y.array().tanh(); break;
      case Activation::kLinear: break;
    }
  }
  Eigen::Map<Vector>(out, net.out_dim()) = buf_.back();
}

}  // namespace swarm::trainer
