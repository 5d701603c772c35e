#pragma once

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <string>
#include <vector>

#include "autonomy/msgs/stereo_frame.h"

namespace lander::estimation {

// where a keyframe's 3D points come from
enum class VoPointSource {
  // the frame's depth image at the keypoint: the camera's own depth (ground truth, or the
  // stereo matcher's), as ORB-SLAM2's RGB-D mode; the right image is not needed
  kDepthImage,
  // a patch search along the keypoint's row of the rectified right image, as ORB-SLAM2's
  // stereo mode
  kRowSearch,
};

// stereo visual odometry against a keyframe, standing in for ORB-SLAM2's tracking thread:
// ORB features in the left image, matched to the keyframe's 3D points guided by a
// constant-velocity prediction, PnP with RANSAC. only a frame that becomes the keyframe needs
// 3D points of its own. speed (Estimation/StereoVo/640x480): ORB is most of a frame.
struct StereoVoOptions {
  VoPointSource point_source = VoPointSource::kDepthImage;
  int max_features = 800;  // ORB keypoints in the left image
  // ORB's FAST corner threshold, ORB-SLAM2's initial one. lower thresholds find many more
  // candidate corners on the rubble's texture, and sorting them costs more than the rest of a
  // frame (12: 9 ms per 640x480 image, 20: 3.6 ms)
  int fast_threshold = 20;
  // ORB pyramid levels (scale 1.2 each); a downward camera at survey height sees little scale
  // change between frames, so a short pyramid is enough and much faster than ORB's 8
  int pyramid_levels = 2;
  int max_hamming = 64;  // largest descriptor distance of a match (of 256 bits)
  double ratio = 0.8;    // Lowe's ratio test between the best and second match
  // stereo: each left keypoint is searched along its row of the right image (the pair is
  // rectified) by patch difference, instead of detecting and describing the right image too
  double min_disparity = 1.0;      // px; the farthest usable point is f B / min_disparity
  int max_disparity = 64;          // px; the nearest usable point is f B / max_disparity
  double stereo_uniqueness = 0.9;  // best patch cost below this share of the next distinct one
  double max_depth = 20.0;         // m, the camera's d_max
  // depth image: a keypoint whose 4x4 neighbourhood spans more depth than this share of its
  // own sits on an occlusion edge, where its depth belongs to either side: it gets no point
  double max_depth_spread = 0.02;
  // keyframe matching: the keyframe's points are projected with the constant-velocity
  // prediction of the pose and matched to keypoints within this radius; brute force when that
  // finds too few
  double search_radius = 20.0;  // px
  int min_inliers = 25;         // fewer PnP inliers is a failure: no pose is reported
  // a new keyframe is taken when the inliers fall below this share of the keyframe's points
  double keyframe_inlier_ratio = 0.4;
  double keyframe_distance = 2.0;   // m, or when the camera moved this far from the keyframe
  double reprojection_error = 2.0;  // px, RANSAC inlier threshold
  int ransac_iterations = 100;      // most RANSAC hypotheses (it stops early at 99.9% confidence)
  double pixel_sigma = 0.7;         // px, image noise assumed for the pose covariance

  std::string Validate() const;
};

enum class VoStatus {
  kTracking,     // pose relative to the current keyframe reported
  kNewKeyframe,  // this frame became the keyframe (first frame, or after losing the last one):
                 // no motion is known across it
  kFailed,       // too few features or inliers (e.g. textureless ground): nothing reported
};
const char* ToString(VoStatus status);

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
  int features = 0;  // ORB keypoints in this frame
  // 3D points of this frame when it became a keyframe (status kNewKeyframe or
  // became_keyframe >= 0), else 0
  int keyframe_points = 0;
  int inliers = 0;  // PnP inliers against the keyframe
};

class StereoVo {
 public:
  explicit StereoVo(const StereoVoOptions& options);

  VoResult Track(const msgs::StereoFrame& frame);

 private:
  struct Features {
    std::vector<cv::KeyPoint> keypoints;  // left image
    cv::Mat descriptors;                  // one row per keypoint
  };
  struct StereoPoints {
    std::vector<cv::KeyPoint> keypoints;  // left image, those with a point
    cv::Mat descriptors;                  // one row per keypoint
    std::vector<cv::Point3f> points_C;    // in the left camera frame
  };
  Features Detect(const cv::Mat& left_gray) const;
  // the 3D points of a frame's features, from options_.point_source
  StereoPoints Triangulate(const msgs::StereoFrame& frame, const cv::Mat& left_gray,
                           Features features) const;
  // keyframe points (3D) against current keypoints (2D): guided by projecting the points with
  // T_C_Ckf when given, else brute force
  void Match(const Features& current, const msgs::CameraIntrinsics& K,
             const Eigen::Isometry3d* T_C_Ckf, std::vector<cv::Point3f>& object,
             std::vector<cv::Point2f>& image) const;
  void ResetMotion();

  StereoVoOptions options_;
  cv::Ptr<cv::Feature2D> orb_;
  StereoPoints keyframe_;
  int keyframe_id_ = -1;
  // the constant-velocity model of the keyframe matching: the last frame's pose in the
  // keyframe and the motion from the frame before it (T_Cprev_C)
  Eigen::Isometry3d last_T_Ckf_C_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d motion_ = Eigen::Isometry3d::Identity();
};

}  // namespace lander::estimation
