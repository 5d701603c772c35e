#include "render/subpixel_refiner.h"

#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "autonomy/core/validation.h"

namespace lander::render {

std::string SubpixelRefinerOptions::Validate() const {
  if (iterations < 0 || iterations > 10) {
    return FieldError("iterations", iterations, "must be in [0, 10]");
  }
  if (window < 1 || window % 2 == 0 || window > 31) {
    return FieldError("window", window, "must be odd in [1, 31]");
  }
  if (!IsPositive(max_step)) return FieldError("max_step", max_step, "must be > 0");
  return "";
}

void RefineDisparity(const SubpixelRefinerOptions& options, const cv::Mat& left,
                     const cv::Mat& right, cv::Mat* disparity) {
  if (options.iterations <= 0) return;
  const int rows = left.rows, cols = left.cols;
  cv::Mat L, R, Rx;
  left.convertTo(L, CV_32F);
  right.convertTo(R, CV_32F);
  // d right / dx by the five-point stencil: a central difference underestimates the slope of
  // fine texture (by 36% at 4 px per cycle), which makes each step overshoot
  const cv::Mat stencil = (cv::Mat_<float>(1, 5) << 1.0f, -8.0f, 0.0f, 8.0f, -1.0f) / 12.0f;
  cv::filter2D(R, Rx, CV_32F, stencil, cv::Point(-1, -1), 0.0, cv::BORDER_REPLICATE);
  cv::Mat R_and_Rx;
  cv::merge(std::vector<cv::Mat>{R, Rx}, R_and_Rx);

  const cv::Mat initial = disparity->clone();
  cv::Mat map_x(rows, cols, CV_32F), map_y(rows, cols, CV_32F);
  cv::Mat ge(rows, cols, CV_32F), gg(rows, cols, CV_32F), warped;
  const cv::Size window(options.window, options.window);
  for (int it = 0; it < options.iterations; ++it) {
    for (int y = 0; y < rows; ++y) {
      const float* d = disparity->ptr<float>(y);
      float* mx = map_x.ptr<float>(y);
      float* my = map_y.ptr<float>(y);
      for (int x = 0; x < cols; ++x) {
        // invalid pixels sample outside the image and read zero
        mx[x] = std::isnan(d[x]) ? -10.0f : x - d[x];
        my[x] = static_cast<float>(y);
      }
    }
    cv::remap(R_and_Rx, warped, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
    for (int y = 0; y < rows; ++y) {
      const float* l = L.ptr<float>(y);
      const cv::Vec2f* w = warped.ptr<cv::Vec2f>(y);
      const float* d = disparity->ptr<float>(y);
      float* pge = ge.ptr<float>(y);
      float* pgg = gg.ptr<float>(y);
      for (int x = 0; x < cols; ++x) {
        const bool valid = !std::isnan(d[x]);
        const float e = l[x] - w[x][0], g = w[x][1];
        pge[x] = valid ? g * e : 0.0f;
        pgg[x] = valid ? g * g : 0.0f;
      }
    }
    cv::boxFilter(ge, ge, -1, window, cv::Point(-1, -1), false);
    cv::boxFilter(gg, gg, -1, window, cv::Point(-1, -1), false);
    // minimise sum (e + g delta)^2 over the window: delta = -sum(g e) / sum(g g)
    for (int y = 0; y < rows; ++y) {
      float* d = disparity->ptr<float>(y);
      const float* pge = ge.ptr<float>(y);
      const float* pgg = gg.ptr<float>(y);
      for (int x = 0; x < cols; ++x) {
        if (!std::isnan(d[x]) && pgg[x] > 0.0f) d[x] -= pge[x] / pgg[x];
      }
    }
  }
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  const float max_step = static_cast<float>(options.max_step);
  for (int y = 0; y < rows; ++y) {
    float* d = disparity->ptr<float>(y);
    const float* d0 = initial.ptr<float>(y);
    for (int x = 0; x < cols; ++x) {
      if (!(std::abs(d[x] - d0[x]) <= max_step)) d[x] = kNaN;
    }
  }
}

}  // namespace lander::render
