#include "sim/sim_options.h"

#include <cmath>

#include "core/validation.h"

namespace lander::sim {
std::string SimOptions::Validate() const {
  if (!IsPositive(physics_rate)) return FieldError("physics_rate", physics_rate, "must be > 0");
  if (max_contacts < 1) return FieldError("max_contacts", max_contacts, "must be >= 1");
  if (!IsPositive(setpoint_rate) || setpoint_rate > 100.0) {
    return FieldError("setpoint_rate", setpoint_rate,
                      "must be in (0, 100]: the flight controller accepts up to 100 Hz");
  }
  if (!start.p_W.allFinite()) return FieldError("start.p_W", start.p_W.norm(), "must be finite");
  if (!std::isfinite(start.yaw)) return FieldError("start.yaw", start.yaw, "must be finite");
  const std::pair<const char*, std::string> parts[] = {
      {"vehicle", vehicle.Validate()},
      {"camera", camera.Validate()},
      {"flight_controller", flight_controller.Validate()},
      {"imu", imu.Validate()},
      {"baro", baro.Validate()},
      {"gps", gps.Validate()},
      {"mag", mag.Validate()},
      {"battery", battery.Validate()},
      {"link", link.Validate()},
      {"wind", wind.Validate()}};
  for (const auto& [prefix, error] : parts) {
    if (!error.empty()) return Nested(prefix, error);
  }
  // a sensor faster than physics would silently fire at the physics rate instead
  const std::pair<const char*, double> rates[] = {{"setpoint_rate", setpoint_rate},
                                                  {"imu.rate", imu.rate},
                                                  {"baro.rate", baro.rate},
                                                  {"gps.rate", gps.rate},
                                                  {"battery.rate", battery.rate},
                                                  {"link.rate", link.rate},
                                                  {"mag.rate", mag.rate}};
  for (const auto& [field, rate] : rates) {
    if (rate > physics_rate) return FieldError(field, rate, "must not exceed physics_rate");
  }
  if (camera.drop >= vehicle.gear_height - vehicle.foot_radius) {
    return FieldError("camera.drop", camera.drop, "must keep the cameras above the feet");
  }
  return "";
}

}  // namespace lander::sim
