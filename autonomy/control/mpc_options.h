#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace lander::control {

// the position MPC: prediction model, cost weights, limits and solver settings. per-axis
// vectors are (x east, y north, z up) in W.
struct MpcOptions {
  double step = 0.05;  // s, prediction step of the linear model
  // prediction steps per input block (move blocking): the commanded acceleration is held over
  // each block. the horizon is step * sum = 1.5 s with 10 decision blocks per axis
  std::vector<int> block_lengths{1, 1, 2, 2, 3, 3, 4, 4, 5, 5};
  // s, first-order lag from commanded to achieved acceleration per axis (attitude loop for x, y;
  // motors for z); 0 makes the model a pure double integrator
  Eigen::Vector3d time_constant{0.15, 0.15, 0.05};

  // cost: sum over prediction steps of the weighted squared errors
  Eigen::Vector3d position_weight{20.0, 20.0, 30.0};           // 1/m^2, per step
  Eigen::Vector3d velocity_weight{2.0, 2.0, 4.0};              // 1/(m/s)^2, per step
  Eigen::Vector3d terminal_position_weight{40.0, 40.0, 60.0};  // 1/m^2, extra on the last step
  // 1/(m/s^2)^2 per step, on the command's deviation from the reference feed-forward
  Eigen::Vector3d acceleration_weight{0.2, 0.2, 0.2};
  // 1/(m/s^2)^2, on the change of command between consecutive blocks (and from the last cycle)
  Eigen::Vector3d acceleration_rate_weight{1.0, 1.0, 1.0};

  // limits, hard constraints of every solve
  double max_tilt = 0.4363;                  // rad (25 deg), of the commanded thrust from z_W
  double max_horizontal_acceleration = 4.0;  // m/s^2, norm of the commanded x, y acceleration
  double max_climb_acceleration = 4.0;       // m/s^2, commanded upward acceleration
  double max_descent_acceleration = 4.0;     // m/s^2, commanded downward acceleration (< g)
  double max_horizontal_speed = 5.0;         // m/s, norm of the predicted x, y velocity
  double max_climb_speed = 2.0;              // m/s
  double max_sink_speed = 1.5;               // m/s
  // sides of the polygons that stand in for the norm bounds (tilt, horizontal acceleration and
  // speed); the polygons are inscribed, so the true bounds always hold
  int polygon_sides = 12;

  // solver (nlopt LD_SLSQP)
  int max_evaluations = 60;            // bound on objective evaluations per solve
  double tolerance = 1e-6;             // relative change of the decision vector at which it stops
  double constraint_tolerance = 1e-6;  // m/s or m/s^2, accepted constraint violation

  double gravity = 9.81;  // m/s^2

  // "" when valid, else the first offending field and its rule
  std::string Validate() const;

  int HorizonSteps() const;                                 // sum of block_lengths
  double Horizon() const { return step * HorizonSteps(); }  // s
};

}  // namespace lander::control
