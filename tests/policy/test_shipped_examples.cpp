// The shipped models' examples catch edited weights (issue 21, item 14): single weights of
// every layer of every file under models/ changed (sign flipped, doubled), the checksum
// recomputed so that only the examples can catch the change; the reader must refuse most.
// The figure printed (caught of tried) is the one docs/model-format.md quotes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "swarm/policy/actor.hpp"
#include "swarm/world/rng.hpp"

namespace swarm::policy {
namespace {

const char* const kShipped[] = {
    "navigate/agent0.actor",  "navigate/agent1.actor",  "navigate/agent2.actor",
    "navigate1/agent0.actor", "navigate6/agent0.actor", "navigate6/agent1.actor",
    "navigate6/agent2.actor", "navigate6/agent3.actor", "navigate6/agent4.actor",
    "navigate6/agent5.actor", "roundup/agent0.actor",   "roundup/agent1.actor",
    "roundup/agent2.actor",   "roundup/agent3.actor"};

constexpr int kWeightsPerLayer = 20;  // single weights edited per layer and file (biases included)

void reseal(std::vector<std::uint8_t>& b) {
  const std::uint64_t h = fnv1a64(b.data(), b.size() - 8);
  for (int i = 0; i < 8; ++i) b[b.size() - 8 + i] = static_cast<std::uint8_t>(h >> (8 * i));
}

struct Tally {
  std::size_t caught = 0;
  std::size_t tried = 0;
  std::size_t observable = 0;  // edits that change an output by more than 1e-5 on some probe
};

// Inputs that show whether an edit changes what the actor computes at all: the file's
// examples and 1024 seeded uniform inputs on 3, 1, 0.3 and 0.1 times the examples' range,
// one per column. A trained actor has ReLU units that no input turns on (in models/navigate
// most of the second hidden layer); an edit of their weights changes no output, so no
// example can catch it. Those edits are counted apart.
Eigen::MatrixXf probes(const ActorMeta& m) {
  const Eigen::Index d = m.obs_dim;
  const Eigen::Index k = static_cast<Eigen::Index>(m.num_examples());
  float range = 1.0f;
  for (float x : m.example_input) range = std::max(range, std::fabs(x));
  Eigen::MatrixXf p(d, k + 1024);
  p.leftCols(k) = Eigen::Map<const Eigen::MatrixXf>(m.example_input.data(), d, k);
  std::uint64_t state = 5;
  for (Eigen::Index c = k; c < p.cols(); ++c) {
    const float scale = range * (c % 4 == 0 ? 3.0f : c % 4 == 1 ? 1.0f : c % 4 == 2 ? 0.3f : 0.1f);
    for (Eigen::Index r = 0; r < d; ++r) {
      const double u = static_cast<double>(world::splitmix64(state) >> 11) * 0x1.0p-53;
      p(r, c) = static_cast<float>(scale * (2.0 * u - 1.0));
    }
  }
  return p;
}

// Layers `from`.. applied to x (one input per column).
Eigen::MatrixXf run_from(const Actor& a, std::size_t from, Eigen::MatrixXf x) {
  for (std::size_t i = from; i < a.layers.size(); ++i) {
    const Layer& l = a.layers[i];
    Eigen::MatrixXf y = l.w * x;
    y.colwise() += l.b;
    if (l.act == Activation::kRelu) y = y.cwiseMax(0.0f);
    if (l.act == Activation::kTanh) y = y.array().tanh();
    x = std::move(y);
  }
  return x;
}

TEST(ShippedModelExamples, CatchSingleWeightEdits) {
  std::vector<Tally> per_layer;
  std::map<std::string, Tally> per_folder;
  Tally all;
  for (const char* name : kShipped) {
    const std::string path = std::string(SWARM_SOURCE_DIR "/models/") + name;
    Tally& folder = per_folder[std::string(name).substr(0, std::string(name).find('/'))];
    const std::vector<std::uint8_t> good = read_model_file(path);
    const Actor a = decode_actor(good, path);
    // The weights are the file's last floats before the checksum (docs/model-format.md,
    // field 19): per layer out x in weights (row-major), then out biases.
    std::size_t params = 0;
    for (const Layer& l : a.layers) params += static_cast<std::size_t>(l.w.size() + l.b.size());
    std::size_t at = good.size() - 8 - 4 * params;
    per_layer.resize(std::max(per_layer.size(), a.layers.size()));
    const Eigen::MatrixXf probe = probes(a.meta);
    std::vector<Eigen::MatrixXf> inputs{probe};  // inputs[i]: what layer i takes
    for (std::size_t li = 0; li < a.layers.size(); ++li) {
      Actor first = a;
      first.layers.resize(li + 1);
      inputs.push_back(run_from(first, li, inputs.back()));
    }
    const Eigen::MatrixXf out = inputs.back();
    std::uint64_t state = 21;  // the same picks on every run
    for (std::size_t li = 0; li < a.layers.size(); ++li) {
      const Layer& layer = a.layers[li];
      const std::size_t n = static_cast<std::size_t>(layer.w.size() + layer.b.size());
      for (int k = 0; k < kWeightsPerLayer; ++k) {
        const std::size_t index = world::splitmix64(state) % n;  // row-major weights, then biases
        const std::size_t off = at + 4 * index;
        float w = 0.0f;
        std::memcpy(&w, good.data() + off, 4);
        for (const float edited : {-w, 2.0f * w}) {
          Actor changed = a;
          Layer& cl = changed.layers[li];
          const Eigen::Index cols = cl.w.cols();
          const Eigen::Index i = static_cast<Eigen::Index>(index);
          (i < cl.w.size() ? cl.w(i / cols, i % cols) : cl.b(i - cl.w.size())) = edited;
          const bool observable =
              (run_from(changed, li, inputs[li]) - out).cwiseAbs().maxCoeff() > 1e-5f;
          std::vector<std::uint8_t> bad = good;
          std::memcpy(bad.data() + off, &edited, 4);
          reseal(bad);
          bool refused = false;
          try {
            decode_actor(bad, "edited.actor");
          } catch (const ModelError& e) {
            refused = std::strstr(e.what(), "example output not reproduced") != nullptr;
            EXPECT_TRUE(refused) << path << ": refused for another reason: " << e.what();
          }
          // The examples are among the probes: an edit they catch changes a probe's output
          // (else the file's weight layout is not the one assumed here).
          EXPECT_TRUE(observable || !refused) << path << ": layer " << li << " weight " << index;
          for (Tally* t : {&per_layer[li], &all, &folder}) {
            t->caught += refused;
            ++t->tried;
            t->observable += observable;
          }
        }
      }
      at += 4 * n;
    }
  }
  auto line = [](const char* what, const Tally& t) {
    std::printf(
        "  %-16s caught %4zu of %4zu edits; of the %4zu that change an output on some probe, "
        "%4zu\n",
        what, t.caught, t.tried, t.observable, t.caught);
  };
  std::printf(
      "shipped models (%zu files), single weights edited (sign flipped, doubled), checksum "
      "recomputed:\n",
      sizeof kShipped / sizeof kShipped[0]);
  line("all", all);
  for (std::size_t li = 0; li < per_layer.size(); ++li)
    line(("layer " + std::to_string(li)).c_str(), per_layer[li]);
  for (const auto& [dir, t] : per_folder) line(("models/" + dir).c_str(), t);
  // The examples catch most of the edits that change what the actor computes, in every
  // layer (what they cannot catch: docs/model-format.md).
  EXPECT_GT(all.caught * 100, all.observable * 95);
  for (std::size_t li = 0; li < per_layer.size(); ++li) {
    EXPECT_GT(per_layer[li].caught * 100, per_layer[li].observable * 90) << "layer " << li;
  }
  // And most of all the edits tried.
  EXPECT_GT(all.caught * 2, all.tried);
}

}  // namespace
}  // namespace swarm::policy
