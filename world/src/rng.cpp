#include "swarm/world/rng.hpp"

#include <cmath>

namespace swarm::world {

// Box-Muller on two uniforms; the second normal is kept for the next call. 1 - u keeps
// the logarithm's argument in (0, 1].
double Rng::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  constexpr double kTwoPi = 6.283185307179586476925286766559;
  const double r = std::sqrt(-2.0 * std::log(1.0 - uniform()));
  const double theta = kTwoPi * uniform();
  spare_ = r * std::sin(theta);
  has_spare_ = true;
  return r * std::cos(theta);
}

}  // namespace swarm::world
