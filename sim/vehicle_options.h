#pragma once

#include <Eigen/Core>
#include <string>

namespace lander::sim {

// the airframe: a DJI Matrice-100-class quadrotor in X layout (paper, section IV).
// rotor order and spin follow PX4's quad-X: 0 front-right CCW, 1 rear-left CCW,
// 2 front-left CW, 3 rear-right CW, so same-spin rotors sit on the diagonals.
struct VehicleOptions {
  double mass = 2.4;          // kg, with battery
  double arm_length = 0.325;  // m, body centre to rotor axis (650 mm wheelbase)
  // kg m^2, principal moments about the FLU body axes x, y, z
  Eigen::Vector3d inertia{0.035, 0.035, 0.065};

  double thrust_min = 0.5;                // N per rotor while armed (idle); motors off gives 0
  double thrust_max = 15.0;               // N per rotor; ~2.5 thrust-to-weight at 2.4 kg
  double motor_time_constant = 0.05;      // s, first-order lag from command to thrust
  double yaw_moment_coefficient = 0.016;  // m, rotor reaction torque per newton of thrust
  double rotor_radius = 0.165;            // m, 13-inch propellers (crash geometry, rotor power)

  // translational drag against the air-relative velocity: F = -(linear + quadratic |v|) v
  double drag_linear = 0.30;     // N/(m/s)
  double drag_quadratic = 0.08;  // N/(m/s)^2

  // landing gear: four feet at (±gear_half_span, ±gear_half_span) below the body
  double gear_height = 0.25;     // m, body origin above the bottom of the feet
  double gear_half_span = 0.20;  // m
  double foot_radius = 0.02;     // m
  double foot_friction = 1.0;    // sliding friction coefficient of the feet

  // "" when valid, else the first offending field and why
  std::string Validate() const;

  double HoverThrustPerRotor() const;  // N, m g / 4
  // m, radius of the disc the airframe covers seen from above: the rotor tips
  // (arm_length + rotor_radius) or the feet (gear_half_span on both axes), whichever reach farther.
  // the grader's footprint: ground truth is judged under it, never under an autonomy option
  double FootprintRadius() const;
};

constexpr double kGravity = 9.81;  // m/s^2, magnitude of gravity in W (MJCF uses the same)

}  // namespace lander::sim
