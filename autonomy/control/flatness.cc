#include "autonomy/control/flatness.h"

#include <algorithm>
#include <cmath>

namespace lander::control {

AttitudeThrust AccelerationToAttitude(const Eigen::Vector3d& a_W, double yaw, double mass,
                                      double gravity, double max_tilt, double min_lift) {
  Eigen::Vector3d force_W = mass * (a_W + gravity * Eigen::Vector3d::UnitZ());
  force_W.z() = std::max(force_W.z(), min_lift * mass * gravity);
  const double max_horizontal = force_W.z() * std::tan(max_tilt);
  const double horizontal = force_W.head<2>().norm();
  if (horizontal > max_horizontal) force_W.head<2>() *= max_horizontal / horizontal;

  const Eigen::Vector3d z_B = force_W.normalized();
  const Eigen::Vector3d heading(std::cos(yaw), std::sin(yaw), 0.0);
  const Eigen::Vector3d y_B = z_B.cross(heading).normalized();  // tilt < 90 deg: never parallel
  Eigen::Matrix3d R_W_B;
  R_W_B << y_B.cross(z_B), y_B, z_B;

  AttitudeThrust out;
  out.q_W_B = Eigen::Quaterniond(R_W_B).normalized();
  out.force_W = force_W;
  out.tilt = std::acos(std::clamp(z_B.z(), -1.0, 1.0));
  return out;
}

double Tilt(const Eigen::Quaterniond& q_W_B) {
  return std::acos(std::clamp((q_W_B.normalized() * Eigen::Vector3d::UnitZ()).z(), -1.0, 1.0));
}

double Yaw(const Eigen::Quaterniond& q_W_B) {
  const Eigen::Vector3d x_B = q_W_B.normalized() * Eigen::Vector3d::UnitX();
  return std::atan2(x_B.y(), x_B.x());
}

}  // namespace lander::control
