#pragma once

#include <Eigen/Geometry>

namespace lander::estimation {

// [v]x: the matrix of the cross product, [v]x w = v x w
inline Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

// the rotation by a rotation vector (axis times angle, rad)
inline Eigen::Quaterniond ExpQuat(const Eigen::Vector3d& theta) {
  const double angle = theta.norm();
  if (angle < 1e-12)
    return Eigen::Quaterniond(1.0, 0.5 * theta.x(), 0.5 * theta.y(), 0.5 * theta.z()).normalized();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, theta / angle));
}

// the rotation vector of a rotation, angle in [0, pi]
inline Eigen::Vector3d LogQuat(const Eigen::Quaterniond& q) {
  Eigen::Quaterniond c = q.normalized();
  if (c.w() < 0.0) c.coeffs() *= -1.0;  // the shorter way round
  const double s = c.vec().norm();
  if (s < 1e-12) return 2.0 * c.vec();
  return 2.0 * std::atan2(s, c.w()) * c.vec() / s;
}

}  // namespace lander::estimation
