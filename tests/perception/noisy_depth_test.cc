// the paper's detector on noisy depth: analytic scenes seen from 10 m through a stereo camera's
// noise model (disparity noise sigma_d, so sigma_z = z^2 sigma_d / (f B)), against their known
// slopes and steps. the geometry is then estimated at the footprint's scale (surface_scale.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>
#include <vector>

#include "autonomy/perception/paper_detector.h"
#include "autonomy/perception/surface_scale.h"
#include "tests/support/camera_poses.h"
#include "tests/support/detector_frame.h"
#include "tests/support/ray_caster.h"
#include "tests/support/stereo_noise.h"

namespace lander::perception {
namespace {

using test_support::Box;
using test_support::LookingDown;
using test_support::Plane;
using test_support::RenderDepth;
using test_support::Scene;
using test_support::TiltedPlane;
using test_support::WithLayers;

constexpr double kFootprint = 0.5;  // m
constexpr double kBaseline = 0.12;  // m, the simulator's rig (a ZED's)
// px: a ZED-class matcher on real images; at 10 m, f = 416 px: sigma_z = 0.2 m, 8 px widths
constexpr double kDisparitySigma = 0.1;

FrameInput NoisyFrame(const Scene& scene, const msgs::CameraIntrinsics& k,
                      const Eigen::Isometry3d& T_W_C, uint32_t seed = 1) {
  FrameInput in = test_support::SceneFrame(scene, k, T_W_C, kFootprint);
  test_support::AddStereoNoise(in.depth, k.fx, kBaseline, kDisparitySigma, seed);
  return in;
}

TEST(NoisyDepth, AFiveDegreePlaneIsSafeAndItsSlopeIsMeasured) {
  const auto k = msgs::CameraIntrinsics::FromFovy(640, 480, 60.0);
  PaperDetector detector(WithLayers());
  for (const double roll : {0.0, 10.0}) {
    const FrameResult r =
        detector.Detect(NoisyFrame({{TiltedPlane(5.0)}, {}, {}}, k, LookingDown({0, 0, 10}, roll)));
    ASSERT_EQ(r.status, FrameStatus::kOk) << r.message;
    // the premise: on the raw depth a 5 px normal is noise (sigma_slope ~ 80 deg here)
    EXPECT_GT(r.raw_slope_noise_deg, 15.0);
    EXPECT_GT(r.smoothing_box, 1);
    EXPECT_LE(r.slope_noise_deg, 2.0);
    // sites over much of it, as on exact depth (a 4 sigma bumps test still fires a few times a
    // frame on noise, and J_FL is min-max normalised around those)
    EXPECT_GT(r.candidate_pixels, k.width * k.height / 4) << r.message;
    ASSERT_FALSE(r.dense.empty());
    double sum = 0.0, sum2 = 0.0;
    for (const DenseSite& s : r.dense) {
      sum += s.slope_deg - 5.0;
      sum2 += (s.slope_deg - 5.0) * (s.slope_deg - 5.0);
    }
    // unbiased, and the error's spread is the 1-sigma bound of max_slope_noise_deg
    const double n = static_cast<double>(r.dense.size());
    EXPECT_NEAR(sum / n, 0.0, 0.5) << "roll " << roll;
    EXPECT_LE(std::sqrt(sum2 / n), 2.0) << "roll " << roll;
  }
}

TEST(NoisyDepth, ATwentyFiveDegreePlaneIsNot) {
  const auto k = msgs::CameraIntrinsics::FromFovy(640, 480, 60.0);
  PaperDetector detector;
  for (const double roll : {0.0, 10.0}) {
    const FrameResult r = detector.Detect(
        NoisyFrame({{TiltedPlane(25.0)}, {}, {}}, k, LookingDown({0, 0, 10}, roll)));
    ASSERT_EQ(r.status, FrameStatus::kOk) << r.message;
    EXPECT_GT(r.smoothing_box, 1);
    EXPECT_EQ(r.candidate_pixels, 0) << "roll " << roll;
    EXPECT_TRUE(r.dense.empty());
  }
}

TEST(NoisyDepth, AThirtyCentimetreStepIsAnEdgeNoFootprintCrosses) {
  const auto k = msgs::CameraIntrinsics::FromFovy(640, 480, 60.0);
  const Eigen::Isometry3d T_W_C = LookingDown({0, 0, 10});
  // ground at z = 0 for x < 0, a 0.3 m higher level for x >= 0
  const Scene scene{{Plane{}}, {Box{{0.0, -50.0, 0.0}, {50.0, 50.0, 0.3}}}, {}};
  const cv::Mat exact = RenderDepth(scene, k, T_W_C);
  PaperDetector detector(WithLayers());
  const FrameResult r = detector.Detect(NoisyFrame(scene, k, T_W_C));
  ASSERT_EQ(r.status, FrameStatus::kOk) << r.message;
  EXPECT_GT(r.smoothing_box, 1);
  // a pixel's width at the ground: where the step lies is known to a pixel
  const double pixel_m = 10.0 / k.fx;
  int low = 0, high = 0;
  double closest = 1e9;
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      if (!r.candidate_mask.at<uint8_t>(v, u)) continue;
      const Eigen::Vector3d p = test_support::PixelToWorld(k, T_W_C, u, v, exact.at<float>(v, u));
      (p.x() < 0.0 ? low : high)++;
      closest = std::min(closest, std::abs(p.x()));
    }
  EXPECT_GE(closest, kFootprint - pixel_m) << "a footprint reaches over the step";
  // both levels are wide open ground: sites on each
  EXPECT_GT(low, 10000);
  EXPECT_GT(high, 10000);
  // and the sites sit at their level's height (the averaged depth: ~1 cm noise)
  for (const DenseSite& s : r.dense) EXPECT_NEAR(s.p_W.z(), s.p_W.x() < 0.0 ? 0.0 : 0.3, 0.05);
}

// as on exact depth: unknown ground may hold an obstacle (a matcher drops occluded ground and
// thin things its speckle filter removed), so every hole, however small, keeps a footprint away
TEST(NoisyDepth, HolesNeverBecomeSitesAndKeepAFootprintAway) {
  const auto k = msgs::CameraIntrinsics::FromFovy(640, 480, 60.0);
  FrameInput in = NoisyFrame({{Plane{}}, {}, {}}, k, LookingDown({0, 0, 10}));
  cv::circle(in.depth, {200, 240}, 30, cv::Scalar(std::nan("")), cv::FILLED);
  for (int i = 0; i < 12; ++i)
    in.depth.at<float>(40 + (i * 37) % 400, 330 + (i * 91) % 280) = std::nanf("");
  // a low threshold leaves the footprint filter as the binding test
  PaperDetectorOptions options = WithLayers();
  options.threshold = 0.3;
  PaperDetector detector(options);
  const FrameResult r = detector.Detect(in);
  ASSERT_EQ(r.status, FrameStatus::kOk) << r.message;
  ASSERT_GT(r.smoothing_box, 1);
  ASSERT_GT(r.candidate_pixels, 0);

  cv::Mat valid(in.depth.size(), CV_8U);
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u)
      valid.at<uint8_t>(v, u) = std::isnan(in.depth.at<float>(v, u)) ? 0 : 255;
  const float radius_px = static_cast<float>(k.fx * kFootprint / 10.0);
  ASSERT_NO_FATAL_FAILURE(
      test_support::ExpectCandidatesClearOfHoles(r.candidate_mask, valid, radius_px));
}

