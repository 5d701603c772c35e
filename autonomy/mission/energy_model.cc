#include "autonomy/mission/energy_model.h"

#include <algorithm>
#include <cmath>

#include "core/validation.h"

namespace lander::mission {

std::string EnergyModelOptions::Validate() const {
  if (!IsPositive(hover_power)) return FieldError("hover_power", hover_power, "must be > 0");
  if (!IsPositive(cruise_speed)) return FieldError("cruise_speed", cruise_speed, "must be > 0");
  if (!IsPositive(vertical_speed)) {
    return FieldError("vertical_speed", vertical_speed, "must be > 0");
  }
  if (!IsPositive(mass)) return FieldError("mass", mass, "must be > 0");
  if (!IsPositive(climb_efficiency) || climb_efficiency > 1.0) {
    return FieldError("climb_efficiency", climb_efficiency, "must be in (0, 1]");
  }
  if (!IsPositive(gravity)) return FieldError("gravity", gravity, "must be > 0");
  return "";
}

double EnergyToReach(const EnergyModelOptions& options, double power_W, const Eigen::Vector3d& p_W,
                     const Eigen::Vector3d& site_W) {
  const double horizontal = (site_W - p_W).head<2>().norm();
  const double dz = site_W.z() - p_W.z();
  const double flight_time =
      horizontal / options.cruise_speed + std::abs(dz) / options.vertical_speed;
  const double climb =
      std::max(0.0, dz) * options.mass * options.gravity / options.climb_efficiency;
  return power_W * flight_time + climb;
}

}  // namespace lander::mission
