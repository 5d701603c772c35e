#include "sim/vehicle_options.h"

#include <algorithm>
#include <cmath>

#include "core/validation.h"

namespace lander::sim {

std::string VehicleOptions::Validate() const {
  if (!IsPositive(mass)) return FieldError("mass", mass, "must be > 0");
  if (!IsPositive(arm_length)) return FieldError("arm_length", arm_length, "must be > 0");
  if (std::string e = CheckEach("inertia", inertia, IsPositive, "must be > 0"); !e.empty())
    return e;
  // principal moments of a rigid body obey the triangle inequality
  if (inertia[0] + inertia[1] < inertia[2] || inertia[1] + inertia[2] < inertia[0] ||
      inertia[0] + inertia[2] < inertia[1]) {
    return FieldError("inertia[2]", inertia[2],
                      "principal moments must obey the triangle inequality");
  }
  if (!IsNonNegative(thrust_min)) return FieldError("thrust_min", thrust_min, "must be >= 0");
  if (!IsPositive(thrust_max) || thrust_max <= thrust_min) {
    return FieldError("thrust_max", thrust_max, "must be > thrust_min");
  }
  if (4.0 * thrust_max <= mass * kGravity) {
    return FieldError("thrust_max", thrust_max, "four rotors must lift more than the weight");
  }
  if (4.0 * thrust_min >= mass * kGravity) {
    return FieldError("thrust_min", thrust_min,
                      "idle thrust of four rotors must be below the weight");
  }
  if (!IsPositive(motor_time_constant)) {
    return FieldError("motor_time_constant", motor_time_constant, "must be > 0");
  }
  if (!IsNonNegative(yaw_moment_coefficient)) {
    return FieldError("yaw_moment_coefficient", yaw_moment_coefficient, "must be >= 0");
  }
  if (!IsPositive(rotor_radius)) return FieldError("rotor_radius", rotor_radius, "must be > 0");
  if (!IsNonNegative(drag_linear)) return FieldError("drag_linear", drag_linear, "must be >= 0");
  if (!IsNonNegative(drag_quadratic)) {
    return FieldError("drag_quadratic", drag_quadratic, "must be >= 0");
  }
  if (!IsPositive(foot_radius)) return FieldError("foot_radius", foot_radius, "must be > 0");
  if (!IsPositive(gear_height) || gear_height <= 0.05 + foot_radius) {
    return FieldError("gear_height", gear_height, "must exceed 0.05 m (body) + foot_radius");
  }
  if (!IsPositive(gear_half_span)) {
    return FieldError("gear_half_span", gear_half_span, "must be > 0");
  }
  if (!IsPositive(foot_friction)) return FieldError("foot_friction", foot_friction, "must be > 0");
  return "";
}

double VehicleOptions::FootprintRadius() const {
  return std::max(arm_length + rotor_radius, std::sqrt(2.0) * gear_half_span + foot_radius);
}

double VehicleOptions::HoverThrustPerRotor() const { return mass * kGravity / 4.0; }

}  // namespace lander::sim
