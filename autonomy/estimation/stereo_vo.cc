#include "autonomy/estimation/stereo_vo.h"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/core/hal/hal.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "autonomy/core/validation.h"

namespace lander::estimation {
namespace {

cv::Mat Gray(const cv::Mat& image) {
  if (image.channels() == 1) return image;
  cv::Mat gray;
  cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  return gray;
}

// refines a stereo match to sub-pixel disparity, as ORB-SLAM2 does: the sum of absolute
// differences of a patch around the left point, slid along the row of the right image
// around the coarse match, then a parabola through the best offset and its neighbours.
// returns the refined disparity, or a negative value when the patch leaves the image or the
// minimum lies on the search border
double RefineDisparity(const cv::Mat& left, const cv::Mat& right, const cv::Point2f& pl,
                       double coarse_disparity) {
  constexpr int kHalf = 5;    // 11 x 11 patch
  constexpr int kSearch = 3;  // px either side of the coarse match
  const int u = static_cast<int>(std::lround(pl.x));
  const int v = static_cast<int>(std::lround(pl.y));
  const int ur = static_cast<int>(std::lround(pl.x - coarse_disparity));
  if (v - kHalf < 0 || v + kHalf >= left.rows || u - kHalf < 0 || u + kHalf >= left.cols ||
      ur - kHalf - kSearch < 0 || ur + kHalf + kSearch >= right.cols) {
    return -1.0;
  }
  const cv::Mat patch = left(cv::Rect(u - kHalf, v - kHalf, 2 * kHalf + 1, 2 * kHalf + 1));
  double cost[2 * kSearch + 1];
  int best = 0;
  for (int k = -kSearch; k <= kSearch; ++k) {
    const cv::Mat candidate =
        right(cv::Rect(ur + k - kHalf, v - kHalf, 2 * kHalf + 1, 2 * kHalf + 1));
    cost[k + kSearch] = cv::norm(patch, candidate, cv::NORM_L1);
    if (cost[k + kSearch] < cost[best + kSearch]) best = k;
  }
  if (best == -kSearch || best == kSearch) return -1.0;
  const double c0 = cost[best + kSearch - 1], c1 = cost[best + kSearch],
               c2 = cost[best + kSearch + 1];
  const double denominator = c0 - 2.0 * c1 + c2;
  const double offset = denominator > 0.0 ? 0.5 * (c0 - c2) / denominator : 0.0;
  // the right point sits at ur + best + offset; disparity is the left column minus it
  return u - (ur + best + offset);
}

}  // namespace

std::string StereoVoOptions::Validate() const {
  if (max_features < 10) return FieldError("max_features", max_features, "must be >= 10");
  if (fast_threshold < 1) return FieldError("fast_threshold", fast_threshold, "must be >= 1");
  if (pyramid_levels < 1) return FieldError("pyramid_levels", pyramid_levels, "must be >= 1");
  if (max_hamming < 1 || max_hamming > 256)
    return FieldError("max_hamming", max_hamming, "must be in [1, 256]");
  if (!(ratio > 0.0 && ratio <= 1.0)) return FieldError("ratio", ratio, "must be in (0, 1]");
  if (!IsPositive(max_row_difference)) {
    return FieldError("max_row_difference", max_row_difference, "must be > 0");
  }
  if (!IsPositive(min_disparity)) return FieldError("min_disparity", min_disparity, "must be > 0");
  if (!IsPositive(max_depth)) return FieldError("max_depth", max_depth, "must be > 0");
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
  if (!IsPositive(pixel_sigma)) return FieldError("pixel_sigma", pixel_sigma, "must be > 0");
  return "";
}

StereoVo::StereoVo(const StereoVoOptions& options) : options_(options) {
  if (std::string error = options.Validate(); !error.empty()) throw std::invalid_argument(error);
  orb_ = cv::ORB::create(options.max_features, 1.2f, options.pyramid_levels, 31, 0, 2,
                         cv::ORB::HARRIS_SCORE, 31, options.fast_threshold);
}

StereoVo::StereoPoints StereoVo::Triangulate(const msgs::StereoFrame& frame) const {
  std::vector<cv::KeyPoint> left_kp, right_kp;
  cv::Mat left_desc, right_desc;
  const cv::Mat left_gray = Gray(frame.left);
  const cv::Mat right_gray = Gray(frame.right);
  orb_->detectAndCompute(left_gray, cv::noArray(), left_kp, left_desc);
  orb_->detectAndCompute(right_gray, cv::noArray(), right_kp, right_desc);
  StereoPoints out;
  if (left_kp.empty() || right_kp.empty()) return out;

  // rectified pair: candidates on the same row, to the left in the right image
  const double f = frame.intrinsics.fx;
  const double B = frame.baseline;
  const double min_disparity = std::max(options_.min_disparity, f * B / options_.max_depth);
  // right keypoints bucketed by row, so each left keypoint scans only its row band
  const int rows = frame.right.rows;
  std::vector<std::vector<int>> by_row(rows);
  for (size_t j = 0; j < right_kp.size(); ++j) {
    by_row[std::clamp(static_cast<int>(right_kp[j].pt.y), 0, rows - 1)].push_back(
        static_cast<int>(j));
  }
  const int band = static_cast<int>(std::ceil(options_.max_row_difference));
  for (size_t i = 0; i < left_kp.size(); ++i) {
    const cv::Point2f& pl = left_kp[i].pt;
    int best = -1, best_distance = 257, second_distance = 257;
    const int row = static_cast<int>(pl.y);
    for (int r = std::max(row - band, 0); r <= std::min(row + band, rows - 1); ++r) {
      for (int j : by_row[r]) {
        const cv::Point2f& pr = right_kp[j].pt;
        if (std::abs(pl.y - pr.y) > options_.max_row_difference || pl.x - pr.x < min_disparity)
          continue;
        const int distance =
            cv::hal::normHamming(left_desc.ptr<uchar>(i), right_desc.ptr<uchar>(j), left_desc.cols);
        if (distance < best_distance) {
          second_distance = best_distance;
          best_distance = distance;
          best = j;
        } else if (distance < second_distance) {
          second_distance = distance;
        }
      }
    }
    if (best < 0 || best_distance > options_.max_hamming ||
        best_distance > options_.ratio * second_distance) {
      continue;
    }
    const double disparity = RefineDisparity(left_gray, right_gray, pl, pl.x - right_kp[best].pt.x);
    if (disparity < min_disparity) continue;
    const double z = f * B / disparity;
    const auto& K = frame.intrinsics;
    out.keypoints.push_back(left_kp[i]);
    out.descriptors.push_back(left_desc.row(i));
    // the point lies on the ray of the pixel the disparity was measured at
    const double u = std::lround(pl.x), v = std::lround(pl.y);
    out.points_C.emplace_back(static_cast<float>((u - K.cx) * z / K.fx),
                              static_cast<float>((v - K.cy) * z / K.fy), static_cast<float>(z));
  }
  return out;
}

VoResult StereoVo::Track(const msgs::StereoFrame& frame) {
  VoResult result;
  StereoPoints current = Triangulate(frame);
  result.features = static_cast<int>(current.points_C.size());
  const auto make_keyframe = [&](const std::string& why) {
    if (result.features < options_.min_inliers) {
      result.status = VoStatus::kFailed;
      result.message = why + "; only " + std::to_string(result.features) +
                       " stereo points, too few for a keyframe";
      keyframe_ = StereoPoints{};
      return result;
    }
    keyframe_ = std::move(current);
    result.status = VoStatus::kNewKeyframe;
    result.message = why;
    result.keyframe_id = ++keyframe_id_;
    return result;
  };
  if (keyframe_.points_C.empty()) return make_keyframe("no keyframe");

  // keyframe 3D points against current 2D keypoints
  cv::BFMatcher matcher(cv::NORM_HAMMING);
  std::vector<std::vector<cv::DMatch>> knn;
  if (!current.descriptors.empty())
    matcher.knnMatch(keyframe_.descriptors, current.descriptors, knn, 2);
  std::vector<cv::Point3f> object;
  std::vector<cv::Point2f> image;
  for (const auto& m : knn) {
    if (m.empty() || m[0].distance > options_.max_hamming) continue;
    if (m.size() > 1 && m[0].distance > options_.ratio * m[1].distance) continue;
    object.push_back(keyframe_.points_C[m[0].queryIdx]);
    image.push_back(current.keypoints[m[0].trainIdx].pt);
  }
  if (static_cast<int>(object.size()) < options_.min_inliers) {
    return make_keyframe("lost the keyframe: " + std::to_string(object.size()) + " matches");
  }

  const auto& K = frame.intrinsics;
  const cv::Matx33d camera(K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1);
  cv::Mat rvec, tvec;
  std::vector<int> inliers;
  const bool found = cv::solvePnPRansac(object, image, camera, cv::noArray(), rvec, tvec, false,
                                        200, static_cast<float>(options_.reprojection_error), 0.999,
                                        inliers, cv::SOLVEPNP_EPNP);
  result.inliers = static_cast<int>(inliers.size());
  if (!found || result.inliers < options_.min_inliers) {
    return make_keyframe("pnp failed: " + std::to_string(result.inliers) + " inliers");
  }
  // refine on the inliers (levenberg-marquardt), then the first-order covariance
  std::vector<cv::Point3f> object_in;
  std::vector<cv::Point2f> image_in;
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

  const bool few = result.inliers < options_.keyframe_inlier_ratio * keyframe_.points_C.size();
  const bool far = result.T_Ckf_C.translation().norm() > options_.keyframe_distance;
  if (few || far) {
    // the next frames track against this one
    keyframe_ = std::move(current);
    result.became_keyframe = ++keyframe_id_;
  }
  return result;
}

}  // namespace lander::estimation
