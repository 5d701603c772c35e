#include "app/scoring/seen_mask.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace lander::scoring {
namespace {

std::string CheckFrame(const cv::Mat& depth, const msgs::CameraIntrinsics& k,
                       const Eigen::Isometry3d& T_W_C) {
  if (depth.empty() || depth.type() != CV_32FC1) return "depth: must be a non-empty CV_32FC1 image";
  if ((k.width != 0 || k.height != 0) && (k.width != depth.cols || k.height != depth.rows))
    return "intrinsics: " + std::to_string(k.width) + "x" + std::to_string(k.height) +
           " does not match the depth image's " + std::to_string(depth.cols) + "x" +
           std::to_string(depth.rows);
  if (!(std::isfinite(k.fx) && k.fx > 0 && std::isfinite(k.fy) && k.fy > 0))
    return "intrinsics: fx and fy must be finite and > 0";
  if (!std::isfinite(k.cx) || !std::isfinite(k.cy)) return "intrinsics: cx and cy must be finite";
  if (!T_W_C.matrix().allFinite()) return "T_W_C: must be finite";
  return "";
}

}  // namespace

SeenMask::SeenMask(const perception::SafetyGrid& grid)
    : origin_W_(grid.origin_W),
      resolution_(grid.resolution),
      mask_(cv::Mat::zeros(grid.safe.size(), CV_8U)) {}

MarkResult SeenMask::Mark(const cv::Mat& depth, const msgs::CameraIntrinsics& intrinsics,
                          const Eigen::Isometry3d& T_W_C) {
  MarkResult result;
  if (std::string error = CheckFrame(depth, intrinsics, T_W_C); !error.empty()) {
    result.status = ScoringStatus::kInvalidInput;
    result.message = error;
    return result;
  }
  frame_.create(mask_.size(), CV_8U);
  frame_.setTo(0);
  const Eigen::Matrix3d R = T_W_C.linear();
  const Eigen::Vector3d t = T_W_C.translation();
  const double inv_fx = 1.0 / intrinsics.fx, inv_fy = 1.0 / intrinsics.fy;
  float z_max = 0.0f;
  for (int v = 0; v < depth.rows; ++v) {
    const float* row = depth.ptr<float>(v);
    const double y_C = (v - intrinsics.cy) * inv_fy;
    for (int u = 0; u < depth.cols; ++u) {
      const float z = row[u];
      if (!(z > 0.0f && std::isfinite(z))) continue;
      const Eigen::Vector3d p_W =
          R * Eigen::Vector3d((u - intrinsics.cx) * inv_fx * z, y_C * z, z) + t;
      const double c = std::floor((p_W.x() - origin_W_.x()) / resolution_);
      const double r = std::floor((p_W.y() - origin_W_.y()) / resolution_);
      if (!(c >= 0 && r >= 0 && c < mask_.cols && r < mask_.rows)) continue;
      frame_.at<uint8_t>(static_cast<int>(r), static_cast<int>(c)) = 255;
      ++result.points;
      z_max = std::max(z_max, z);
    }
  }
  // pixel spacing on a surface facing the camera at the farthest depth seen
  const double spacing = z_max / std::min(intrinsics.fx, intrinsics.fy);
  if (spacing > resolution_) {
    const int half = static_cast<int>(std::ceil(spacing / resolution_));
    const cv::Mat kernel =
        cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * half + 1, 2 * half + 1));
    // the default border neither grows nor shrinks the marks at the grid's edge
    cv::morphologyEx(frame_, frame_, cv::MORPH_CLOSE, kernel);
  }
  result.new_cells = cv::countNonZero(frame_ & ~mask_);
  mask_ |= frame_;
  return result;
}

int SeenMask::SeenCells() const { return cv::countNonZero(mask_); }

void SeenMask::Clear() { mask_.setTo(0); }

}  // namespace lander::scoring
