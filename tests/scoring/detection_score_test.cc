// precision and recall of sites on a known grid, seen in part.
#include "app/scoring/detection_score.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/camera_poses.h"

namespace lander::scoring {
namespace {

perception::LandingSite SiteAt(double x, double y) {
  perception::LandingSite s;
  s.p_W = {x, y, 0.0};
  return s;
}

// 20 x 10 m at 0.1 m: two safe 4 x 4 m squares, west (x 1..5) and east (x 13..17), y 3..7
perception::SafetyGrid TwoSquares() {
  perception::SafetyGrid g;
  g.resolution = 0.1;
  g.safe = cv::Mat::zeros(100, 200, CV_8U);
  g.safe(cv::Rect(10, 30, 40, 40)).setTo(255);
  g.safe(cv::Rect(130, 30, 40, 40)).setTo(255);
  return g;
}

// seen: the western half of the grid, as a camera 10 m above x = 5, y = 5 covers it
// (15.4 x 11.5 m) on level ground
SeenMask WestSeen(const perception::SafetyGrid& g) {
  SeenMask seen(g, cv::Mat(g.safe.size(), CV_32F, cv::Scalar(0.0f)));
  msgs::CameraIntrinsics k;
  k.width = 640;
  k.height = 480;
  k.fx = k.fy = 415.6922;
  k.cx = 319.5;
  k.cy = 239.5;
  EXPECT_EQ(seen.Mark(k, test_support::LookingDown({5.0, 5.0, 10.0}), 0.05, 20.0).status,
            ScoringStatus::kOk);
  return seen;
}

TEST(ScoreDetection, CountsSitesAndSeenRegions) {
  const perception::SafetyGrid g = TwoSquares();
  const SeenMask seen = WestSeen(g);
  // one site in the middle of the west square, one on its edge (its cell safe, its footprint
  // not), one on unsafe ground, one off the grid
  const DetectionScore s = ScoreDetection(
      {SiteAt(3.0, 5.0), SiteAt(4.8, 5.0), SiteAt(9.0, 5.0), SiteAt(-3.0, 5.0)}, g, seen, 0.5);
  ASSERT_EQ(s.status, ScoringStatus::kOk) << s.message;
  EXPECT_EQ(s.evaluation.sites, 4);
  EXPECT_EQ(s.evaluation.safe_sites, 1);
  EXPECT_EQ(s.sites_off_grid, 1);
  EXPECT_DOUBLE_EQ(s.precision, 0.25);
  // the east square is unseen: one region counts, and it holds a site
  EXPECT_EQ(s.evaluation.safe_regions, 1);
  EXPECT_DOUBLE_EQ(s.recall, 1.0);
  EXPECT_EQ(s.safe_cells, 2 * 40 * 40);
  EXPECT_EQ(s.seen_safe_cells, 40 * 40);
  EXPECT_EQ(s.seen_cells, seen.SeenCells());
  EXPECT_DOUBLE_EQ(s.cell_area, 0.01);

  // when a safe cell already stands for a safe footprint (worlds' truth), the edge site is safe
  perception::SafetyGrid footprint_truth = g;
  footprint_truth.safe_is_footprint = true;
  EXPECT_EQ(ScoreDetection({SiteAt(3.0, 5.0), SiteAt(4.8, 5.0)}, footprint_truth, seen, 0.5)
                .evaluation.safe_sites,
            2);

  // a site only in the unseen square: right, but the seen region is missed
  const DetectionScore missed = ScoreDetection({SiteAt(15.0, 5.0)}, g, seen, 0.5);
  EXPECT_DOUBLE_EQ(missed.precision, 1.0);
  EXPECT_DOUBLE_EQ(missed.recall, 0.0);
}

TEST(ScoreDetection, NoSitesHaveNoPrecisionAndNothingCoveredHasNoRecall) {
  const perception::SafetyGrid g = TwoSquares();
  const SeenMask seen = WestSeen(g);
  // a detector that claims nothing is not precise: precision is undefined, recall is 0
  const DetectionScore none = ScoreDetection({}, g, seen, 0.5);
  ASSERT_EQ(none.status, ScoringStatus::kOk) << none.message;
  EXPECT_TRUE(std::isnan(none.precision));
  EXPECT_DOUBLE_EQ(none.recall, 0.0);
  // a view that covered no safe region says nothing of recall
  const SeenMask blind(g, cv::Mat(g.safe.size(), CV_32F, cv::Scalar(0.0f)));
  const DetectionScore unseen = ScoreDetection({SiteAt(3.0, 5.0)}, g, blind, 0.5);
  EXPECT_DOUBLE_EQ(unseen.precision, 1.0);
  EXPECT_TRUE(std::isnan(unseen.recall));
}

TEST(ScoreDetection, BadInputIsNamedNotThrown) {
  const perception::SafetyGrid g = TwoSquares();
  const SeenMask seen = WestSeen(g);
  DetectionScore s = ScoreDetection({}, g, seen, 0.0);
  EXPECT_EQ(s.status, ScoringStatus::kInvalidInput);
  EXPECT_NE(s.message.find("footprint_radius = 0"), std::string::npos) << s.message;
  perception::SafetyGrid other = g;
  other.safe = cv::Mat::zeros(50, 50, CV_8U);
  s = ScoreDetection({}, other, seen, 0.5);
  EXPECT_EQ(s.status, ScoringStatus::kInvalidInput);
  EXPECT_NE(s.message.find("seen"), std::string::npos) << s.message;
  other = g;
  other.resolution = -1.0;
  s = ScoreDetection({}, other, seen, 0.5);
  EXPECT_NE(s.message.find("truth.resolution"), std::string::npos) << s.message;
}

}  // namespace
}  // namespace lander::scoring
