#pragma once

#include <Eigen/Geometry>

namespace lander::control {

// a thrust direction and magnitude for the flight controller.
struct AttitudeThrust {
  Eigen::Quaterniond q_W_B = Eigen::Quaterniond::Identity();  // desired attitude, B into W
  Eigen::Vector3d force_W = Eigen::Vector3d::Zero();  // N, desired thrust vector (after the clamp)
  double tilt = 0.0;                                  // rad, of z_B from z_W
};

// differential flatness of the quadrotor: an acceleration a_W of the body (m/s^2, gravity not
// included) needs the thrust vector m (a_W + g z_W); z_B points along it and x_B is turned to
// `yaw` (rad, x_B from east, CCW) about it. the tilt is clamped to max_tilt (rad) by shortening
// the horizontal part, so no setpoint ever leaves the limit, and the vertical part is kept at
// least min_lift (a share of the weight) so the direction is defined.
AttitudeThrust AccelerationToAttitude(const Eigen::Vector3d& a_W, double yaw, double mass,
                                      double gravity, double max_tilt, double min_lift = 0.1);

// rad, angle between z_B and z_W
double Tilt(const Eigen::Quaterniond& q_W_B);

// rad, heading of x_B projected onto the horizontal plane (from east, CCW)
double Yaw(const Eigen::Quaterniond& q_W_B);

}  // namespace lander::control
