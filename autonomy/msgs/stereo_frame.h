#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <opencv2/core/mat.hpp>

namespace lander::msgs {

// pinhole intrinsics of a rectified camera, in pixels; square pixels have fx == fy.
struct CameraIntrinsics {
  int width = 0;    // px
  int height = 0;   // px
  double fx = 0.0;  // px
  double fy = 0.0;  // px
  double cx = 0.0;  // px, principal point column
  double cy = 0.0;  // px, principal point row

  // square pixels for a vertical field of view of fovy_deg spanning the image edge to edge (as a
  // mujoco camera draws it, DESIGN.md): f = (H/2) / tan(fovy/2), principal point at the centre of
  // the pixel grid ((W-1)/2, (H-1)/2)
  static CameraIntrinsics FromFovy(int width, int height, double fovy_deg) {
    CameraIntrinsics k;
    k.width = width;
    k.height = height;
    k.fy = 0.5 * height / std::tan(0.5 * fovy_deg * M_PI / 180.0);
    k.fx = k.fy;
    k.cx = 0.5 * (width - 1);
    k.cy = 0.5 * (height - 1);
    return k;
  }
};

// one synchronised, rectified stereo pair from the downward camera.
// C is the left camera's OpenCV optical frame (x right, y down, z along the optical axis);
// the right camera sits at +baseline along x_C.
struct StereoFrame {
  double t = 0.0;  // s, sim time of capture

  cv::Mat left;   // CV_8UC3 (BGR) or CV_8UC1, rows top-down
  cv::Mat right;  // same type and size as left

  // planar depth along z_C of the left camera (m), CV_32F, NaN where invalid; may be empty
  cv::Mat depth;

  CameraIntrinsics intrinsics;  // of both cameras (rectified pair)
  double baseline = 0.0;        // m, distance between the optical centres along x_C

  // pose of the left camera in the body frame: p_B = T_B_C * p_C
  Eigen::Isometry3d T_B_C = Eigen::Isometry3d::Identity();
};

}  // namespace lander::msgs
