#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "autonomy/msgs/baro_sample.h"
#include "core/random_stream.h"

namespace lander::sim {

struct BaroOptions {
  double rate = 50.0;                // Hz, sample rate
  double noise_sigma = 0.10;         // m, 1-sigma white noise per sample
  double drift_random_walk = 0.005;  // m/sqrt(s), random walk of the offset (weather, heating)

  // "" when valid, else the first offending field
  std::string Validate() const;
};

// a barometric altimeter: truth + slowly drifting offset + white noise.
class BaroModel {
 public:
  // throws std::invalid_argument if the options are invalid
  BaroModel(const BaroOptions& options, uint64_t seed);

  // one sample at sim time t; the drift steps by the time since the previous sample
  msgs::BaroSample Measure(double t, double true_altitude_m);

  double drift() const { return drift_; }  // m, present offset, for tests and scoring
  const BaroOptions& options() const { return options_; }

 private:
  BaroOptions options_;
  RandomStream random_;
  double drift_ = 0.0;            // m, starts at zero: the baro is zeroed at launch
  std::optional<double> last_t_;  // s, time of the previous sample; none before the first
};

}  // namespace lander::sim
