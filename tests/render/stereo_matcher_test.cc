// the matcher on synthetic rectified pairs with a known, constant disparity.
#include "render/stereo_matcher.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/random_stream.h"

namespace lander::render {
namespace {

// a band-limited random pattern (sum of plane waves up to 0.25 cycles/px), sampled with the
// whole image shifted by `shift` px along x; right(x) = pattern(x + d) makes left(x) =
// right(x - d), a pair of disparity d
cv::Mat Pattern(double shift) {
  RandomStream stream(9, "matcher_test.pattern");
  struct Wave {
    double kx, ky, phase, amplitude;
  };
  std::vector<Wave> waves;
  for (int i = 0; i < 40; ++i) {
    const double f = 0.02 + 0.23 * stream.Uniform(), angle = 2.0 * M_PI * stream.Uniform();
    waves.push_back({2 * M_PI * f * std::cos(angle), 2 * M_PI * f * std::sin(angle),
                     2 * M_PI * stream.Uniform(), 0.5 + stream.Uniform()});
  }
  cv::Mat image(240, 320, CV_8U);
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      double v = 0.0;
      for (const Wave& w : waves)
        v += w.amplitude * std::sin(w.kx * (x + shift) + w.ky * y + w.phase);
      image.at<uint8_t>(y, x) = cv::saturate_cast<uint8_t>(128.0 + 14.0 * v);
    }
  }
  return image;
}

// median over the pixels with a disparity, and their fraction of the image right of the
// search band (where a match can exist)
std::pair<double, double> MedianAndCoverage(const cv::Mat& disparity, int band) {
  std::vector<float> v;
  for (int y = 0; y < disparity.rows; ++y) {
    for (int x = band; x < disparity.cols; ++x) {
      if (!std::isnan(disparity.at<float>(y, x))) v.push_back(disparity.at<float>(y, x));
    }
  }
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return {v[v.size() / 2],
          static_cast<double>(v.size()) / (disparity.rows * (disparity.cols - band))};
}

TEST(StereoMatcher, RecoversAKnownDisparityToSubpixelPrecision) {
  const cv::Mat left = Pattern(0.0);
  StereoMatcher matcher(StereoMatcherOptions{});
  for (double d : {3.0, 4.25, 4.5, 4.75, 12.4, 30.6}) {
    const auto [median, coverage] =
        MedianAndCoverage(matcher.Disparity(left, Pattern(d)), matcher.options().num_disparities);
    EXPECT_NEAR(median, d, 0.05) << "disparity " << d;
    EXPECT_GT(coverage, 0.95) << "disparity " << d;
  }
}

TEST(StereoMatcher, WithoutRefinementSgbmLocksToWholePixels) {
  // the reason for the refinement: sgbm's own subpixel estimate is pulled towards integers
  StereoMatcherOptions options;
  options.refine.iterations = 0;
  StereoMatcher matcher(options);
  const double d = 4.75;
  const auto [median, coverage] =
      MedianAndCoverage(matcher.Disparity(Pattern(0.0), Pattern(d)), options.num_disparities);
  EXPECT_GT(std::abs(median - d), 0.1);
}

TEST(StereoMatcher, DepthIsFocalTimesBaselineOverDisparity) {
  StereoMatcher matcher(StereoMatcherOptions{});
  const double focal = 415.69, baseline = 0.12, d = 6.5;
  const cv::Mat depth = matcher.Depth(Pattern(0.0), Pattern(d), focal, baseline, 0.05, 20.0);
  const auto [median, coverage] = MedianAndCoverage(depth, matcher.options().num_disparities);
  EXPECT_NEAR(median, focal * baseline / d, 0.005 * focal * baseline / d);
  // the search band at the left edge has no match in the right image
  for (int y = 0; y < depth.rows; ++y) EXPECT_TRUE(std::isnan(depth.at<float>(y, 0)));
  // a range that excludes the true depth leaves nothing valid
  const cv::Mat clipped = matcher.Depth(Pattern(0.0), Pattern(d), focal, baseline, 0.05, 5.0);
  EXPECT_EQ(cv::countNonZero(clipped == clipped), 0);
}

TEST(StereoMatcher, InvalidOptionsThrowNamingTheField) {
  StereoMatcherOptions options;
  options.block_size = 2;
  try {
    StereoMatcher matcher(options);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("block_size = 2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace lander::render
