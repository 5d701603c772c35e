#include "autonomy/control/controller_options.h"

#include "core/validation.h"

namespace lander::control {

std::string LandingOptions::Validate() const {
  if (!IsPositive(final_descent_height)) {
    return FieldError("final_descent_height", final_descent_height, "must be > 0");
  }
  if (!IsPositive(capture_radius)) {
    return FieldError("capture_radius", capture_radius, "must be > 0");
  }
  if (!IsPositive(final_descent_speed)) {
    return FieldError("final_descent_speed", final_descent_speed, "must be > 0");
  }
  if (!IsPositive(approach_deceleration)) {
    return FieldError("approach_deceleration", approach_deceleration, "must be > 0");
  }
  if (!IsNonNegative(gear_height)) return FieldError("gear_height", gear_height, "must be >= 0");
  if (std::string error = touchdown.Validate(); !error.empty()) return "touchdown." + error;
  return "";
}

std::string ControllerOptions::Validate() const {
  if (!IsPositive(mass)) return FieldError("mass", mass, "must be > 0");
  if (std::string error = mpc.Validate(); !error.empty()) return "mpc." + error;
  if (std::string error = disturbance.Validate(); !error.empty()) return "disturbance." + error;
  if (std::string error = landing.Validate(); !error.empty()) return "landing." + error;
  if (landing.final_descent_speed > mpc.max_sink_speed) {
    return FieldError("landing.final_descent_speed", landing.final_descent_speed,
                      "must be <= mpc.max_sink_speed");
  }
  return "";
}

}  // namespace lander::control
