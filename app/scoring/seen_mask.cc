#include "app/scoring/seen_mask.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <stdexcept>

namespace lander::scoring {
namespace {

std::string CheckView(const msgs::CameraIntrinsics& k, const Eigen::Isometry3d& T_W_C, double d_min,
                      double d_max) {
  if (k.width < 1 || k.height < 1) return "intrinsics: width and height must be >= 1";
  if (!(std::isfinite(k.fx) && k.fx > 0 && std::isfinite(k.fy) && k.fy > 0))
    return "intrinsics: fx and fy must be finite and > 0";
  if (!std::isfinite(k.cx) || !std::isfinite(k.cy)) return "intrinsics: cx and cy must be finite";
  if (!T_W_C.matrix().allFinite()) return "T_W_C: must be finite";
  if (!(std::isfinite(d_min) && d_min >= 0.0 && std::isfinite(d_max) && d_max > d_min))
    return "depth range: must satisfy 0 <= d_min < d_max, finite";
  return "";
}

}  // namespace

SeenMask::SeenMask(const perception::SafetyGrid& grid, cv::Mat height)
    : origin_W_(grid.origin_W),
      resolution_(grid.resolution),
      height_(std::move(height)),
      mask_(cv::Mat::zeros(grid.safe.size(), CV_8U)) {
  if (height_.type() != CV_32FC1 || height_.size() != grid.safe.size())
    throw std::invalid_argument("SeenMask: height must be CV_32FC1 on the grid's size");
}

MarkResult SeenMask::Mark(const msgs::CameraIntrinsics& k, const Eigen::Isometry3d& T_W_C,
                          double d_min, double d_max) {
  MarkResult result;
  if (std::string error = CheckView(k, T_W_C, d_min, d_max); !error.empty()) {
    result.status = ScoringStatus::kInvalidInput;
    result.message = error;
    return result;
  }
  // the view is the frustum between d_min and d_max: convex, so its shadow on the ground lies in
  // the bounding box of its eight corners
  const double u0 = -0.5, u1 = k.width - 0.5, v0 = -0.5, v1 = k.height - 0.5;
  Eigen::AlignedBox2d box;
  for (double z : {d_min, d_max}) {
    for (double u : {u0, u1}) {
      for (double v : {v0, v1}) {
        const Eigen::Vector3d p_C((u - k.cx) / k.fx * z, (v - k.cy) / k.fy * z, z);
        box.extend((T_W_C * p_C).head<2>());
      }
    }
  }
  const int c0 =
      std::max(0, static_cast<int>(std::floor((box.min().x() - origin_W_.x()) / resolution_)));
  const int r0 =
      std::max(0, static_cast<int>(std::floor((box.min().y() - origin_W_.y()) / resolution_)));
  const int c1 = std::min(
      mask_.cols - 1, static_cast<int>(std::floor((box.max().x() - origin_W_.x()) / resolution_)));
  const int r1 = std::min(
      mask_.rows - 1, static_cast<int>(std::floor((box.max().y() - origin_W_.y()) / resolution_)));

  const Eigen::Isometry3d T_C_W = T_W_C.inverse();
  for (int r = r0; r <= r1; ++r) {
    const float* height = height_.ptr<float>(r);
    uint8_t* seen = mask_.ptr<uint8_t>(r);
    const double y = origin_W_.y() + (r + 0.5) * resolution_;
    for (int c = c0; c <= c1; ++c) {
      if (!std::isfinite(height[c])) continue;
      const double x = origin_W_.x() + (c + 0.5) * resolution_;
      const Eigen::Vector3d p_C = T_C_W * Eigen::Vector3d(x, y, height[c]);
      if (!(p_C.z() >= d_min && p_C.z() <= d_max)) continue;
      const double u = k.fx * p_C.x() / p_C.z() + k.cx;
      const double v = k.fy * p_C.y() / p_C.z() + k.cy;
      if (!(u >= u0 && u < u1 && v >= v0 && v < v1)) continue;
      ++result.cells_in_view;
      if (!seen[c]) {
        seen[c] = 255;
        ++result.new_cells;
      }
    }
  }
  return result;
}

int SeenMask::SeenCells() const { return cv::countNonZero(mask_); }

void SeenMask::Clear() { mask_.setTo(0); }

}  // namespace lander::scoring
