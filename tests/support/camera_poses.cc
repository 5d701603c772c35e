#include "tests/support/camera_poses.h"

#include <cmath>

namespace lander::test_support {

Eigen::Isometry3d LookingDown(const Eigen::Vector3d& p_W, double roll_deg) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = p_W;
  T.linear() = (Eigen::AngleAxisd(roll_deg * M_PI / 180.0, Eigen::Vector3d::UnitX()) *
                Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return T;
}

Eigen::Isometry3d LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - eye).normalized();
  // image down along -z_W, unless looking straight down: then along -y_W
  Eigen::Vector3d down = -Eigen::Vector3d::UnitZ();
  if (std::abs(z.dot(down)) > 0.99) down = -Eigen::Vector3d::UnitY();
  const Eigen::Vector3d y = (down - down.dot(z) * z).normalized();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = y.cross(z);
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = eye;
  return T;
}

Eigen::Vector3d PixelToWorld(const msgs::CameraIntrinsics& k, const Eigen::Isometry3d& T_W_C,
                             double u, double v, double d) {
  return T_W_C * Eigen::Vector3d((u - k.cx) / k.fx * d, (v - k.cy) / k.fy * d, d);
}

}  // namespace lander::test_support