TEST(NoisyDepth, OnExactDepthTheDetectorIsUnchanged) {
  const auto k = msgs::CameraIntrinsics::FromFovy(640, 480, 60.0);
  Scene world;
  world.planes.push_back(Plane{});
  world.columns = test_support::RandomColumns({-7.5, -5.5}, 30, 55, 0.2, 0.6, 11);
  world.boxes.push_back({{1.0, -4.0, 0.0}, {5.0, 0.0, 2.0}});
  world.boxes.push_back({{2.0, 2.0, 0.0}, {2.5, 2.5, 0.5}});
  const FrameInput in = test_support::SceneFrame(world, k, LookingDown({0.0, 0.0, 10.0}, 3.0));
  PaperDetectorOptions off = WithLayers();
  off.max_slope_noise_deg = 0.0;  // eq. 3-4 on the raw depth, always
  PaperDetector adaptive(WithLayers()), raw(off);
  const FrameResult a = adaptive.Detect(in), b = raw.Detect(in);
  ASSERT_EQ(a.status, FrameStatus::kOk) << a.message;
  EXPECT_EQ(a.smoothing_box, 1);
  EXPECT_LT(a.raw_slope_noise_deg, 0.5);
  EXPECT_EQ(cv::norm(a.candidate_mask, b.candidate_mask, cv::NORM_INF), 0.0);
  ASSERT_EQ(a.dense.size(), b.dense.size());
  for (size_t i = 0; i < a.dense.size(); ++i) EXPECT_EQ(a.dense[i].p_W, b.dense[i].p_W);
}

