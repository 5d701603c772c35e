#pragma once

#include <cmath>

#include "core/random_stream.h"

namespace lander::worlds {

// the draws the generators need, on top of RandomStream's uniform and gaussian
inline double Between(RandomStream& rng, double lo, double hi) {
  return lo + (hi - lo) * rng.Uniform();
}
inline int IntBetween(RandomStream& rng, int lo, int hi) {  // inclusive
  return lo + static_cast<int>(std::floor(rng.Uniform() * (hi - lo + 1)));
}
inline bool Chance(RandomStream& rng, double p) { return rng.Uniform() < p; }
inline double LogBetween(RandomStream& rng, double lo, double hi) {
  return std::exp(Between(rng, std::log(lo), std::log(hi)));
}

}  // namespace lander::worlds
