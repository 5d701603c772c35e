#pragma once

#include <opencv2/calib3d.hpp>
#include <opencv2/core/mat.hpp>
#include <string>

#include "render/subpixel_refiner.h"

namespace lander::render {

// opencv's semi-global block matching on a rectified pair, left image as reference. the
// defaults are tuned for the downward 640x480 rig (f ~ 416 px, B = 0.12 m): disparity ~5 px at
// 10 m and ~25 px at 2 m. 32 disparities reach down to ~1.6 m, which covers the survey (10 m up,
// wall tops <= 4 m: <= 8 px) and the take-off altitude (3 m: 17 px); the matching cost grows with
// the range (48 reach ~1 m at ~1.3x the time)
struct StereoMatcherOptions {
  enum class Mode { kSgbm, kHh, kSgbm3Way, kHh4 };  // opencv's StereoSGBM modes
  Mode mode = Mode::kSgbm3Way;                      // 3-way: fastest, and parallel over rows
  int min_disparity = 0;                            // px, smallest disparity searched
  int num_disparities = 32;                         // px, search range; a multiple of 16
  int block_size = 5;                               // px, odd side of the matched block
  // smoothness penalties per unit disparity change (1 px / more), for one grey channel; scaled
  // by block_size^2 inside as opencv recommends
  int p1 = 8;
  int p2 = 32;
  int disp12_max_diff = 1;        // px, left-right consistency; < 0 turns the check off
  int pre_filter_cap = 31;        // clip of the x-derivative prefilter
  int uniqueness_ratio = 5;       // %, margin of the best match over the second best
  int speckle_window_size = 64;   // px, smaller disparity blobs are removed; 0 keeps them
  int speckle_range = 2;          // px, disparity variation within one blob
  SubpixelRefinerOptions refine;  // removes sgbm's pull towards whole-pixel disparities

  std::string Validate() const;
};

class StereoMatcher {
 public:
  // throws std::invalid_argument for invalid options
  explicit StereoMatcher(const StereoMatcherOptions& options);

  // disparity (px, CV_32F) of every pixel of the left image, NaN where no match was accepted,
  // refined to subpixel precision.
  // the images are CV_8UC3 (BGR) or CV_8UC1 of one size
  cv::Mat Disparity(const cv::Mat& left, const cv::Mat& right);

  // planar depth z = f B / d (m, CV_32F) of the left image, NaN where unmatched or outside
  // [d_min, d_max]; focal in px, baseline in m
  cv::Mat Depth(const cv::Mat& left, const cv::Mat& right, double focal, double baseline,
                double d_min, double d_max);

  const StereoMatcherOptions& options() const { return options_; }

 private:
  StereoMatcherOptions options_;
  cv::Ptr<cv::StereoSGBM> sgbm_;
  SubpixelRefiner refiner_;
  cv::Mat left_grey_, right_grey_, fixed_point_;  // work buffers, kept between frames
};

}  // namespace lander::render
