#include "autonomy/perception/evaluation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace lander::perception {
namespace {

LandingSite SiteAt(double x, double y) {
  LandingSite s;
  s.p_W = {x, y, 0};
  return s;
}

// 10 x 10 m at 0.1 m: two safe 3 x 3 m squares, everything else unsafe
SafetyGrid TwoSafeSquares() {
  SafetyGrid g;
  g.resolution = 0.1;
  g.safe = cv::Mat::zeros(100, 100, CV_8U);
  g.safe(cv::Rect(0, 0, 30, 30)).setTo(255);
  g.safe(cv::Rect(60, 60, 30, 30)).setTo(255);
  return g;
}

TEST(Evaluation, PrecisionAndRecallOnKnownRegions) {
  const SafetyGrid g = TwoSafeSquares();
  SiteEvaluation e = EvaluateSites({SiteAt(1.5, 1.5)}, g, 0.5);
  EXPECT_EQ(e.safe_regions, 2);
  EXPECT_DOUBLE_EQ(e.precision, 1.0);
  EXPECT_DOUBLE_EQ(e.recall, 0.5);
  // a site whose footprint leaves the square is not safe
  e = EvaluateSites({SiteAt(1.5, 1.5), SiteAt(2.9, 1.5), SiteAt(7.5, 7.5)}, g, 0.5);
  EXPECT_EQ(e.safe_sites, 2);
  EXPECT_NEAR(e.precision, 2.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(e.recall, 1.0);
}

TEST(Evaluation, OnlySeenRegionsCountForRecall) {
  SafetyGrid g = TwoSafeSquares();
  g.seen = cv::Mat::zeros(100, 100, CV_8U);
  g.seen(cv::Rect(0, 0, 50, 50)).setTo(255);
  const SiteEvaluation e = EvaluateSites({SiteAt(1.5, 1.5)}, g, 0.5);
  EXPECT_EQ(e.safe_regions, 1);
  EXPECT_DOUBLE_EQ(e.recall, 1.0);
}

TEST(Evaluation, RegionsNarrowerThanTheFootprintDoNotCount) {
  SafetyGrid g;
  g.safe = cv::Mat::zeros(100, 100, CV_8U);
  g.safe(cv::Rect(0, 0, 100, 5)).setTo(255);  // a 0.5 m strip: narrower than a 1 m footprint
  const SiteEvaluation e = EvaluateSites({}, g, 0.5);
  EXPECT_EQ(e.safe_regions, 0);
  // nothing to find and nothing claimed: neither figure is defined, and neither may read as 1
  EXPECT_TRUE(std::isnan(e.recall));
  EXPECT_TRUE(std::isnan(e.precision));
  g.resolution = -1;
  EXPECT_THROW(EvaluateSites({}, g, 0.5), std::invalid_argument);
}

// ground truth whose safe cells already account for the footprint (the worlds module's)
TEST(Evaluation, FootprintSafeCellsAreNotErodedAgain) {
  SafetyGrid g = TwoSafeSquares();
  g.safe_is_footprint = true;
  // 2.9 m lies inside the first square: safe here, though its footprint leaves the square
  const SiteEvaluation e =
      EvaluateSites({SiteAt(1.5, 1.5), SiteAt(2.9, 1.5), SiteAt(4.5, 4.5)}, g, 0.5);
  EXPECT_EQ(e.safe_sites, 2);
  EXPECT_NEAR(e.precision, 2.0 / 3.0, 1e-12);
  EXPECT_EQ(e.safe_regions, 2);
  EXPECT_DOUBLE_EQ(e.recall, 0.5);
}

TEST(Evaluation, FootprintSafeRegionsSmallerThanAFootprintDoNotCount) {
  SafetyGrid g;
  g.safe_is_footprint = true;
  g.safe = cv::Mat::zeros(100, 100, CV_8U);
  g.safe(cv::Rect(0, 0, 100, 5)).setTo(255);  // 5 m^2 of centres: the vehicle fits all along
  g.safe(cv::Rect(50, 50, 5, 5)).setTo(255);  // 0.25 m^2: less than a 0.5 m footprint's area
  const SiteEvaluation e = EvaluateSites({SiteAt(5.22, 5.22)}, g, 0.5);
  EXPECT_EQ(e.safe_regions, 1);
  EXPECT_EQ(e.safe_sites, 1);  // the site itself is on a safe centre
  EXPECT_DOUBLE_EQ(e.recall, 0.0);
}

}  // namespace
}  // namespace lander::perception
