// The project's random number generator. Its output is defined here, not by the C++
// library, so the same seed gives the same episode on every build and platform:
// SplitMix64 seeds xoshiro256**; doubles take the top 53 bits; normals use Box-Muller.
#pragma once

#include <cstdint>

namespace swarm::world {

// SplitMix64 (Steele, Lea, Flood 2014): advances x and returns the next output. The one
// definition, also used by policy::make_actor for weight initialisation.
inline std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0) { reseed(seed); }

  void reseed(std::uint64_t seed) {
    std::uint64_t x = seed;
    for (auto& word : s_) word = splitmix64(x);
    has_spare_ = false;
  }

  std::uint64_t next_u64() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // Uniform in [0, 1).
  double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [0, n), 0 < n < 2^53 (from the 53-bit uniform; bias below n/2^53).
  std::uint64_t below(std::uint64_t n) {
    const auto k = static_cast<std::uint64_t>(uniform() * static_cast<double>(n));
    return k < n ? k : n - 1;
  }
  double normal();  // standard normal, defined in rng.cpp

  // The whole generator state, so a checkpoint can continue a stream exactly.
  struct Snapshot {
    std::uint64_t s[4];
    bool has_spare;
    double spare;
  };
  Snapshot snapshot() const { return {{s_[0], s_[1], s_[2], s_[3]}, has_spare_, spare_}; }
  void restore(const Snapshot& x) {
    for (int i = 0; i < 4; ++i) s_[i] = x.s[i];
    has_spare_ = x.has_spare;
    spare_ = x.spare;
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

  std::uint64_t s_[4] = {};
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace swarm::world
