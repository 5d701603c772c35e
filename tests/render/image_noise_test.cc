// the image sensor's photometric noise: its variance against the model at known levels, the
// auto-exposure gain, and determinism per seed.
#include "render/image_noise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>

namespace lander::render {
namespace {

// mean and variance (DN, DN^2) of every sample of an 8-bit image
std::pair<double, double> Moments(const cv::Mat& image) {
  cv::Scalar mean, sigma;
  cv::meanStdDev(image.reshape(1), mean, sigma);
  return {mean[0], sigma[0] * sigma[0]};
}

TEST(ImageNoise, DefaultsAreValidAndBadValuesNamed) {
  EXPECT_EQ(ImageNoiseOptions{}.Validate(), "");
  ImageNoiseOptions o;
  o.read_noise = -1;
  EXPECT_NE(o.Validate().find("read_noise"), std::string::npos);
  o = {};
  o.conversion_gain = std::nan("");
  EXPECT_NE(o.Validate().find("conversion_gain"), std::string::npos);
  o = {};
  o.max_gain = 0.1;
  EXPECT_NE(o.Validate().find("max_gain"), std::string::npos);
}

// shot noise grows with the level (variance k I), read noise does not (r^2): EMVA 1288's
// photon transfer curve, sample by sample
TEST(ImageNoise, VarianceFollowsShotPlusReadNoiseAtEachLevel) {
  ImageNoiseOptions options;
  RandomStream stream(1, "test");
  for (int level : {20, 60, 128, 200}) {
    cv::Mat image(480, 640, CV_8UC3, cv::Scalar::all(level));
    AddImageNoise(options, 1.0, stream, &image);
    const auto [mean, variance] = Moments(image);
    // rounding to whole DN adds 1/12 DN^2
    const double expected =
        options.conversion_gain * level + options.read_noise * options.read_noise + 1.0 / 12;
    std::printf("  measured: level %d DN: noise %.2f DN (model %.2f)\n", level, std::sqrt(variance),
                std::sqrt(expected));
    EXPECT_NEAR(mean, level, 0.02);
    EXPECT_NEAR(variance, expected, 0.03 * expected);
  }
}

TEST(ImageNoise, AutoExposureBringsTheMeanToTheTargetAndTheNoiseGrowsWithTheGain) {
  ImageNoiseOptions options;
  options.auto_exposure = true;
  cv::Mat dark(480, 640, CV_8UC3, cv::Scalar::all(40));
  const double gain = ExposureGain(options, dark);
  EXPECT_NEAR(gain, options.target_mean / 40.0, 1e-12);
  RandomStream stream(2, "test");
  AddImageNoise(options, gain, stream, &dark);
  const auto [mean, variance] = Moments(dark);
  EXPECT_NEAR(mean, options.target_mean, 0.1);
  const double expected = gain * options.conversion_gain * options.target_mean +
                          gain * gain * options.read_noise * options.read_noise + 1.0 / 12;
  EXPECT_NEAR(variance, expected, 0.03 * expected);
  // a black view asks for the most gain there is; off, the gain is one
  EXPECT_EQ(ExposureGain(options, cv::Mat(4, 4, CV_8UC1, cv::Scalar(0))), options.max_gain);
  options.auto_exposure = false;
  EXPECT_EQ(ExposureGain(options, dark), 1.0);
}

TEST(ImageNoise, SameSeedSameNoiseAndDisabledIsTheIdentity) {
  ImageNoiseOptions options;
  cv::Mat a(48, 64, CV_8UC3, cv::Scalar(10, 100, 250)), b = a.clone(), c = a.clone();
  RandomStream sa(3, "render.image_noise"), sb(3, "render.image_noise"),
      sc(4, "render.image_noise");
  AddImageNoise(options, 1.0, sa, &a);
  AddImageNoise(options, 1.0, sb, &b);
  AddImageNoise(options, 1.0, sc, &c);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a, c, cv::NORM_INF), 0.0);
  options.enabled = false;
  cv::Mat d(48, 64, CV_8UC3, cv::Scalar(10, 100, 250)), e = d.clone();
  AddImageNoise(options, 1.0, sa, &d);
  EXPECT_EQ(cv::norm(d, e, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace lander::render
