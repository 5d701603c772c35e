// the ground truth's north-up raster as perception's south-up grid.
#include "app/scoring/safety_grid.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lander::scoring {
namespace {

// 10 x 8 m at 0.05 m: level in the north (y > 0), a 30 degree ramp in the south
worlds::GroundTruth NorthFlatSouthSteep() {
  worlds::MapFrame frame;
  frame.x_min = -5.0;
  frame.y_max = 3.0;
  frame.cell = 0.05;
  frame.cols = 200;
  frame.rows = 160;
  cv::Mat height(frame.rows, frame.cols, CV_32F);
  for (int r = 0; r < frame.rows; ++r) {
    for (int c = 0; c < frame.cols; ++c) {
      const double y = frame.CellCentre(r, c).y();
      height.at<float>(r, c) = static_cast<float>(y > 0.0 ? 0.0 : -y * std::tan(M_PI / 6.0));
    }
  }
  return worlds::GroundTruth::FromHeightMap(height, frame, worlds::GroundTruthOptions{});
}

TEST(SafetyGridFromTruth, RowsRunNorthwardsFromTheSouthernEdge) {
  const worlds::GroundTruth truth = NorthFlatSouthSteep();
  const perception::SafetyGrid grid = SafetyGridFromTruth(truth);
  EXPECT_EQ(grid.Validate(), "");
  EXPECT_DOUBLE_EQ(grid.resolution, 0.05);
  EXPECT_NEAR(grid.origin_W.x(), -5.0, 1e-12);
  EXPECT_NEAR(grid.origin_W.y(), 3.0 - 160 * 0.05, 1e-12);
  EXPECT_EQ(grid.safe.size(), cv::Size(200, 160));
  EXPECT_TRUE(grid.seen.empty());
  // every cell of the grid says what the truth says at its centre
  int safe = 0;
  for (int r = 0; r < grid.safe.rows; ++r) {
    for (int c = 0; c < grid.safe.cols; ++c) {
      const double x = grid.origin_W.x() + (c + 0.5) * grid.resolution;
      const double y = grid.origin_W.y() + (r + 0.5) * grid.resolution;
      ASSERT_EQ(grid.safe.at<uint8_t>(r, c) != 0, truth.SafeAt(x, y)) << r << " " << c;
      safe += grid.safe.at<uint8_t>(r, c) != 0;
    }
  }
  // the flat north holds safe cells, the ramp none: a flip would put them in the low rows
  EXPECT_GT(safe, 1000);
  EXPECT_TRUE(truth.SafeAt(0.0, 1.5));
  EXPECT_FALSE(truth.SafeAt(0.0, -2.5));
  EXPECT_EQ(cv::countNonZero(grid.safe.rowRange(0, 80)), 0);  // y < -1: the ramp
  EXPECT_GT(cv::countNonZero(grid.safe.rowRange(110, 140)), 0);
}

TEST(SafetyGridFromTruth, SitesAreScoredWhereTheyStand) {
  const perception::SafetyGrid grid = SafetyGridFromTruth(NorthFlatSouthSteep());
  perception::LandingSite north, south;
  north.p_W = {0.0, 1.5, 0.0};
  south.p_W = {0.0, -2.5, 1.44};
  const perception::SiteEvaluation e = perception::EvaluateSites({north, south}, grid, 0.5);
  EXPECT_EQ(e.sites, 2);
  EXPECT_EQ(e.safe_sites, 1);
  EXPECT_EQ(e.safe_regions, 1);
  EXPECT_EQ(e.regions_with_site, 1);
}

}  // namespace
}  // namespace lander::scoring
