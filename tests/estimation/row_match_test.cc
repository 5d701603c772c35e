#include "autonomy/estimation/row_match.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/random_stream.h"

namespace lander::estimation {
namespace {

// smooth random texture, and the same texture seen d px further left (a right view of a
// fronto-parallel plane at disparity d), resampled bilinearly
struct Pair {
  cv::Mat left, right;
};

Pair Shifted(double disparity) {
  cv::Mat noise(120, 200, CV_32F);
  RandomStream random(3, "row_match");
  for (int r = 0; r < noise.rows; ++r) {
    for (int c = 0; c < noise.cols; ++c)
      noise.at<float>(r, c) = static_cast<float>(random.Gaussian());
  }
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 2.0);
  cv::normalize(noise, noise, 0, 255, cv::NORM_MINMAX);
  Pair p;
  noise.convertTo(p.left, CV_8UC1);
  // right(u) = left(u + d)
  const cv::Matx23d shift(1, 0, disparity, 0, 1, 0);
  cv::Mat right;
  cv::warpAffine(noise, right, shift, noise.size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                 cv::BORDER_REFLECT);
  right.convertTo(p.right, CV_8UC1);
  return p;
}

TEST(RowMatch, RecoversASubPixelDisparity) {
  for (double d : {3.0, 5.25, 7.5, 12.8}) {
    const Pair p = Shifted(d);
    double sum = 0.0;
    int n = 0;
    for (int u = 60; u < 180; u += 10) {
      const double m = MatchAlongRow(p.left, p.right, u, 60, RowMatchOptions{});
      ASSERT_GT(m, 0.0) << "d " << d << " u " << u;
      EXPECT_NEAR(m, d, 0.25) << "d " << d << " u " << u;
      sum += m;
      ++n;
    }
    // the parabola's bias averages out over many points
    EXPECT_NEAR(sum / n, d, 0.1) << d;
  }
}

TEST(RowMatch, AUniformPatchHasNoMatch) {
  const cv::Mat flat(120, 200, CV_8UC1, cv::Scalar(128));
  EXPECT_LT(MatchAlongRow(flat, flat, 100, 60, RowMatchOptions{}), 0.0);
}

TEST(RowMatch, APatchLeavingTheImageHasNoMatch) {
  const Pair p = Shifted(5.0);
  EXPECT_LT(MatchAlongRow(p.left, p.right, 100, 2, RowMatchOptions{}), 0.0);
  EXPECT_LT(MatchAlongRow(p.left, p.right, 196, 60, RowMatchOptions{}), 0.0);
}

}  // namespace
}  // namespace lander::estimation
