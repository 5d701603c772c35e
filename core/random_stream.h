#pragma once

#include <cstdint>
#include <random>
#include <string_view>

namespace lander {

// one named stream of random numbers derived from the scenario seed. every component that needs
// randomness owns its own stream, so adding draws to one never shifts the numbers of another, and
// the same (seed, name) always gives the same sequence. no wall-clock seeds anywhere.
class RandomStream {
 public:
  RandomStream(uint64_t seed, std::string_view name) : engine_(Mix(seed, name)) {}

  // standard normal draw
  double Gaussian() { return normal_(engine_); }
  // uniform draw in [0, 1)
  double Uniform() { return uniform_(engine_); }
  // 64 uniform bits, e.g. to seed a faster generator for bulk draws
  uint64_t Bits() { return engine_(); }

 private:
  // fnv-1a over the name, then splitmix64 over (seed ^ hash): close seeds and similar names
  // still give unrelated engine states
  static uint64_t Mix(uint64_t seed, std::string_view name) {
    uint64_t h = 1469598103934665603ull;
    for (char c : name) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
    uint64_t z = seed ^ h;
    z += 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }

  std::mt19937_64 engine_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
};

}  // namespace lander
