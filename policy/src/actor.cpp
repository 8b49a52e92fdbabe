// The actor network: forward pass, validation and a seeded initialiser.
#include "swarm/policy/actor.hpp"

#include <cmath>
#include <sstream>

namespace swarm::policy {
namespace {

// Tolerance for reproducing the stored example output: float32 results differ between
// builds (SIMD width, FMA) by a few ulps, far below this.
constexpr float kExampleTolerance = 1e-5f;

void apply(Activation act, Eigen::VectorXf& x) {
  switch (act) {
    case Activation::kLinear:
      break;
    case Activation::kRelu:
      x = x.cwiseMax(0.0f);
      break;
    case Activation::kTanh:
      x = x.array().tanh();
      break;
  }
}

bool is_known(Activation a) {
  return a == Activation::kLinear || a == Activation::kRelu || a == Activation::kTanh;
}

[[noreturn]] void fail(const std::string& what, const std::string& problem) {
  throw ModelError(what + ": " + problem);
}

// SplitMix64: enough for weight initialisation, and defined here so the same seed gives
// the same actor everywhere.
std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
float uniform(std::uint64_t& state, float lo, float hi) {
  const double u = static_cast<double>(splitmix64(state) >> 11) * 0x1.0p-53;
  return static_cast<float>(lo + (hi - lo) * u);
}

}  // namespace

const char* to_string(Activation a) {
  switch (a) {
    case Activation::kLinear:
      return "linear";
    case Activation::kRelu:
      return "relu";
    case Activation::kTanh:
      return "tanh";
  }
  return "unknown";
}

ActorRunner::ActorRunner(const Actor& actor)
    : layers_(actor.layers), obs_dim_(actor.meta.obs_dim), act_dim_(actor.meta.act_dim) {
  if (layers_.empty()) throw ModelError("ActorRunner: actor has no layers");
  if (layers_.front().in_dim() != obs_dim_ || layers_.back().out_dim() != act_dim_) {
    throw ModelError("ActorRunner: layer dims do not match obs_dim/act_dim");
  }
  buffers_.reserve(layers_.size() + 1);
  buffers_.emplace_back(Eigen::VectorXf::Zero(obs_dim_));
  for (const Layer& l : layers_) buffers_.emplace_back(Eigen::VectorXf::Zero(l.out_dim()));
}

void ActorRunner::run(const float* obs, float* act) {
  buffers_[0] = Eigen::Map<const Eigen::VectorXf>(obs, obs_dim_);
  for (std::size_t i = 0; i < layers_.size(); ++i) {
    const Layer& l = layers_[i];
    Eigen::VectorXf& out = buffers_[i + 1];
    // noalias: the product is written straight into the preallocated buffer.
    out.noalias() = l.w * buffers_[i];
    out += l.b;
    apply(l.act, out);
  }
  Eigen::Map<Eigen::VectorXf>(act, act_dim_) = buffers_.back();
}

std::vector<float> forward(const Actor& actor, const std::vector<float>& obs) {
  Eigen::VectorXf x = Eigen::Map<const Eigen::VectorXf>(obs.data(), obs.size());
  for (const Layer& l : actor.layers) {
    Eigen::VectorXf y = l.w * x + l.b;
    apply(l.act, y);
    x = std::move(y);
  }
  return std::vector<float>(x.data(), x.data() + x.size());
}

void set_example(Actor& actor, const std::vector<float>& input) {
  if (static_cast<int>(input.size()) != actor.meta.obs_dim) {
    throw ModelError("set_example: input has " + std::to_string(input.size()) +
                     " floats, obs_dim is " + std::to_string(actor.meta.obs_dim));
  }
  actor.meta.example_input = input;
  actor.meta.example_output = forward(actor, input);
}

Actor make_actor(ActorMeta meta, const std::vector<int>& hidden, std::uint64_t seed) {
  Actor actor;
  actor.meta = std::move(meta);
  std::vector<int> dims{actor.meta.obs_dim};
  dims.insert(dims.end(), hidden.begin(), hidden.end());
  dims.push_back(actor.meta.act_dim);
  for (int d : dims) {
    if (d < 1 || d > kMaxLayerDim) throw ModelError("make_actor: layer size out of range");
  }
  std::uint64_t state = seed;
  for (std::size_t i = 0; i + 1 < dims.size(); ++i) {
    Layer l;
    const float bound = 1.0f / std::sqrt(static_cast<float>(dims[i]));
    l.w.resize(dims[i + 1], dims[i]);
    l.b.resize(dims[i + 1]);
    for (Eigen::Index c = 0; c < l.w.cols(); ++c) {
      for (Eigen::Index r = 0; r < l.w.rows(); ++r) l.w(r, c) = uniform(state, -bound, bound);
    }
    for (Eigen::Index r = 0; r < l.b.size(); ++r) l.b(r) = uniform(state, -bound, bound);
    l.act = (i + 2 == dims.size()) ? Activation::kTanh : Activation::kRelu;
    actor.layers.push_back(std::move(l));
  }
  std::vector<float> input(static_cast<std::size_t>(actor.meta.obs_dim));
  for (float& x : input) x = uniform(state, -1.0f, 1.0f);
  set_example(actor, input);
  return actor;
}

void validate_actor(const Actor& actor, const std::string& what) {
  const ActorMeta& m = actor.meta;
  if (m.mission != "navigate" && m.mission != "roundup") {
    fail(what, "unknown mission '" + m.mission + "' (expected navigate or roundup)");
  }
  if (m.role != "uav" && m.role != "pursuer" && m.role != "target") {
    fail(what, "unknown role '" + m.role + "' (expected uav, pursuer or target)");
  }
  if (m.num_agents < 1 || m.agent_index < 0 || m.agent_index >= m.num_agents) {
    fail(what, "agent index " + std::to_string(m.agent_index) +
                   " not in [0, num_agents=" + std::to_string(m.num_agents) + ")");
  }
  if (m.obs_dim < 1 || m.obs_dim > kMaxLayerDim || m.act_dim < 1 || m.act_dim > kMaxLayerDim) {
    fail(what, "obs_dim " + std::to_string(m.obs_dim) + " or act_dim " + std::to_string(m.act_dim) +
                   " out of range [1, 4096]");
  }
  if (actor.layers.empty() || actor.layers.size() > static_cast<std::size_t>(kMaxLayers)) {
    fail(what, "number of layers " + std::to_string(actor.layers.size()) + " not in [1, 64]");
  }
  int prev = m.obs_dim;
  for (std::size_t i = 0; i < actor.layers.size(); ++i) {
    const Layer& l = actor.layers[i];
    const std::string name = "layer " + std::to_string(i);
    if (l.in_dim() != prev) {
      fail(what, "layer dims do not chain: " + name + " takes " + std::to_string(l.in_dim()) +
                     " inputs, previous size is " + std::to_string(prev) +
                     (i == 0 ? " (obs_dim)" : ""));
    }
    if (l.out_dim() < 1 || l.out_dim() > kMaxLayerDim || l.b.size() != l.w.rows()) {
      fail(what, name + " has bad output size or bias size");
    }
    if (!is_known(l.act)) fail(what, name + " has an unknown activation");
    if (!l.w.allFinite() || !l.b.allFinite()) fail(what, name + " has non-finite weights");
    prev = l.out_dim();
  }
  if (prev != m.act_dim) {
    fail(what, "layer dims do not chain: last layer gives " + std::to_string(prev) +
                   " outputs, act_dim is " + std::to_string(m.act_dim));
  }
  if (static_cast<int>(m.example_input.size()) != m.obs_dim ||
      static_cast<int>(m.example_output.size()) != m.act_dim) {
    fail(what, "example input/output sizes do not match obs_dim/act_dim");
  }
  for (float x : m.example_input) {
    if (!std::isfinite(x)) fail(what, "example input is not finite");
  }
  const std::vector<float> out = forward(actor, m.example_input);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const float expected = m.example_output[i];
    if (!std::isfinite(out[i]) || !(std::fabs(out[i] - expected) <= kExampleTolerance)) {
      std::ostringstream os;
      os.precision(9);
      os << "example output not reproduced: output " << i << " is " << out[i]
         << ", the file expects " << expected << " (tolerance 1e-5)";
      fail(what, os.str());
    }
  }
}

}  // namespace swarm::policy
