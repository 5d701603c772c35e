// the cells a downward camera sees of level ground, against the pinhole footprint.
#include "app/scoring/seen_mask.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <opencv2/core.hpp>

#include "tests/support/camera_poses.h"

namespace lander::scoring {
namespace {

using test_support::LookingDown;

constexpr double kFocal = 415.6922;  // px, 60 deg vertical field of view over 480 rows

msgs::CameraIntrinsics Intrinsics() {
  msgs::CameraIntrinsics k;
  k.width = 640;
  k.height = 480;
  k.fx = k.fy = kFocal;
  k.cx = 319.5;
  k.cy = 239.5;
  return k;
}

// 40 x 40 m of 0.05 m cells centred on the origin
perception::SafetyGrid Grid() {
  perception::SafetyGrid g;
  g.origin_W = {-20.0, -20.0};
  g.resolution = 0.05;
  g.safe = cv::Mat::zeros(800, 800, CV_8U);
  return g;
}

// cells wholly inside the ground footprint of the pixel centres must be seen, cells wholly
// outside it must not; returns the number of cells breaking that
int Mismatches(const SeenMask& seen, const perception::SafetyGrid& g, const Eigen::Vector2d& c,
               double height) {
  const double half_x = 319.5 / kFocal * height, half_y = 239.5 / kFocal * height;
  int wrong = 0;
  for (int r = 0; r < seen.mask().rows; ++r) {
    for (int col = 0; col < seen.mask().cols; ++col) {
      const double x0 = g.origin_W.x() + col * g.resolution, y0 = g.origin_W.y() + r * g.resolution;
      const double x1 = x0 + g.resolution, y1 = y0 + g.resolution;
      const bool inside =
          x0 > c.x() - half_x && x1 < c.x() + half_x && y0 > c.y() - half_y && y1 < c.y() + half_y;
      const bool outside =
          x1 < c.x() - half_x || x0 > c.x() + half_x || y1 < c.y() - half_y || y0 > c.y() + half_y;
      const bool is_seen = seen.mask().at<uint8_t>(r, col) != 0;
      if ((inside && !is_seen) || (outside && is_seen)) ++wrong;
    }
  }
  return wrong;
}

TEST(SeenMask, LevelGroundTenMetresBelowIsSeenOverThePinholeFootprint) {
  const perception::SafetyGrid g = Grid();
  SeenMask seen(g);
  const Eigen::Vector2d centre(5.0, 3.0);  // off the origin, to catch a sign error
  const cv::Mat depth(480, 640, CV_32F, cv::Scalar(10.0f));
  const MarkResult m = seen.Mark(depth, Intrinsics(), LookingDown({centre.x(), centre.y(), 10.0}));
  EXPECT_EQ(m.status, ScoringStatus::kOk) << m.message;
  EXPECT_EQ(m.points, 640 * 480);
  EXPECT_EQ(m.new_cells, seen.SeenCells());
  EXPECT_EQ(Mismatches(seen, g, centre, 10.0), 0);
  // the footprint is 640 / f * 10 by 480 / f * 10 m
  EXPECT_NEAR(seen.SeenCells() * 0.05 * 0.05, 640 * 480 * std::pow(10.0 / kFocal, 2), 2.0);
  // the same frame again adds nothing
  EXPECT_EQ(seen.Mark(depth, Intrinsics(), LookingDown({centre.x(), centre.y(), 10.0})).new_cells,
            0);
}

TEST(SeenMask, SparsePixelsHighUpLeaveNoHoles) {
  // from 40 m a pixel spans 0.096 m of ground, two cells: without closing every other cell of a
  // row would stay unseen
  const perception::SafetyGrid g = Grid();
  SeenMask seen(g);
  const cv::Mat depth(480, 640, CV_32F, cv::Scalar(40.0f));
  const MarkResult m = seen.Mark(depth, Intrinsics(), LookingDown({0.0, 0.0, 40.0}));
  EXPECT_EQ(m.status, ScoringStatus::kOk);
  // the footprint (61.6 x 46.2 m) is larger than the grid: all of it is seen
  EXPECT_EQ(seen.SeenCells(), 800 * 800);
}

TEST(SeenMask, InvalidPixelsMarkNothingAndBadInputIsNamed) {
  const perception::SafetyGrid g = Grid();
  SeenMask seen(g);
  cv::Mat depth(480, 640, CV_32F, cv::Scalar(std::numeric_limits<float>::quiet_NaN()));
  depth(cv::Rect(0, 0, 320, 480)).setTo(10.0f);  // the western half of the view only
  EXPECT_EQ(seen.Mark(depth, Intrinsics(), LookingDown({0, 0, 10})).points, 320 * 480);
  const int west = seen.SeenCells();
  EXPECT_GT(west, 0);
  // nothing east of the camera
  EXPECT_EQ(cv::countNonZero(seen.mask().colRange(401, 800)), 0);

  const MarkResult wrong_type =
      seen.Mark(cv::Mat(480, 640, CV_8U, cv::Scalar(10)), Intrinsics(), LookingDown({0, 0, 10}));
  EXPECT_EQ(wrong_type.status, ScoringStatus::kInvalidInput);
  EXPECT_NE(wrong_type.message.find("depth"), std::string::npos) << wrong_type.message;
  msgs::CameraIntrinsics bad = Intrinsics();
  bad.fx = 0.0;
  const MarkResult bad_k =
      seen.Mark(cv::Mat(480, 640, CV_32F, cv::Scalar(10.0f)), bad, LookingDown({0, 0, 10}));
  EXPECT_EQ(bad_k.status, ScoringStatus::kInvalidInput);
  EXPECT_NE(bad_k.message.find("fx"), std::string::npos) << bad_k.message;
  EXPECT_EQ(seen.SeenCells(), west);  // bad frames changed nothing
  seen.Clear();
  EXPECT_EQ(seen.SeenCells(), 0);
}

}  // namespace
}  // namespace lander::scoring
