#include "render/subpixel_refiner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "core/validation.h"

namespace lander::render {
namespace {

// d right / dx by the five-point stencil (r[x-2] - 8 r[x-1] + 8 r[x+1] - r[x+2]) / 12, the border
// replicated: a central difference underestimates the slope of fine texture (by 36% at 4 px per
// cycle), which makes each step overshoot
void XDerivative(const uint8_t* r, int cols, float* rx) {
  const auto at = [&](int i) { return static_cast<float>(r[std::clamp(i, 0, cols - 1)]); };
  const auto stencil = [](float m2, float m1, float p1, float p2) {
    return (m2 - 8.0f * m1 + 8.0f * p1 - p2) * (1.0f / 12.0f);
  };
  for (int x = 0; x < std::min(2, cols); ++x)
    rx[x] = stencil(at(x - 2), at(x - 1), at(x + 1), at(x + 2));
  for (int x = 2; x < cols - 2; ++x) {
    rx[x] = stencil(r[x - 2], r[x - 1], r[x + 1], r[x + 2]);
  }
  for (int x = std::max(2, cols - 2); x < cols; ++x)
    rx[x] = stencil(at(x - 2), at(x - 1), at(x + 1), at(x + 2));
}

}  // namespace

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

SubpixelRefiner::SubpixelRefiner(const SubpixelRefinerOptions& options)
    : options_(ValidOrThrow(options, "SubpixelRefinerOptions")) {}

void SubpixelRefiner::Refine(const cv::Mat& left, const cv::Mat& right, cv::Mat* disparity) {
  if (options_.iterations <= 0) return;
  CV_Assert(left.type() == CV_8UC1 && right.type() == CV_8UC1 && disparity->type() == CV_32FC1);
  CV_Assert(left.size() == right.size() && left.size() == disparity->size());
  const int rows = left.rows, cols = left.cols;
  rx_.create(rows, cols, CV_32F);
  ge_.create(rows, cols, CV_32F);
  gg_.create(rows, cols, CV_32F);
  disparity->copyTo(initial_);
  cv::parallel_for_(cv::Range(0, rows), [&](const cv::Range& range) {
    for (int y = range.start; y < range.end; ++y)
      XDerivative(right.ptr<uint8_t>(y), cols, rx_.ptr<float>(y));
  });

  const cv::Size window(options_.window, options_.window);
  const float max_step = static_cast<float>(options_.max_step);
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  for (int it = 0; it < options_.iterations; ++it) {
    // the residual e = left(x) - right(x - d) and its slope g = d right / dx at x - d, both
    // interpolated linearly along the row; samples outside the image read zero
    cv::parallel_for_(cv::Range(0, rows), [&](const cv::Range& range) {
      for (int y = range.start; y < range.end; ++y) {
        const uint8_t* l = left.ptr<uint8_t>(y);
        const uint8_t* r = right.ptr<uint8_t>(y);
        const float* rx = rx_.ptr<float>(y);
        const float* d = disparity->ptr<float>(y);
        float* pge = ge_.ptr<float>(y);
        float* pgg = gg_.ptr<float>(y);
        for (int x = 0; x < cols; ++x) {
          if (std::isnan(d[x])) {
            pge[x] = pgg[x] = 0.0f;
            continue;
          }
          const float xs = static_cast<float>(x) - d[x];
          const float x0f = std::floor(xs);
          const float a = xs - x0f;
          const int x0 = static_cast<int>(x0f), x1 = x0 + 1;
          const bool in0 = x0 >= 0 && x0 < cols, in1 = x1 >= 0 && x1 < cols;
          const float r0 = in0 ? r[x0] : 0.0f, r1 = in1 ? r[x1] : 0.0f;
          const float g0 = in0 ? rx[x0] : 0.0f, g1 = in1 ? rx[x1] : 0.0f;
          const float e = l[x] - (r0 + a * (r1 - r0)), g = g0 + a * (g1 - g0);
          pge[x] = g * e;
          pgg[x] = g * g;
        }
      }
    });
    cv::boxFilter(ge_, sum_ge_, -1, window, cv::Point(-1, -1), false);
    cv::boxFilter(gg_, sum_gg_, -1, window, cv::Point(-1, -1), false);
    // minimise sum (e + g delta)^2 over the window: delta = -sum(g e) / sum(g g). after the last
    // step a total change above max_step is no subpixel fix: the pixel is dropped
    const bool last = it + 1 == options_.iterations;
    cv::parallel_for_(cv::Range(0, rows), [&](const cv::Range& range) {
      for (int y = range.start; y < range.end; ++y) {
        float* d = disparity->ptr<float>(y);
        const float* d0 = initial_.ptr<float>(y);
        const float* sge = sum_ge_.ptr<float>(y);
        const float* sgg = sum_gg_.ptr<float>(y);
        for (int x = 0; x < cols; ++x) {
          if (!std::isnan(d[x]) && sgg[x] > 0.0f) d[x] -= sge[x] / sgg[x];
          if (last && !(std::abs(d[x] - d0[x]) <= max_step)) d[x] = kNaN;
        }
      }
    });
  }
}

}  // namespace lander::render
