#include "sim/sensors/baro_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/validation.h"

namespace lander::sim {

std::string BaroOptions::Validate() const {
  if (!IsPositive(rate)) return FieldError("rate", rate, "must be > 0");
  if (!IsNonNegative(noise_sigma)) return FieldError("noise_sigma", noise_sigma, "must be >= 0");
  if (!IsNonNegative(drift_random_walk)) {
    return FieldError("drift_random_walk", drift_random_walk, "must be >= 0");
  }
  return "";
}

BaroModel::BaroModel(const BaroOptions& options, uint64_t seed)
    : options_(options), random_(seed, "baro") {
  ValidOrThrow(options_, "BaroOptions");
}

msgs::BaroSample BaroModel::Measure(double t, double true_altitude_m) {
  if (last_t_) {
    // a repeated or out-of-order time stamp must not make sqrt(dt) NaN
    const double dt = std::max(0.0, t - *last_t_);
    drift_ += options_.drift_random_walk * std::sqrt(dt) * random_.Gaussian();
  }
  last_t_ = t;

  msgs::BaroSample sample;
  sample.t = t;
  sample.altitude = true_altitude_m + drift_ + options_.noise_sigma * random_.Gaussian();
  return sample;
}

}  // namespace lander::sim
