#include "render/stereo_matcher.h"

#include <limits>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "core/validation.h"

namespace lander::render {
namespace {

int OpenCvMode(StereoMatcherOptions::Mode mode) {
  switch (mode) {
    case StereoMatcherOptions::Mode::kSgbm:
      return cv::StereoSGBM::MODE_SGBM;
    case StereoMatcherOptions::Mode::kHh:
      return cv::StereoSGBM::MODE_HH;
    case StereoMatcherOptions::Mode::kSgbm3Way:
      return cv::StereoSGBM::MODE_SGBM_3WAY;
    case StereoMatcherOptions::Mode::kHh4:
      return cv::StereoSGBM::MODE_HH4;
  }
  return cv::StereoSGBM::MODE_SGBM_3WAY;
}

void ToGrey(const cv::Mat& image, cv::Mat* grey) {
  if (image.channels() == 1) {
    *grey = image;
  } else {
    cv::cvtColor(image, *grey, cv::COLOR_BGR2GRAY);
  }
}

}  // namespace

std::string StereoMatcherOptions::Validate() const {
  if (min_disparity < 0) return FieldError("min_disparity", min_disparity, "must be >= 0");
  if (num_disparities < 16 || num_disparities % 16 != 0 || num_disparities > 512) {
    return FieldError("num_disparities", num_disparities, "must be a multiple of 16 in [16, 512]");
  }
  if (block_size < 1 || block_size % 2 == 0 || block_size > 31) {
    return FieldError("block_size", block_size, "must be odd in [1, 31]");
  }
  if (p1 < 0) return FieldError("p1", p1, "must be >= 0");
  if (p2 <= p1) return FieldError("p2", p2, "must be > p1");
  if (pre_filter_cap < 1 || pre_filter_cap > 63) {
    return FieldError("pre_filter_cap", pre_filter_cap, "must be in [1, 63]");
  }
  if (uniqueness_ratio < 0 || uniqueness_ratio > 100) {
    return FieldError("uniqueness_ratio", uniqueness_ratio, "must be in [0, 100] %");
  }
  if (speckle_window_size < 0) {
    return FieldError("speckle_window_size", speckle_window_size, "must be >= 0");
  }
  if (speckle_range < 0) return FieldError("speckle_range", speckle_range, "must be >= 0");
  if (std::string e = refine.Validate(); !e.empty()) return "refine." + e;
  return "";
}

StereoMatcher::StereoMatcher(const StereoMatcherOptions& options)
    : options_(ValidOrThrow(options, "StereoMatcherOptions")), refiner_(options_.refine) {
  const int area = options_.block_size * options_.block_size;
  sgbm_ = cv::StereoSGBM::create(options_.min_disparity, options_.num_disparities,
                                 options_.block_size, options_.p1 * area, options_.p2 * area,
                                 options_.disp12_max_diff, options_.pre_filter_cap,
                                 options_.uniqueness_ratio, options_.speckle_window_size,
                                 options_.speckle_range, OpenCvMode(options_.mode));
}

cv::Mat StereoMatcher::Disparity(const cv::Mat& left, const cv::Mat& right) {
  ToGrey(left, &left_grey_);
  ToGrey(right, &right_grey_);
  sgbm_->compute(left_grey_, right_grey_, fixed_point_);
  // opencv gives 16 x disparity in CV_16S, and (min_disparity - 1) * 16 where it found none
  const short invalid = static_cast<short>((options_.min_disparity - 1) * 16);
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  cv::Mat disparity(fixed_point_.size(), CV_32F);
  cv::parallel_for_(cv::Range(0, disparity.rows), [&](const cv::Range& rows) {
    for (int row = rows.start; row < rows.end; ++row) {
      const short* in = fixed_point_.ptr<short>(row);
      float* out = disparity.ptr<float>(row);
      for (int col = 0; col < disparity.cols; ++col) {
        out[col] = in[col] <= invalid ? kNaN : in[col] / 16.0f;
      }
    }
  });
  refiner_.Refine(left_grey_, right_grey_, &disparity);
  return disparity;
}

cv::Mat StereoMatcher::Depth(const cv::Mat& left, const cv::Mat& right, double focal,
                             double baseline, double d_min, double d_max) {
  cv::Mat depth = Disparity(left, right);
  const double fb = focal * baseline;
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  cv::parallel_for_(cv::Range(0, depth.rows), [&](const cv::Range& rows) {
    for (int row = rows.start; row < rows.end; ++row) {
      float* z = depth.ptr<float>(row);
      for (int col = 0; col < depth.cols; ++col) {
        // zero disparity is a point at infinity; NaN fails the comparison and stays NaN
        const double d = z[col];
        const double depth_m = d > 0.0 ? fb / d : kNaN;
        z[col] = depth_m >= d_min && depth_m <= d_max ? static_cast<float>(depth_m) : kNaN;
      }
    }
  });
  return depth;
}

}  // namespace lander::render
