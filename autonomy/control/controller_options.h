#pragma once

#include <string>

#include "autonomy/control/disturbance_observer.h"
#include "autonomy/control/mpc_options.h"
#include "autonomy/control/touchdown_detector.h"

namespace lander::control {

// the end of a landing: a slow final descent onto the site, touchdown, motor cut.
struct LandingOptions {
  double final_descent_height = 1.0;  // m, feet above the site where the final descent begins
  // m, and only this close to the site horizontally (not while taking off from elsewhere)
  double capture_radius = 0.5;
  double final_descent_speed = 0.4;  // m/s, sink speed of the final descent, and its hard bound
  // m/s^2, above the final descent the sink speed is bounded by sqrt(v_f^2 + 2 a (h - h_f)), so
  // the vehicle arrives at h_f no faster than v_f
  double approach_deceleration = 1.0;
  double gear_height = 0.25;  // m, body origin above the bottom of the feet
  TouchdownOptions touchdown;

  std::string Validate() const;
};

// everything the position controller needs.
struct ControllerOptions {
  double mass = 2.4;  // kg, the vehicle with battery
  MpcOptions mpc;
  DisturbanceObserverOptions disturbance;
  LandingOptions landing;

  // "" when valid, else the first offending field with its path, e.g. "mpc.max_tilt = 2: ..."
  std::string Validate() const;
};

}  // namespace lander::control
