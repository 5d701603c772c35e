#include "sim/sensors/gps_model.h"

#include <algorithm>
#include <stdexcept>

#include "core/validation.h"

namespace lander::sim {

std::string GpsOptions::Validate() const {
  if (!IsPositive(rate)) return FieldError("rate", rate, "must be > 0");
  if (!IsNonNegative(sigma_horizontal)) {
    return FieldError("sigma_horizontal", sigma_horizontal, "must be >= 0");
  }
  if (!IsNonNegative(sigma_vertical)) {
    return FieldError("sigma_vertical", sigma_vertical, "must be >= 0");
  }
  return ValidateWindows("dropouts", dropouts);
}

GpsModel::GpsModel(const GpsOptions& options, uint64_t seed)
    : options_(options), random_(seed, "gps") {
  ValidOrThrow(options_, "GpsOptions");
}

msgs::GpsFix GpsModel::Measure(double t, const Eigen::Vector3d& p_W_true) {
  // draw the noise even inside a dropout: then adding or moving a dropout window leaves every
  // fix outside it unchanged, so runs that differ only in dropouts stay comparable fix by fix
  Eigen::Vector3d noise;
  noise.x() = options_.sigma_horizontal * random_.Gaussian();
  noise.y() = options_.sigma_horizontal * random_.Gaussian();
  noise.z() = options_.sigma_vertical * random_.Gaussian();

  msgs::GpsFix fix;
  fix.t = t;
  fix.sigma_horizontal = options_.sigma_horizontal;
  fix.sigma_vertical = options_.sigma_vertical;
  fix.valid = std::none_of(options_.dropouts.begin(), options_.dropouts.end(),
                           [t](const TimeWindow& w) { return w.Contains(t); });
  if (fix.valid) fix.p_W = p_W_true + noise;
  return fix;
}

}  // namespace lander::sim
