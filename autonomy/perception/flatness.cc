#include "autonomy/perception/flatness.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace lander::perception {
namespace {

// the largest 3x3 Sobel response (L2) of a one-grey-level staircase; thresholds stay above it
constexpr double kStaircaseResponse = 6.0;

}  // namespace

FlatnessStats ComputeFlatness(const cv::Mat& depth, const cv::Mat& valid, const DepthStats& range,
                              const FlatnessOptions& options, cv::Mat& quantised, cv::Mat& edges,
                              cv::Mat& free_space, cv::Mat& j_fl) {
  FlatnessStats stats;
  const double span = static_cast<double>(range.max) - range.min;
  stats.step = std::max(span / 255.0, options.quantisation_min_step);
  // NaN converts to 0 here; those pixels are edges below whatever Canny says
  depth.convertTo(quantised, CV_8U, 1.0 / stats.step, -range.min / stats.step);
  // Canny keeps responses strictly above its thresholds; half a grey level less lets a step of
  // exactly canny_*_step through despite the rounding of the quantisation
  stats.low_grey = std::max(4.0 * (options.canny_low_step / stats.step - 0.5), kStaircaseResponse);
  stats.high_grey =
      std::max(4.0 * (options.canny_high_step / stats.step - 0.5), stats.low_grey + 1.0);
  cv::Canny(quantised, edges, stats.low_grey, stats.high_grey, 3, /*L2gradient=*/true);

  // distanceTransform measures to the nearest zero: zero at edges and at invalid pixels
  free_space.create(depth.rows, depth.cols, CV_8U);
  for (int v = 0; v < depth.rows; ++v) {
    const uint8_t* e = edges.ptr<uint8_t>(v);
    const uint8_t* ok = valid.ptr<uint8_t>(v);
    uint8_t* f = free_space.ptr<uint8_t>(v);
    for (int u = 0; u < depth.cols; ++u) f[u] = ok[u] & static_cast<uint8_t>(~e[u]);
    if (options.extra_edges != nullptr) {
      const uint8_t* x = options.extra_edges->ptr<uint8_t>(v);
      for (int u = 0; u < depth.cols; ++u) f[u] = x[u] ? 0 : f[u];
    }
    if (options.cos_tilt == nullptr) continue;
    const float* c = options.cos_tilt->ptr<float>(v);
    for (int u = 0; u < depth.cols; ++u) f[u] = c[u] >= options.min_cos_tilt ? f[u] : 0;  // NaN: 0
  }
  // exact Euclidean distance (eq. 2), linear time in OpenCV
  cv::distanceTransform(free_space, j_fl, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  const double diagonal = std::hypot(depth.rows, depth.cols);
  cv::min(j_fl, diagonal, j_fl);
  if (options.full_clearance > 0.0) {
    const float full = static_cast<float>(options.full_clearance);
    for (int v = 0; v < depth.rows; ++v) {
      const float* d = depth.ptr<float>(v);
      float* f = j_fl.ptr<float>(v);
      for (int u = 0; u < depth.cols; ++u) {
        if (d[u] > 0.0f) f[u] = std::min(f[u], full / d[u]);  // NaN depth: left as it is
      }
    }
  }

  double lo = 0.0, hi = 0.0;
  cv::minMaxLoc(j_fl, &lo, &hi, nullptr, nullptr, valid);
  stats.min = static_cast<float>(lo);
  stats.max = static_cast<float>(hi);
  return stats;
}

}  // namespace lander::perception
