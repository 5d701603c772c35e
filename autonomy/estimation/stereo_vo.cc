#include "autonomy/estimation/stereo_vo.h"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/core/hal/hal.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <stdexcept>

#include "autonomy/estimation/row_match.h"
#include "core/validation.h"

namespace lander::estimation {
namespace {

cv::Mat Gray(const cv::Mat& image) {
  if (image.channels() == 1) return image;
  cv::Mat gray;
  cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  return gray;
}

constexpr int kGridCell = 32;  // px, cell of the keypoint grid the guided matching searches

}  // namespace

const char* ToString(VoStatus status) {
  switch (status) {
    case VoStatus::kTracking:
      return "tracking";
    case VoStatus::kNewKeyframe:
      return "new keyframe";
    case VoStatus::kFailed:
      return "failed";
  }
  return "unknown";
}

std::string StereoVoOptions::Validate() const {
  if (max_features < 10) return FieldError("max_features", max_features, "must be >= 10");
  if (fast_threshold < 1) return FieldError("fast_threshold", fast_threshold, "must be >= 1");
  if (pyramid_levels < 1) return FieldError("pyramid_levels", pyramid_levels, "must be >= 1");
  if (max_hamming < 1 || max_hamming > 256)
    return FieldError("max_hamming", max_hamming, "must be in [1, 256]");
  if (!(ratio > 0.0 && ratio <= 1.0)) return FieldError("ratio", ratio, "must be in (0, 1]");
  if (!IsPositive(min_disparity)) return FieldError("min_disparity", min_disparity, "must be > 0");
  if (max_disparity < min_disparity + 2 || max_disparity > 255) {
    return FieldError("max_disparity", max_disparity, "must be in [min_disparity + 2, 255]");
  }
  if (!(stereo_uniqueness > 0.0 && stereo_uniqueness <= 1.0)) {
    return FieldError("stereo_uniqueness", stereo_uniqueness, "must be in (0, 1]");
  }
  if (!IsPositive(max_depth)) return FieldError("max_depth", max_depth, "must be > 0");
  if (!IsPositive(max_depth_spread)) {
    return FieldError("max_depth_spread", max_depth_spread, "must be > 0");
  }
  if (!IsPositive(search_radius)) return FieldError("search_radius", search_radius, "must be > 0");
  if (min_inliers < 6)
    return FieldError("min_inliers", min_inliers, "must be >= 6 (PnP needs them)");
  if (!(keyframe_inlier_ratio > 0.0 && keyframe_inlier_ratio < 1.0)) {
    return FieldError("keyframe_inlier_ratio", keyframe_inlier_ratio, "must be in (0, 1)");
  }
  if (!IsPositive(keyframe_distance)) {
    return FieldError("keyframe_distance", keyframe_distance, "must be > 0");
  }
  if (!IsPositive(reprojection_error)) {
    return FieldError("reprojection_error", reprojection_error, "must be > 0");
  }
  if (ransac_iterations < 1)
    return FieldError("ransac_iterations", ransac_iterations, "must be >= 1");
  if (!IsPositive(pixel_sigma)) return FieldError("pixel_sigma", pixel_sigma, "must be > 0");
  return "";
}

StereoVo::StereoVo(const StereoVoOptions& options) : options_(options) {
  ValidOrThrow(options, "StereoVoOptions");
  orb_ = cv::ORB::create(options.max_features, 1.2f, options.pyramid_levels, 31, 0, 2,
                         cv::ORB::HARRIS_SCORE, 31, options.fast_threshold);
}

StereoVo::Features StereoVo::Detect(const cv::Mat& left_gray) const {
  Features out;
  orb_->detectAndCompute(left_gray, cv::noArray(), out.keypoints, out.descriptors);
  return out;
}

StereoVo::StereoPoints StereoVo::Triangulate(const msgs::StereoFrame& frame,
                                             const cv::Mat& left_gray, Features features) const {
  StereoPoints out;
  if (features.keypoints.empty()) return out;
  const auto& K = frame.intrinsics;
  const double fB = K.fx * frame.baseline;
  const double min_disparity = std::max(options_.min_disparity, fB / options_.max_depth);
  RowMatchOptions row;
  row.min_disparity = static_cast<int>(std::floor(min_disparity)) - 1;
  row.max_disparity = options_.max_disparity;
  row.uniqueness = options_.stereo_uniqueness;
  const cv::Mat right =
      options_.point_source == VoPointSource::kRowSearch ? Gray(frame.right) : cv::Mat();

  // the keypoint's point in the left camera frame, or nullopt where it has no depth
  const auto point_of = [&](const cv::Point2f& pt) -> std::optional<cv::Point3f> {
    // a ray and a depth: the ray through (u, v), z along the optical axis
    const auto on_ray = [&](double u, double v, double z) {
      return cv::Point3f(static_cast<float>((u - K.cx) * z / K.fx),
                         static_cast<float>((v - K.cy) * z / K.fy), static_cast<float>(z));
    };
    if (options_.point_source == VoPointSource::kRowSearch) {
      // the point lies on the ray of the pixel the disparity was measured at
      const int u = static_cast<int>(std::lround(pt.x)), v = static_cast<int>(std::lround(pt.y));
      const double disparity = MatchAlongRow(left_gray, right, u, v, row);
      if (disparity < min_disparity) return std::nullopt;
      return on_ray(u, v, fB / disparity);
    }
    // the depth at the keypoint's subpixel position, bilinear over its 2x2 pixels, unless
    // the 3x3 around them spans an occlusion edge
    const cv::Mat& depth = frame.depth;
    const int u0 = static_cast<int>(std::floor(pt.x)), v0 = static_cast<int>(std::floor(pt.y));
    if (u0 < 1 || v0 < 1 || u0 + 2 >= depth.cols || v0 + 2 >= depth.rows) return std::nullopt;
    float lo = INFINITY, hi = -INFINITY;
    for (int v = v0 - 1; v <= v0 + 2; ++v) {
      const float* row_ptr = depth.ptr<float>(v);
      for (int u = u0 - 1; u <= u0 + 2; ++u) {
        if (!std::isfinite(row_ptr[u])) return std::nullopt;
        lo = std::min(lo, row_ptr[u]);
        hi = std::max(hi, row_ptr[u]);
      }
    }
    const double a = pt.x - u0, b = pt.y - v0;
    const double z =
        (1 - b) * ((1 - a) * depth.at<float>(v0, u0) + a * depth.at<float>(v0, u0 + 1)) +
        b * ((1 - a) * depth.at<float>(v0 + 1, u0) + a * depth.at<float>(v0 + 1, u0 + 1));
    if (z <= 0.0 || z > options_.max_depth || hi - lo > options_.max_depth_spread * z) {
      return std::nullopt;
    }
    return on_ray(pt.x, pt.y, z);
  };
  out.descriptors.create(0, features.descriptors.cols, features.descriptors.type());
  out.descriptors.reserve(features.keypoints.size());
  for (size_t i = 0; i < features.keypoints.size(); ++i) {
    const std::optional<cv::Point3f> point = point_of(features.keypoints[i].pt);
    if (!point) continue;
    out.keypoints.push_back(features.keypoints[i]);
    out.descriptors.push_back(features.descriptors.row(static_cast<int>(i)));
    out.points_C.push_back(*point);
  }
  return out;
}

void StereoVo::Match(const Features& current, const msgs::CameraIntrinsics& K,
                     const Eigen::Isometry3d* T_C_Ckf, std::vector<cv::Point3f>& object,
                     std::vector<cv::Point2f>& image) const {
  object.clear();
  image.clear();
  if (current.descriptors.empty()) return;
  const int cols = current.descriptors.cols;
  // per current keypoint, the keyframe point that matched it best (one-to-one matches)
  std::vector<int> owner(current.keypoints.size(), -1), owner_distance(current.keypoints.size());
  const auto accept = [&](int i, int j, int distance, int second) {
    if (j < 0 || distance > options_.max_hamming || distance > options_.ratio * second) return;
    if (owner[j] < 0 || distance < owner_distance[j]) {
      owner[j] = i;
      owner_distance[j] = distance;
    }
  };
  if (T_C_Ckf == nullptr) {
    cv::BFMatcher matcher(cv::NORM_HAMMING);
    std::vector<std::vector<cv::DMatch>> knn;
    matcher.knnMatch(keyframe_.descriptors, current.descriptors, knn, 2);
    for (const auto& m : knn) {
      if (m.empty()) continue;
      accept(m[0].queryIdx, m[0].trainIdx, static_cast<int>(m[0].distance),
             m.size() > 1 ? static_cast<int>(m[1].distance) : 257);
    }
  } else {
    // the current keypoints in a grid; each projected keyframe point scans the cells its
    // search circle touches
    const int grid_cols = (K.width + kGridCell - 1) / kGridCell;
    const int grid_rows = (K.height + kGridCell - 1) / kGridCell;
    std::vector<std::vector<int>> grid(grid_cols * grid_rows);
    for (size_t j = 0; j < current.keypoints.size(); ++j) {
      const cv::Point2f& p = current.keypoints[j].pt;
      const int c = std::clamp(static_cast<int>(p.x) / kGridCell, 0, grid_cols - 1);
      const int r = std::clamp(static_cast<int>(p.y) / kGridCell, 0, grid_rows - 1);
      grid[r * grid_cols + c].push_back(static_cast<int>(j));
    }
    const double radius = options_.search_radius;
    const Eigen::Matrix3f R = T_C_Ckf->linear().cast<float>();
    const Eigen::Vector3f t = T_C_Ckf->translation().cast<float>();
    for (size_t i = 0; i < keyframe_.points_C.size(); ++i) {
      const cv::Point3f& q = keyframe_.points_C[i];
      const Eigen::Vector3f p = R * Eigen::Vector3f(q.x, q.y, q.z) + t;
      if (p.z() <= 0.0f) continue;
      const double u = K.fx * p.x() / p.z() + K.cx, v = K.fy * p.y() / p.z() + K.cy;
      if (u < -radius || v < -radius || u > K.width + radius || v > K.height + radius) continue;
      const int c0 = std::max(static_cast<int>(std::floor((u - radius) / kGridCell)), 0);
      const int c1 =
          std::min(static_cast<int>(std::floor((u + radius) / kGridCell)), grid_cols - 1);
      const int r0 = std::max(static_cast<int>(std::floor((v - radius) / kGridCell)), 0);
      const int r1 =
          std::min(static_cast<int>(std::floor((v + radius) / kGridCell)), grid_rows - 1);
      int best = -1, best_distance = 257, second_distance = 257;
      const uchar* d = keyframe_.descriptors.ptr<uchar>(static_cast<int>(i));
      for (int r = r0; r <= r1; ++r) {
        for (int c = c0; c <= c1; ++c) {
          for (int j : grid[r * grid_cols + c]) {
            const cv::Point2f& pt = current.keypoints[j].pt;
            const double du = pt.x - u, dv = pt.y - v;
            if (du * du + dv * dv > radius * radius) continue;
            const int distance = cv::hal::normHamming(d, current.descriptors.ptr<uchar>(j), cols);
            if (distance < best_distance) {
              second_distance = best_distance;
              best_distance = distance;
              best = j;
            } else if (distance < second_distance) {
              second_distance = distance;
            }
          }
        }
      }
      accept(static_cast<int>(i), best, best_distance, second_distance);
    }
  }
  for (size_t j = 0; j < owner.size(); ++j) {
    if (owner[j] < 0) continue;
    object.push_back(keyframe_.points_C[owner[j]]);
    image.push_back(current.keypoints[j].pt);
  }
}

void StereoVo::ResetMotion() {
  last_T_Ckf_C_.setIdentity();
  motion_.setIdentity();
}

VoResult StereoVo::Track(const msgs::StereoFrame& frame) {
  VoResult result;
  const bool from_depth = options_.point_source == VoPointSource::kDepthImage;
  const cv::Mat& needed = from_depth ? frame.depth : frame.right;
  if (needed.empty() || needed.size() != frame.left.size() ||
      (from_depth && needed.type() != CV_32F)) {
    ResetMotion();
    keyframe_ = StereoPoints{};
    result.message = from_depth ? "the frame has no CV_32F depth image of the left's size"
                                : "the frame has no right image of the left's size";
    return result;
  }
  const cv::Mat left = Gray(frame.left);
  Features current = Detect(left);
  result.features = static_cast<int>(current.keypoints.size());
  const auto make_keyframe = [&](const std::string& why) {
    ResetMotion();
    keyframe_ = Triangulate(frame, left, std::move(current));
    const int points = static_cast<int>(keyframe_.points_C.size());
    if (points < options_.min_inliers) {
      result.status = VoStatus::kFailed;
      result.message = why + "; only " + std::to_string(points) +
                       " keypoints with a depth, too few for a keyframe";
      keyframe_ = StereoPoints{};
      return result;
    }
    result.status = VoStatus::kNewKeyframe;
    result.message = why;
    result.keyframe_points = points;
    result.keyframe_id = ++keyframe_id_;
    return result;
  };
  if (keyframe_.points_C.empty()) return make_keyframe("no keyframe");

  const auto& K = frame.intrinsics;
  const cv::Matx33d camera(K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1);
  std::vector<cv::Point3f> object;
  std::vector<cv::Point2f> image;
  cv::Mat rvec, tvec;
  std::vector<int> inliers;
  const auto solve = [&]() {
    inliers.clear();
    if (static_cast<int>(object.size()) < options_.min_inliers) return false;
    const bool found = cv::solvePnPRansac(
        object, image, camera, cv::noArray(), rvec, tvec, false, options_.ransac_iterations,
        static_cast<float>(options_.reprojection_error), 0.999, inliers, cv::SOLVEPNP_EPNP);
    return found && static_cast<int>(inliers.size()) >= options_.min_inliers;
  };
  // guided by the constant-velocity prediction first, brute force if that loses the keyframe
  const Eigen::Isometry3d T_C_Ckf_predicted = (last_T_Ckf_C_ * motion_).inverse();
  Match(current, K, &T_C_Ckf_predicted, object, image);
  if (!solve()) {
    Match(current, K, nullptr, object, image);
    if (static_cast<int>(object.size()) < options_.min_inliers) {
      return make_keyframe("lost the keyframe: " + std::to_string(object.size()) + " matches");
    }
    if (!solve()) {
      result.inliers = static_cast<int>(inliers.size());
      return make_keyframe("pnp failed: " + std::to_string(result.inliers) + " inliers");
    }
  }
  result.inliers = static_cast<int>(inliers.size());
  // refine on the inliers (levenberg-marquardt), then the first-order covariance
  std::vector<cv::Point3f> object_in;
  std::vector<cv::Point2f> image_in;
  object_in.reserve(inliers.size());
  image_in.reserve(inliers.size());
  for (int i : inliers) {
    object_in.push_back(object[i]);
    image_in.push_back(image[i]);
  }
  cv::solvePnPRefineLM(object_in, image_in, camera, cv::noArray(), rvec, tvec);
  std::vector<cv::Point2f> projected;
  cv::Mat jacobian;  // 2N x (3 rvec + 3 tvec + ...)
  cv::projectPoints(object_in, rvec, tvec, camera, cv::noArray(), projected, jacobian);
  Eigen::MatrixXd J;
  cv::cv2eigen(jacobian.colRange(0, 6), J);
  // cov of [rvec, tvec] of T_C_Ckf
  const Eigen::Matrix<double, 6, 6> information =
      J.transpose() * J / (options_.pixel_sigma * options_.pixel_sigma);
  const Eigen::Matrix<double, 6, 6> cov_rt = information.inverse();

  cv::Mat R_cv;
  cv::Rodrigues(rvec, R_cv);
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
  cv::cv2eigen(R_cv, R);
  cv::cv2eigen(tvec, t);
  Eigen::Isometry3d T_C_Ckf = Eigen::Isometry3d::Identity();
  T_C_Ckf.linear() = R;
  T_C_Ckf.translation() = t;
  result.T_Ckf_C = T_C_Ckf.inverse();
  // first order: the inverse pose's translation -R^T t and rotation -R^T rvec share the spread
  // of the forward pose, rotated into the keyframe frame
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
  const Eigen::Matrix3d Rt = R.transpose();
  A.block<3, 3>(0, 3) = -Rt;  // translation from tvec
  A.block<3, 3>(3, 0) = -Rt;  // rotation from rvec
  result.covariance = A * cov_rt * A.transpose();
  result.keyframe_id = keyframe_id_;
  result.status = VoStatus::kTracking;

  motion_ = last_T_Ckf_C_.inverse() * result.T_Ckf_C;
  last_T_Ckf_C_ = result.T_Ckf_C;
  const bool few = result.inliers < options_.keyframe_inlier_ratio * keyframe_.points_C.size();
  const bool far = result.T_Ckf_C.translation().norm() > options_.keyframe_distance;
  if (few || far) {
    // the next frames track against this one, if it has enough points (else the old one stays)
    StereoPoints points = Triangulate(frame, left, std::move(current));
    if (static_cast<int>(points.points_C.size()) >= options_.min_inliers) {
      result.keyframe_points = static_cast<int>(points.points_C.size());
      keyframe_ = std::move(points);
      result.became_keyframe = ++keyframe_id_;
      last_T_Ckf_C_.setIdentity();
    }
  }
  return result;
}

}  // namespace lander::estimation
