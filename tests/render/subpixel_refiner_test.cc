// the gauss-newton refinement on its own: a known subpixel shift, and the same bytes whatever the
// number of threads.
#include "render/subpixel_refiner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>
#include <utility>
#include <vector>

namespace lander::render {
namespace {

// a smooth random texture, and the same texture moved left by `shift` px (linear interpolation
// of a finely sampled one), so left(x) = right(x - shift)
std::pair<cv::Mat, cv::Mat> ShiftedPair(double shift) {
  cv::RNG rng(3);
  cv::Mat left(120, 200, CV_8U), right(120, 200, CV_8U);
  std::vector<double> kx(12), phase(12), ky(12);
  for (int i = 0; i < 12; ++i) {
    kx[i] = rng.uniform(0.1, 1.2);
    ky[i] = rng.uniform(-0.5, 0.5);
    phase[i] = rng.uniform(0.0, 2.0 * M_PI);
  }
  const auto value = [&](double x, int y) {
    double v = 128.0;
    for (int i = 0; i < 12; ++i) v += 9.0 * std::sin(kx[i] * x + ky[i] * y + phase[i]);
    return cv::saturate_cast<uint8_t>(v);
  };
  for (int y = 0; y < left.rows; ++y) {
    for (int x = 0; x < left.cols; ++x) {
      left.at<uint8_t>(y, x) = value(x, y);
      right.at<uint8_t>(y, x) = value(x + shift, y);
    }
  }
  return {left, right};
}

TEST(SubpixelRefiner, MovesAWholePixelGuessTowardsTheTrueShift) {
  const double shift = 4.3;
  const auto [left, right] = ShiftedPair(shift);
  cv::Mat disparity(left.size(), CV_32F, cv::Scalar(4.0f));  // what pixel locking leaves
  SubpixelRefinerOptions options;
  options.iterations = 3;
  SubpixelRefiner(options).Refine(left, right, &disparity);
  // inside the image, away from the band where x - d leaves it
  const cv::Mat inner = disparity(cv::Rect(20, 10, 160, 100));
  EXPECT_NEAR(cv::mean(inner)[0], shift, 0.02);
}

TEST(SubpixelRefiner, SameBytesWithOneThreadOrMany) {
  const auto [left, right] = ShiftedPair(6.6);
  cv::Mat start(left.size(), CV_32F, cv::Scalar(7.0f));
  start(cv::Rect(50, 30, 20, 20)).setTo(std::numeric_limits<float>::quiet_NaN());
  SubpixelRefiner refiner{SubpixelRefinerOptions{}};
  cv::Mat serial = start.clone(), parallel = start.clone();
  const int threads = cv::getNumThreads();
  cv::setNumThreads(1);
  refiner.Refine(left, right, &serial);
  cv::setNumThreads(std::max(threads, 2));
  refiner.Refine(left, right, &parallel);
  cv::setNumThreads(threads);
  ASSERT_EQ(serial.total() * serial.elemSize(), parallel.total() * parallel.elemSize());
  EXPECT_EQ(std::memcmp(serial.data, parallel.data, serial.total() * serial.elemSize()), 0);
  // NaN stays NaN
  EXPECT_TRUE(std::isnan(serial.at<float>(40, 60)));
}

}  // namespace
}  // namespace lander::render
