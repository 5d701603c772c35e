#pragma once

#include <Eigen/Geometry>
#include <string>

#include "autonomy/msgs/attitude_thrust_setpoint.h"
#include "sim/mixer.h"

namespace lander::sim {

// gains of the vehicle's own attitude and rate loops (the stand-in for the DJI N1 autopilot).
struct FlightControllerOptions {
  // rad/s of rate demand per rad of attitude error, about x (roll), y (pitch), z (yaw)
  Eigen::Vector3d attitude_gain{7.0, 7.0, 3.0};
  // rad/s^2 of angular acceleration demand per rad/s of rate error
  Eigen::Vector3d rate_gain{25.0, 25.0, 8.0};
  // rad/s^2 per rad of integrated rate error; trims a centre-of-mass offset or a bent arm
  Eigen::Vector3d rate_integral_gain{5.0, 5.0, 4.0};
  // rad/s^2, bound on the integral term's contribution (anti-windup)
  double rate_integral_limit = 5.0;
  // rad/s, bound on the rate demand from the attitude loop
  Eigen::Vector3d max_rate{3.8, 3.8, 1.6};

  std::string Validate() const;
};

// attitude and rate loops plus the mixer, run at the physics rate. a pure control law: it sees
// only the setpoint and the vehicle's own attitude and gyro, never the simulator.
class FlightController {
 public:
  FlightController(const FlightControllerOptions& options, const VehicleOptions& vehicle);

  // takes effect at the next Update and holds until the next setpoint
  void SetSetpoint(const msgs::AttitudeThrustSetpoint& setpoint);
  const msgs::AttitudeThrustSetpoint& setpoint() const { return setpoint_; }

  // one control cycle of dt seconds: rotor thrust commands (N) from attitude q_W_B and
  // gyro rate omega_B (rad/s)
  MixResult Update(double dt, const Eigen::Quaterniond& q_W_B, const Eigen::Vector3d& omega_B);

  // rad/s, the rate demand of the attitude loop, for a given attitude and desired attitude
  Eigen::Vector3d AttitudeLoop(const Eigen::Quaterniond& q_W_B,
                               const Eigen::Quaterniond& q_W_B_desired) const;

 private:
  FlightControllerOptions options_;
  Eigen::Vector3d inertia_;
  Mixer mixer_;
  msgs::AttitudeThrustSetpoint setpoint_;
  Eigen::Vector3d rate_integral_ = Eigen::Vector3d::Zero();  // rad/s^2
  MixResult last_mix_;
};

}  // namespace lander::sim
