#pragma once

#include <cmath>

#include "sim/random_stream.h"

namespace lander::worlds {

// the draws the generators need, on top of sim::RandomStream's uniform and gaussian
inline double Between(sim::RandomStream& rng, double lo, double hi) {
  return lo + (hi - lo) * rng.Uniform();
}
inline int IntBetween(sim::RandomStream& rng, int lo, int hi) {  // inclusive
  return lo + static_cast<int>(std::floor(rng.Uniform() * (hi - lo + 1)));
}
inline bool Chance(sim::RandomStream& rng, double p) { return rng.Uniform() < p; }
inline double LogBetween(sim::RandomStream& rng, double lo, double hi) {
  return std::exp(Between(rng, std::log(lo), std::log(hi)));
}

}  // namespace lander::worlds
