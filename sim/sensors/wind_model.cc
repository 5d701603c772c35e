#include "sim/sensors/wind_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/validation.h"

namespace lander::sim {

std::string WindOptions::Validate() const {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(steady_W[i])) {
      return FieldError("steady_W[" + std::to_string(i) + "]", steady_W[i], "must be finite");
    }
  }
  if (!IsNonNegative(gust_intensity)) {
    return FieldError("gust_intensity", gust_intensity, "must be >= 0");
  }
  if (!IsPositive(gust_time_constant)) {
    return FieldError("gust_time_constant", gust_time_constant, "must be > 0");
  }
  return "";
}

WindModel::WindModel(const WindOptions& options, uint64_t seed)
    : options_(options), random_(seed, "wind") {
  ValidOrThrow(options_, "WindOptions");
  gust_sigma_ = options_.gust_intensity * options_.steady_W.norm();
  // start stationary, so the gust statistics do not depend on how long the run has been going
  for (int i = 0; i < 3; ++i) gust_W_[i] = gust_sigma_ * random_.Gaussian();
}

Eigen::Vector3d WindModel::Step(double dt) {
  // exact discretisation of the ornstein-uhlenbeck process: the stationary variance is kept
  // for any dt, so the physics step size does not change the gust strength. a negative dt
  // would make 1 - a^2 negative; treat it as no time passing
  const double a = std::exp(-std::max(0.0, dt) / options_.gust_time_constant);
  const double innovation_sigma = gust_sigma_ * std::sqrt(1.0 - a * a);
  for (int i = 0; i < 3; ++i) gust_W_[i] = a * gust_W_[i] + innovation_sigma * random_.Gaussian();
  return velocity_W();
}

}  // namespace lander::sim