// i.i.d. gaussian depth noise of sigma on a level plane at depth D: the raw slope noise of a
// lag-2 difference is sqrt(2) sigma f / (2 D), and over boxes of side b it is
// sqrt(2) (sigma / b) f / ((b + 1) D); the chosen box is the smallest odd one within the bound
TEST(SurfaceScale, MeasuresTheSlopeNoiseOfKnownNoiseAndPicksTheSmallestBoxWithinTheBound) {
  const auto k = msgs::CameraIntrinsics::FromFovy(640, 480, 60.0);
  const double depth = 10.0, sigma = 0.05;
  cv::Mat d(k.height, k.width, CV_32F);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, sigma);
  for (int v = 0; v < d.rows; ++v)
    for (int u = 0; u < d.cols; ++u) d.at<float>(v, u) = static_cast<float>(depth + noise(rng));
  SurfaceScaleOptions options;
  options.focal_px = k.fx;
  options.footprint_radius = kFootprint;
  SurfaceScaleWork work;
  const SurfaceScale s = ChooseSurfaceScale(d, options, work);
  EXPECT_TRUE(work.has_integrals);
  const double px = depth / k.fx;  // m per pixel on the ground
  const auto predicted = [&](int b) { return std::sqrt(2.0) * (sigma / b) / ((b + 1) * px); };
  EXPECT_NEAR(s.raw_slope_noise, predicted(1), 0.05 * predicted(1));
  int expected = 3;
  while (predicted(expected) > options.max_slope_noise) expected += 2;
  EXPECT_EQ(s.box, expected);
  EXPECT_NEAR(s.slope_noise, predicted(expected), 0.1 * predicted(expected));
  EXPECT_LE(s.slope_noise, options.max_slope_noise);
  // the cap: the footprint's radius in px at that depth, odd
  EXPECT_EQ(s.largest_box, 19);  // floor(416 * 0.5 / 10) = 20

  // the smoothed depth is the box mean: unbiased, sigma / b
  cv::Mat smoothed, valid;
  SmoothDepth(work, s.box, smoothed, valid);
  EXPECT_EQ(cv::countNonZero(valid), k.width * k.height);
  cv::Scalar mean, stddev;  // away from the border, where the boxes are clipped
  const int r = s.box / 2;
  cv::meanStdDev(smoothed(cv::Rect(r, r, k.width - 2 * r, k.height - 2 * r)), mean, stddev);
  EXPECT_NEAR(mean[0], depth, 1e-3);
  EXPECT_NEAR(stddev[0], sigma / s.box, 0.15 * sigma / s.box);
}

TEST(SurfaceScale, ExactDepthNeedsNoAveraging) {
  const auto k = msgs::CameraIntrinsics::FromFovy(320, 240, 60.0);
  const cv::Mat d = RenderDepth({{TiltedPlane(20.0)}, {}, {}}, k, LookingDown({0, 0, 10}, 5.0));
  SurfaceScaleOptions options;
  options.focal_px = k.fx;
  SurfaceScaleWork work;
  const SurfaceScale s = ChooseSurfaceScale(d, options, work);
  EXPECT_EQ(s.box, 1);
  EXPECT_LT(s.raw_slope_noise, 0.01);
  EXPECT_FALSE(work.has_integrals) << "no integral images are made for exact depth";
}

}  // namespace
}  // namespace lander::perception
