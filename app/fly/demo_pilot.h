#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "autonomy/msgs/attitude_thrust_setpoint.h"
#include "sim/simulator.h"

namespace lander::fly {

// gains of the demo pilot. a stand-in until the estimator and MPC exist: it flies on ground
// truth, which no real pilot has, so it lives in sim/ and never in autonomy/.
struct DemoPilotOptions {
  double position_gain = 4.0;   // (m/s^2)/m
  double velocity_gain = 4.0;   // (m/s^2)/(m/s); with position_gain: critically damped at 2 rad/s
  double integral_gain = 1.0;   // (m/s^2)/(m s); trims drag, wind and thrust lag
  double integral_limit = 2.0;  // m/s^2, bound on the integral term
  double max_tilt = 0.44;       // rad (25°), bound on the commanded tilt
  double cruise_speed = 2.0;    // m/s, speed of the reference point toward the next waypoint
  double acceptance_radius = 0.3;  // m, a waypoint is reached within this distance

  std::string Validate() const;
};

// flies through waypoints in order and holds the last one: position PID on ground truth, then
// differential flatness maps the acceleration demand to attitude and collective thrust.
class DemoPilot {
 public:
  DemoPilot(const DemoPilotOptions& options, double mass, std::vector<Eigen::Vector3d> waypoints_W,
            double yaw);

  // the setpoint for the next control period of dt seconds
  msgs::AttitudeThrustSetpoint Update(double dt, const sim::VehicleTruth& truth);

  const std::vector<Eigen::Vector3d>& waypoints() const { return waypoints_; }
  // s, when each waypoint was reached; NaN for those not (yet) reached
  const std::vector<double>& reached_at() const { return reached_at_; }

 private:
  DemoPilotOptions options_;
  double mass_;
  double yaw_;
  std::vector<Eigen::Vector3d> waypoints_;
  std::vector<double> reached_at_;
  size_t target_ = 0;  // index of the waypoint flown to
  bool has_reference_ = false;
  Eigen::Vector3d p_ref_W_;  // moving reference point
  Eigen::Vector3d integral_W_ = Eigen::Vector3d::Zero();
};

}  // namespace lander::fly
