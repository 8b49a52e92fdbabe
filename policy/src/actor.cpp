// The actor network: forward pass, validation and a seeded initialiser.
#include "swarm/policy/actor.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "swarm/policy/model_set.hpp"
#include "swarm/world/rng.hpp"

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

// Weights from world::splitmix64 (defined by the project, so the same seed gives the same
// actor everywhere).
float uniform(std::uint64_t& state, float lo, float hi) {
  const double u = static_cast<double>(world::splitmix64(state) >> 11) * 0x1.0p-53;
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

namespace {

// What one candidate example does to the network: its outputs, and which weights it
// exercises (a weight exercises when its input is non-zero and its unit is on: ReLU units
// with a positive pre-activation, every unit of other layers), in layer order.
struct Probe {
  std::vector<float> input;
  std::vector<float> output;
  float saturation = 0.0f;      // max |output|
  std::vector<std::uint64_t> exercised;  // one bit per weight and bias
};

void set_bit(std::vector<std::uint64_t>& bits, std::size_t& n, bool on) {
  if (n % 64 == 0) bits.push_back(0);
  if (on) bits.back() |= std::uint64_t{1} << (n % 64);
  ++n;
}

Probe probe(const Actor& actor, std::vector<float> input) {
  Probe pr;
  Eigen::VectorXf x = Eigen::Map<const Eigen::VectorXf>(input.data(), input.size());
  std::size_t n = 0;
  for (const Layer& l : actor.layers) {
    Eigen::VectorXf y = l.w * x + l.b;
    for (Eigen::Index r = 0; r < y.size(); ++r) {
      const bool on = l.act != Activation::kRelu || y(r) > 0.0f;
      for (Eigen::Index c = 0; c < x.size(); ++c) set_bit(pr.exercised, n, on && x(c) != 0.0f);
      set_bit(pr.exercised, n, on);  // the bias
    }
    apply(l.act, y);
    x = std::move(y);
  }
  pr.output.assign(x.data(), x.data() + x.size());
  pr.saturation = x.size() > 0 ? x.cwiseAbs().maxCoeff() : 0.0f;
  if (!std::isfinite(pr.saturation)) pr.saturation = INFINITY;
  pr.input = std::move(input);
  return pr;
}

constexpr float kUnsaturated = 0.9f;  // |tanh| below this: slope 1 - y^2 above 0.19

// For an output that every candidate leaves saturated, but with both signs among them:
// bisects between a negative and a positive candidate for an input where it is near 0.
void add_crossings(const Actor& actor, std::vector<Probe>& pool, int per_output) {
  const std::size_t outs = pool.empty() ? 0 : pool.front().output.size();
  for (std::size_t j = 0; j < outs; ++j) {
    std::vector<std::size_t> neg, pos;
    bool unsaturated = false;
    for (std::size_t c = 0; c < pool.size(); ++c) {
      const float y = pool[c].output[j];
      if (!std::isfinite(y)) continue;
      unsaturated = unsaturated || std::fabs(y) < kUnsaturated;
      (y < 0.0f ? neg : pos).push_back(c);
    }
    if (unsaturated) continue;
    for (int k = 0; k < per_output && !neg.empty() && !pos.empty(); ++k) {
      std::vector<float> lo = pool[neg[k % neg.size()]].input;
      std::vector<float> hi = pool[pos[(k / neg.size() + k) % pos.size()]].input;
      Probe mid;
      for (int it = 0; it < 40; ++it) {
        std::vector<float> m(lo.size());
        for (std::size_t i = 0; i < m.size(); ++i) m[i] = 0.5f * (lo[i] + hi[i]);
        mid = probe(actor, m);
        if (!std::isfinite(mid.output[j])) break;
        if (std::fabs(mid.output[j]) < 0.5f) break;
        (mid.output[j] < 0.0f ? lo : hi) = m;
      }
      if (!mid.input.empty() && std::isfinite(mid.saturation)) pool.push_back(std::move(mid));
    }
  }
}

}  // namespace

void choose_examples(Actor& actor, const std::vector<float>& candidates, int count,
                     std::uint64_t seed) {
  const std::size_t d = static_cast<std::size_t>(actor.meta.obs_dim);
  if (d == 0 || candidates.size() % d != 0) {
    throw ModelError("choose_examples: candidates are not a multiple of obs_dim floats");
  }
  if (count < 1 || count > kMaxExamples) {
    throw ModelError("choose_examples: count not in [1, 64]");
  }
  // The candidates, scaled copies of them, and uniform inputs on their range.
  float range = 1.0f;
  for (float x : candidates) {
    if (std::isfinite(x)) range = std::max(range, std::fabs(x));
  }
  std::vector<Probe> pool;
  for (std::size_t k = 0; k < candidates.size() / d; ++k) {
    for (float scale : {1.0f, 0.5f, 0.25f, 0.1f}) {
      std::vector<float> in(candidates.begin() + k * d, candidates.begin() + (k + 1) * d);
      for (float& x : in) x *= scale;
      pool.push_back(probe(actor, std::move(in)));
    }
  }
  std::uint64_t state = seed ^ 0x5eed5eed5eedULL;
  for (int k = 0; k < 16 * count; ++k) {
    const float scale = range * (k % 4 == 0 ? 3.0f : k % 4 == 1 ? 1.0f : k % 4 == 2 ? 0.3f : 0.1f);
    std::vector<float> in(d);
    for (float& x : in) x = uniform(state, -scale, scale);
    pool.push_back(probe(actor, std::move(in)));
  }
  add_crossings(actor, pool, count);
  // Greedy: unsaturated first, then the most weights not yet exercised, then the least
  // saturated.
  std::vector<std::uint64_t> covered(pool.empty() ? 0 : pool.front().exercised.size(), 0);
  std::vector<float> inputs;
  for (int k = 0; k < count && !pool.empty(); ++k) {
    std::size_t best = 0;
    long best_new = -1;
    bool best_ok = false;
    for (std::size_t c = 0; c < pool.size(); ++c) {
      const Probe& pr = pool[c];
      if (!std::isfinite(pr.saturation)) continue;
      long fresh = 0;
      for (std::size_t u = 0; u < covered.size(); ++u) {
        fresh += __builtin_popcountll(pr.exercised[u] & ~covered[u]);
      }
      const bool ok = pr.saturation < kUnsaturated;
      const bool better = ok != best_ok ? ok
                          : fresh != best_new ? fresh > best_new
                                              : pr.saturation < pool[best].saturation;
      if (best_new < 0 || better) {
        best = c;
        best_new = fresh;
        best_ok = ok;
      }
    }
    if (best_new < 0) break;  // only non-finite candidates left
    for (std::size_t u = 0; u < covered.size(); ++u) covered[u] |= pool[best].exercised[u];
    inputs.insert(inputs.end(), pool[best].input.begin(), pool[best].input.end());
    pool.erase(pool.begin() + static_cast<std::ptrdiff_t>(best));
  }
  if (inputs.empty()) throw ModelError("choose_examples: no candidate gives finite outputs");
  actor.meta.example_input = inputs;
  actor.meta.example_output.clear();
  for (std::size_t k = 0; k < inputs.size() / d; ++k) {
    const std::vector<float> one(inputs.begin() + k * d, inputs.begin() + (k + 1) * d);
    const std::vector<float> out = forward(actor, one);
    actor.meta.example_output.insert(actor.meta.example_output.end(), out.begin(), out.end());
  }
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
  choose_examples(actor, input, kDefaultExamples, seed);
  return actor;
}

void validate_actor(const Actor& actor, const std::string& what) {
  const ActorMeta& m = actor.meta;
  if (m.mission != "navigate" && m.mission != "roundup") {
    fail(what, "unknown mission '" + m.mission + "' (expected navigate or roundup)");
  }
  if (m.role != "uav" && m.role != "pursuer" && m.role != "target" && m.role != kSharedRole) {
    fail(what, "unknown role '" + m.role + "' (expected uav, pursuer, target or shared)");
  }
  if (m.role == kSharedRole && m.mission != "navigate") {
    fail(what, "role shared is for mission navigate, not " + m.mission);
  }
  // Its mission_config says which observation it was trained on; obs_dim must be its size.
  if (m.role == kSharedRole) (void)shared_observation(m, what);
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
  const std::size_t obs = static_cast<std::size_t>(m.obs_dim);
  const std::size_t act = static_cast<std::size_t>(m.act_dim);
  const std::size_t k_count = m.example_input.size() / obs;
  if (k_count < 1 || k_count > static_cast<std::size_t>(kMaxExamples) ||
      m.example_input.size() != k_count * obs || m.example_output.size() != k_count * act) {
    fail(what, "examples: " + std::to_string(m.example_input.size()) + " input and " +
                   std::to_string(m.example_output.size()) +
                   " output floats are not K x obs_dim and K x act_dim with K in [1, 64]");
  }
  for (float x : m.example_input) {
    if (!std::isfinite(x)) fail(what, "example input is not finite");
  }
  for (std::size_t k = 0; k < k_count; ++k) {
    const std::vector<float> in(m.example_input.begin() + k * obs,
                                m.example_input.begin() + (k + 1) * obs);
    const std::vector<float> out = forward(actor, in);
    for (std::size_t i = 0; i < out.size(); ++i) {
      const float expected = m.example_output[k * act + i];
      if (!std::isfinite(out[i]) || !(std::fabs(out[i] - expected) <= kExampleTolerance)) {
        std::ostringstream os;
        os.precision(9);
        os << "example output not reproduced: example " << k << " output " << i << " is "
           << out[i] << ", the file expects " << expected << " (tolerance 1e-5)";
        fail(what, os.str());
      }
    }
  }
}

}  // namespace swarm::policy
