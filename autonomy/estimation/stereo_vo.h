#pragma once

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <string>
#include <vector>

#include "autonomy/msgs/stereo_frame.h"

namespace lander::estimation {

// stereo visual odometry against a keyframe, standing in for ORB-SLAM2's tracking thread:
// ORB features, 3D points from the rectified pair, matching to the keyframe, PnP with RANSAC.
struct StereoVoOptions {
  int max_features = 1000;  // ORB keypoints per image
  int fast_threshold = 12;  // ORB's FAST corner threshold
  // ORB pyramid levels (scale 1.2 each); a downward camera at survey height sees little scale
  // change between frames, so a short pyramid is enough and much faster than ORB's 8
  int pyramid_levels = 4;
  int max_hamming = 64;             // largest descriptor distance of a match (of 256 bits)
  double ratio = 0.8;               // Lowe's ratio test between the best and second match
  double max_row_difference = 1.5;  // px, a stereo match lies on the same row of the rectified pair
  double min_disparity = 1.0;       // px; the farthest usable point is f B / min_disparity
  double max_depth = 20.0;          // m, the camera's d_max
  int min_inliers = 25;             // fewer PnP inliers is a failure: no pose is reported
  // a new keyframe is taken when the inliers fall below this share of the keyframe's points
  double keyframe_inlier_ratio = 0.4;
  double keyframe_distance = 2.0;   // m, or when the camera moved this far from the keyframe
  double reprojection_error = 2.0;  // px, RANSAC inlier threshold
  double pixel_sigma = 0.7;         // px, image noise assumed for the pose covariance

  std::string Validate() const;
};

enum class VoStatus {
  kTracking,     // pose relative to the current keyframe reported
  kNewKeyframe,  // this frame became the keyframe (first frame, or after losing the last one):
                 // no motion is known across it
  kFailed,       // too few features or inliers (e.g. textureless ground): nothing reported
};

struct VoResult {
  VoStatus status = VoStatus::kFailed;
  std::string message;
  int keyframe_id = -1;  // the keyframe T_Ckf_C refers to; increments with every keyframe
  // >= 0 when this frame also became the next keyframe (with that id): later results are
  // relative to it
  int became_keyframe = -1;
  // pose of the current left camera in the keyframe's left camera frame: p_Ckf = T * p_C
  Eigen::Isometry3d T_Ckf_C = Eigen::Isometry3d::Identity();
  // covariance of [translation (m), rotation vector (rad)] of T_Ckf_C, first order
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Identity();
  int features = 0;  // stereo points in this frame
  int inliers = 0;   // PnP inliers against the keyframe
};

class StereoVo {
 public:
  explicit StereoVo(const StereoVoOptions& options);

  VoResult Track(const msgs::StereoFrame& frame);

 private:
  struct StereoPoints {
    std::vector<cv::KeyPoint> keypoints;  // left image
    cv::Mat descriptors;                  // one row per keypoint
    std::vector<cv::Point3f> points_C;    // triangulated, in the left camera frame
  };
  StereoPoints Triangulate(const msgs::StereoFrame& frame) const;

  StereoVoOptions options_;
  cv::Ptr<cv::Feature2D> orb_;
  StereoPoints keyframe_;
  int keyframe_id_ = -1;
};

}  // namespace lander::estimation
