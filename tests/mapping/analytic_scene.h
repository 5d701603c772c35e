// analytic scenes for the mapping tests: a ground plane, boxes and spheres with known colours,
// and the exact depth and colour images a pinhole camera sees of them.
#pragma once

#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "autonomy/msgs/stereo_frame.h"

namespace lander::mapping {

struct AnalyticScene {
  bool ground = true;                      // the plane z = 0
  cv::Vec3b ground_bgr_west{0, 0, 255};    // where x < 0 (red)
  cv::Vec3b ground_bgr_east{0, 255, 0};    // where x >= 0 (green)
  std::vector<Eigen::AlignedBox3d> boxes;  // solid boxes
  cv::Vec3b box_bgr{255, 0, 0};            // blue
  std::vector<Eigen::Vector4d> spheres;    // centre x, y, z and radius (m)
  cv::Vec3b sphere_bgr{0, 200, 255};       // orange

  // distance from p to the nearest surface, inside or outside a solid (m)
  double Distance(const Eigen::Vector3d& p_W) const;
  // the first hit along o + t d (d unit) with t > 0 and its colour; false when none
  bool Cast(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double* t, cv::Vec3b* bgr) const;
};

struct Frame {
  cv::Mat depth;  // CV_32F planar depth, NaN where the ray hits nothing
  cv::Mat left;   // CV_8UC3 bgr
};

// exact planar depth and colour at pose T_W_C
Frame Render(const AnalyticScene& scene, const msgs::CameraIntrinsics& K,
             const Eigen::Isometry3d& T_W_C);

// a camera at eye looking at target, image rows down along -z_W as far as possible
// (opencv optical frame: x right, y down, z forward)
Eigen::Isometry3d LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target);

}  // namespace lander::mapping
