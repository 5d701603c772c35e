#pragma once

// a textured ground plane z = 0 seen by an ideal rectified stereo pair: each pixel's ray is
// intersected with the plane and the texture sampled there (bilinear), so the images are exact
// perspective views of a known scene.
#include <Eigen/Geometry>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "autonomy/msgs/stereo_frame.h"
#include "core/random_stream.h"

namespace lander::estimation::testing {

class TexturedGround {
 public:
  explicit TexturedGround(bool textured) {
    constexpr int kSize = 2400;  // texels over 48 m: 2 cm each
    texture_ = cv::Mat(kSize, kSize, CV_8UC1, cv::Scalar(128));
    if (!textured) return;
    RandomStream random(42, "texture");
    cv::Mat noise(kSize, kSize, CV_32F);
    for (int r = 0; r < kSize; ++r) {
      for (int c = 0; c < kSize; ++c) noise.at<float>(r, c) = static_cast<float>(random.Gaussian());
    }
    // blobs of a few texels to a few decimetres, like gravel and rubble seen from 10 m
    cv::Mat fine, coarse;
    cv::GaussianBlur(noise, fine, cv::Size(0, 0), 1.5);
    cv::GaussianBlur(noise, coarse, cv::Size(0, 0), 6.0);
    cv::Mat mixed = fine / 0.19 + coarse / 0.05;
    cv::normalize(mixed, mixed, 0, 255, cv::NORM_MINMAX);
    mixed.convertTo(texture_, CV_8UC1);
  }

  // the image and, when depth is given, the planar depth (m) of each pixel
  cv::Mat View(const msgs::CameraIntrinsics& K, const Eigen::Isometry3d& T_W_C,
               cv::Mat* depth = nullptr) const {
    cv::Mat map_x(K.height, K.width, CV_32F), map_y(K.height, K.width, CV_32F);
    if (depth != nullptr) depth->create(K.height, K.width, CV_32F);
    for (int v = 0; v < K.height; ++v) {
      for (int u = 0; u < K.width; ++u) {
        const Eigen::Vector3d ray_W =
            T_W_C.linear() * Eigen::Vector3d((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0);
        // the ray's z_C is 1: its parameter t is the planar depth
        const double t = -T_W_C.translation().z() / ray_W.z();
        if (depth != nullptr) depth->at<float>(v, u) = static_cast<float>(t);
        const Eigen::Vector3d p = T_W_C.translation() + t * ray_W;
        map_x.at<float>(v, u) = static_cast<float>((p.x() + 24.0) / 0.02);
        map_y.at<float>(v, u) = static_cast<float>((p.y() + 24.0) / 0.02);
      }
    }
    cv::Mat image;
    cv::remap(texture_, image, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_REFLECT);
    return image;
  }

  // the pair and the left depth seen from a left camera at T_W_C; the right one sits at
  // +baseline along x_C
  msgs::StereoFrame Frame(double t, const Eigen::Isometry3d& T_W_C, const Eigen::Isometry3d& T_B_C,
                          double baseline = 0.12) const {
    msgs::StereoFrame frame;
    frame.t = t;
    frame.intrinsics = Intrinsics();
    frame.baseline = baseline;
    frame.T_B_C = T_B_C;
    Eigen::Isometry3d T_C_Cright = Eigen::Isometry3d::Identity();
    T_C_Cright.translation() = Eigen::Vector3d(baseline, 0, 0);
    frame.left = View(frame.intrinsics, T_W_C, &frame.depth);
    frame.right = View(frame.intrinsics, T_W_C * T_C_Cright);
    return frame;
  }

  // 640 x 480 with a 60 degree vertical field of view, like the simulated camera
  static msgs::CameraIntrinsics Intrinsics() {
    msgs::CameraIntrinsics K;
    K.width = 640;
    K.height = 480;
    K.fx = K.fy = 240.0 / std::tan(30.0 * M_PI / 180.0);
    K.cx = 319.5;
    K.cy = 239.5;
    return K;
  }

 private:
  cv::Mat texture_;
};

// the downward camera's optical frame in B: x_C = -y_B, y_C = -x_B, z_C = -z_B, 8 cm below
inline Eigen::Isometry3d DownwardCameraOnBody() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = -Eigen::Vector3d::UnitY();
  T.linear().col(1) = -Eigen::Vector3d::UnitX();
  T.linear().col(2) = -Eigen::Vector3d::UnitZ();
  T.translation() = Eigen::Vector3d(0, 0, -0.08);
  return T;
}

}  // namespace lander::estimation::testing
