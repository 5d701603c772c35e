#pragma once

#include <Eigen/Core>

namespace lander::msgs {

// one inertial measurement, as a strapdown IMU at the body origin reports it.
struct ImuSample {
  double t = 0.0;  // s, sim time of the measurement

  // specific force in B (m/s^2): acceleration minus gravity, so at rest it reads +g along z_B
  Eigen::Vector3d specific_force_B = Eigen::Vector3d::Zero();

  // angular rate of B relative to W, expressed in B (rad/s)
  Eigen::Vector3d angular_rate_B = Eigen::Vector3d::Zero();
};

}  // namespace lander::msgs
