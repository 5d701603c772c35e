// the cells a camera's view covers of known ground, against the pinhole footprint.
#include "app/scoring/seen_mask.h"

#include <gtest/gtest.h>

#include <algorithm>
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

cv::Mat Level(float z = 0.0f) { return cv::Mat(800, 800, CV_32F, cv::Scalar(z)); }

// cells wholly inside the ground footprint of the image must be seen, cells wholly outside it
// must not; returns the number of cells breaking that
int Mismatches(const SeenMask& seen, const perception::SafetyGrid& g, const Eigen::Vector2d& c,
               double height) {
  const double half_x = 320.0 / kFocal * height, half_y = 240.0 / kFocal * height;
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
  SeenMask seen(g, Level());
  const Eigen::Vector2d centre(5.0, 3.0);  // off the origin, to catch a sign error
  const MarkResult m =
      seen.Mark(Intrinsics(), LookingDown({centre.x(), centre.y(), 10.0}), 0.05, 20);
  EXPECT_EQ(m.status, ScoringStatus::kOk) << m.message;
  EXPECT_EQ(m.new_cells, seen.SeenCells());
  EXPECT_EQ(m.cells_in_view, seen.SeenCells());
  EXPECT_EQ(Mismatches(seen, g, centre, 10.0), 0);
  // the footprint is 640 / f * 10 by 480 / f * 10 m
  EXPECT_NEAR(seen.SeenCells() * 0.05 * 0.05, 640 * 480 * std::pow(10.0 / kFocal, 2), 1.0);
  // the same view again adds nothing
  EXPECT_EQ(
      seen.Mark(Intrinsics(), LookingDown({centre.x(), centre.y(), 10.0}), 0.05, 20).new_cells, 0);
}

TEST(SeenMask, HighUpTheWholeGridIsCoveredWithoutHoles) {
  // from 40 m a pixel spans 0.096 m of ground, two cells: the view still covers every cell
  const perception::SafetyGrid g = Grid();
  SeenMask seen(g, Level());
  EXPECT_EQ(seen.Mark(Intrinsics(), LookingDown({0.0, 0.0, 40.0}), 0.05, 50).status,
            ScoringStatus::kOk);
  // the footprint (61.6 x 46.2 m) is larger than the grid: all of it is seen
  EXPECT_EQ(seen.SeenCells(), 800 * 800);
}

TEST(SeenMask, GroundBeyondTheDepthRangeIsNotCovered) {
  const perception::SafetyGrid g = Grid();
  // the camera's range ends at 20 m: from 25 m up the ground is out of it
  SeenMask far(g, Level());
  EXPECT_EQ(far.Mark(Intrinsics(), LookingDown({0, 0, 25.0}), 0.05, 20.0).cells_in_view, 0);
  EXPECT_EQ(far.SeenCells(), 0);
  // a roof 9.98 m up, seen from 10 m, is nearer than d_min = 0.05 m: not covered either
  SeenMask near(g, Level(9.98f));
  EXPECT_EQ(near.Mark(Intrinsics(), LookingDown({0, 0, 10.0}), 0.05, 20.0).cells_in_view, 0);
  // a cell without surface is never covered
  cv::Mat holes = Level();
  holes.colRange(400, 800).setTo(std::numeric_limits<float>::quiet_NaN());
  SeenMask west(g, holes);
  west.Mark(Intrinsics(), LookingDown({0, 0, 10.0}), 0.05, 20.0);
  EXPECT_GT(west.SeenCells(), 0);
  EXPECT_EQ(cv::countNonZero(west.mask().colRange(400, 800)), 0);
}

TEST(SeenMask, ATiltedCameraCoversTheGroundItLooksAt) {
  // banked 20 deg about x_W with a 60 deg vertical field of view: the view reaches from 10 deg
  // behind the vertical to 50 deg ahead of it, 10 tan(10) = 1.76 m one way, 10 tan(50) = 11.9 m
  // the other, on the side where the optical axis meets the ground
  const perception::SafetyGrid g = Grid();
  SeenMask seen(g, Level());
  Eigen::Isometry3d T = LookingDown({0, 0, 10});
  T.linear() = Eigen::AngleAxisd(20 * M_PI / 180, Eigen::Vector3d::UnitX()) * T.linear();
  seen.Mark(Intrinsics(), T, 0.05, 40);
  const Eigen::Vector3d axis_W = T.linear() * Eigen::Vector3d::UnitZ();
  const double side = axis_W.y() > 0 ? 1.0 : -1.0;
  cv::Mat points;
  cv::findNonZero(seen.mask(), points);
  int row_min = 800, row_max = -1;
  for (int i = 0; i < points.rows; ++i) {
    row_min = std::min(row_min, points.at<cv::Point>(i).y);
    row_max = std::max(row_max, points.at<cv::Point>(i).y);
  }
  const double near = -side * 10 * std::tan(10 * M_PI / 180),
               far = side * 10 * std::tan(50 * M_PI / 180);
  EXPECT_NEAR(-20.0 + row_min * 0.05, std::min(near, far), 0.1);
  EXPECT_NEAR(-20.0 + (row_max + 1) * 0.05, std::max(near, far), 0.1);
}

TEST(SeenMask, BadInputIsNamedAndMarksNothing) {
  const perception::SafetyGrid g = Grid();
  SeenMask seen(g, Level());
  msgs::CameraIntrinsics bad = Intrinsics();
  bad.fx = 0.0;
  const MarkResult bad_k = seen.Mark(bad, LookingDown({0, 0, 10}), 0.05, 20);
  EXPECT_EQ(bad_k.status, ScoringStatus::kInvalidInput);
  EXPECT_NE(bad_k.message.find("fx"), std::string::npos) << bad_k.message;
  const MarkResult bad_range = seen.Mark(Intrinsics(), LookingDown({0, 0, 10}), 5.0, 1.0);
  EXPECT_EQ(bad_range.status, ScoringStatus::kInvalidInput);
  EXPECT_NE(bad_range.message.find("d_min"), std::string::npos) << bad_range.message;
  EXPECT_EQ(seen.SeenCells(), 0);
  EXPECT_THROW(SeenMask(g, cv::Mat(10, 10, CV_32F)), std::invalid_argument);
  seen.Mark(Intrinsics(), LookingDown({0, 0, 10}), 0.05, 20);
  EXPECT_GT(seen.SeenCells(), 0);
  seen.Clear();
  EXPECT_EQ(seen.SeenCells(), 0);
}

}  // namespace
}  // namespace lander::scoring
