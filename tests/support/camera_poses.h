// camera poses the tests look from (OpenCV optical frame: x right, y down, z forward), and the
// pinhole back-projection that checks what they saw
#pragma once

#include <Eigen/Geometry>

#include "autonomy/msgs/stereo_frame.h"

namespace lander::test_support {

// T_W_C of a camera at p_W looking straight down (180 deg about x: x_C east, y_C south), then
// rolled by roll_deg about the world x axis (the vehicle banking)
Eigen::Isometry3d LookingDown(const Eigen::Vector3d& p_W, double roll_deg = 0.0);

// a camera at eye looking at target, image rows down along -z_W as far as possible
Eigen::Isometry3d LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target);

// the world point of pixel (u, v) with planar depth d
Eigen::Vector3d PixelToWorld(const msgs::CameraIntrinsics& k, const Eigen::Isometry3d& T_W_C,
                             double u, double v, double d);

}  // namespace lander::test_support
