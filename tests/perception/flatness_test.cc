#include "autonomy/perception/flatness.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "autonomy/perception/depth_accuracy.h"

namespace lander::perception {
namespace {

struct Flat {
  FlatnessStats stats;
  cv::Mat edges, j_fl;
};

Flat RunFlatness(const cv::Mat& depth_in, const FlatnessOptions& options = {}) {
  cv::Mat depth, valid, j_de, quantised, free_space;
  Flat f;
  const DepthStats range = ComputeDepthAccuracy(depth_in, 0.05, 20.0, depth, valid, j_de);
  f.stats = ComputeFlatness(depth, valid, range, options, quantised, f.edges, free_space, f.j_fl);
  return f;
}

// depth rising along u by slope_per_px, plus a step of step_m at column step_at
cv::Mat Ramp(double slope_per_px, double step_m = 0.0, int step_at = 1 << 30) {
  cv::Mat d(120, 160, CV_32F);
  for (int v = 0; v < d.rows; ++v)
    for (int u = 0; u < d.cols; ++u)
      d.at<float>(v, u) =
          static_cast<float>(10.0 + slope_per_px * u + (u >= step_at ? step_m : 0.0));
  return d;
}

TEST(Flatness, ADepthStepAtTheEdgeThresholdIsAnEdge) {
  const Flat f = RunFlatness(Ramp(0.0, 0.10, 80));
  EXPECT_GT(cv::countNonZero(f.edges.col(79) | f.edges.col(80)), 100);
  EXPECT_LE(f.j_fl.at<float>(60, 80), 1.0f);
  EXPECT_NEAR(f.j_fl.at<float>(60, 40), 40.0f, 1.0f);  // eq. 2: Euclidean distance in px
}

TEST(Flatness, SmallerStepsAndSmoothSlopesAreNotEdges) {
  EXPECT_EQ(cv::countNonZero(RunFlatness(Ramp(0.0, 0.03, 80)).edges), 0);
  // a smooth slope of 1 cm per pixel spans 1.6 m: 6 mm quantisation, a one-level staircase
  const Flat slope = RunFlatness(Ramp(0.01));
  EXPECT_NEAR(slope.stats.step, 1.59 / 255.0, 1e-4);
  EXPECT_EQ(cv::countNonZero(slope.edges), 0);
}

TEST(Flatness, QuantisationCoarsensGracefullyOnDeepScenes) {
  // 19 m of depth span over 2000 px: 7.5 cm a grey level, a one-level staircase every ~8 px
  cv::Mat d(20, 2000, CV_32F);
  for (int v = 0; v < d.rows; ++v)
    for (int u = 0; u < d.cols; ++u) d.at<float>(v, u) = 1.0f + 0.0095f * static_cast<float>(u);
  const Flat deep = RunFlatness(d);
  EXPECT_GT(deep.stats.step, 0.07);
  // 4 * 0.05 / 0.075 would be under the staircase's response: the floor holds
  EXPECT_DOUBLE_EQ(deep.stats.low_grey, 6.0);
  EXPECT_EQ(cv::countNonZero(deep.edges), 0) << "a smooth slope must not break into edges";
}

TEST(Flatness, InvalidPixelsAreEdgesAndAFrameWithoutEdgesIsCapped) {
  cv::Mat d = Ramp(0.0);
  Flat none = RunFlatness(d);
  EXPECT_FLOAT_EQ(none.j_fl.at<float>(0, 0), static_cast<float>(std::hypot(120, 160)));
  d.at<float>(60, 80) = std::nanf("");
  const Flat hole = RunFlatness(d);
  EXPECT_FLOAT_EQ(hole.j_fl.at<float>(60, 80), 0.0f);
  EXPECT_NEAR(hole.j_fl.at<float>(60, 90), 10.0f, 1e-3);
}

// the cap is a clearance in metres: at 10 m depth, full_clearance 200 px m is 20 px; nearer an
// edge eq. 2's distance stands, and the frame's range ends at the cap
TEST(Flatness, TheFullClearanceCapsTheDistanceAtAClearanceInMetres) {
  FlatnessOptions options;
  options.full_clearance = 200.0;
  const Flat f = RunFlatness(Ramp(0.0, 0.10, 80), options);
  EXPECT_NEAR(f.j_fl.at<float>(60, 70), 10.0f, 1.0f);  // 10 px from the step: as eq. 2
  EXPECT_FLOAT_EQ(f.j_fl.at<float>(60, 20), 20.0f);    // 60 px from it: the cap
  EXPECT_FLOAT_EQ(f.stats.max, 20.0f);
  // the far side of the step is 0.1 m deeper, so its cap is a little shorter in px
  EXPECT_NEAR(f.j_fl.at<float>(60, 140), 200.0 / 10.1, 1e-4);
}

}  // namespace
}  // namespace lander::perception
