#pragma once

#include <Eigen/Geometry>
#include <deque>
#include <string>

#include "autonomy/msgs/attitude_thrust_setpoint.h"
#include "autonomy/msgs/imu_sample.h"
#include "autonomy/msgs/mag_sample.h"
#include "sim/attitude_filter.h"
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
  // the autopilot's own attitude estimate from its own imu and the compass
  AttitudeFilterOptions attitude_filter;

  std::string Validate() const;
};

// attitude and rate loops plus the mixer, run at the physics rate on the autopilot's own imu
// through its attitude filter: it sees the setpoint and its sensors, never the simulator's truth.
class FlightController {
 public:
  // throws std::invalid_argument on invalid options
  FlightController(const FlightControllerOptions& options, const VehicleOptions& vehicle);

  // takes effect at the first Update at or after setpoint.t (the time it reaches the autopilot)
  // and holds until the next; setpoints arrive in time order
  void SetSetpoint(const msgs::AttitudeThrustSetpoint& setpoint);
  // the setpoint in force
  const msgs::AttitudeThrustSetpoint& setpoint() const { return setpoint_; }

  // the autopilot's sensors: its imu feeds the filter and the rate loop, the compass the heading
  void OnImu(const msgs::ImuSample& imu) { filter_.Update(imu); }
  void OnMag(const msgs::MagSample& mag) { filter_.OnMag(mag); }
  AttitudeFilter& filter() { return filter_; }
  const AttitudeFilter& filter() const { return filter_; }

  // one control cycle of dt seconds at sim time t: rotor thrust commands (N) from the setpoint
  // in force and the filter's attitude and bias-corrected rate
  MixResult Update(double t, double dt);

  // rad/s, the rate demand of the attitude loop, for a given attitude and desired attitude
  Eigen::Vector3d AttitudeLoop(const Eigen::Quaterniond& q_W_B,
                               const Eigen::Quaterniond& q_W_B_desired) const;
  // the rate loop alone: rotor thrusts (N) for a rate demand (rad/s) at the measured rate
  // omega_B (rad/s) and collective thrust (N); integrates its trim over dt
  MixResult RateLoop(double dt, const Eigen::Vector3d& rate_desired, const Eigen::Vector3d& omega_B,
                     double thrust);

 private:
  FlightControllerOptions options_;
  Eigen::Vector3d inertia_;
  Mixer mixer_;
  AttitudeFilter filter_;
  msgs::AttitudeThrustSetpoint setpoint_;
  std::deque<msgs::AttitudeThrustSetpoint> pending_;         // sent, not yet arrived
  Eigen::Vector3d rate_integral_ = Eigen::Vector3d::Zero();  // rad/s^2
  MixResult last_mix_;
};

}  // namespace lander::sim
