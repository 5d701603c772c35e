// the fine top surface (mapping/surface_map.h) on an analytic scene: the ground z = 0 and a box
// whose top stands 1.8 m up, seen by a downward camera. its faces lie on cell boundaries (the
// 0.1 m grid), so every cell is on the top, on the ground or unseen
#include "autonomy/mapping/surface_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/support/camera_poses.h"
#include "tests/support/ray_caster.h"

namespace lander::mapping {
namespace {

const test_support::Box kBox{{2.1, -0.9, 0.0}, {3.9, 0.9, 1.8}};

msgs::CameraIntrinsics Intrinsics() {
  msgs::CameraIntrinsics K;
  K.width = 160;
  K.height = 120;
  K.fx = K.fy = 104.0;
  K.cx = 79.5;
  K.cy = 59.5;
  return K;
}

// every pixel: this small camera's pixel spans 6 cm of the box's top at 6.2 m, so every second
// one would leave cells without a point
SurfaceMapOptions EveryPixel() {
  SurfaceMapOptions options;
  options.pixel_stride = 1;
  return options;
}

void See(SurfaceMap& map, const Eigen::Vector3d& camera_W) {
  test_support::Scene scene = test_support::Ground();
  scene.boxes.push_back(kBox);
  const Eigen::Isometry3d T = test_support::LookingDown(camera_W);
  ASSERT_GT(map.Insert(test_support::RenderDepth(scene, Intrinsics(), T), Intrinsics(), T), 0);
}

TEST(SurfaceMap, DefaultOptionsAreValidAndBadOnesNamed) {
  EXPECT_EQ(SurfaceMapOptions{}.Validate(), "");
  SurfaceMapOptions o;
  o.cell_size = 0.0;
  EXPECT_NE(o.Validate().find("cell_size"), std::string::npos);
  o = SurfaceMapOptions{};
  o.pixel_stride = 0;
  EXPECT_NE(o.Validate().find("pixel_stride"), std::string::npos);
  o = SurfaceMapOptions{};
  o.max_range = o.min_range;
  EXPECT_NE(o.Validate().find("max_range"), std::string::npos);
  EXPECT_THROW(SurfaceMap{o}, std::invalid_argument);
}

TEST(SurfaceMap, ACellHoldsTheHeightOfTheSurfaceUnderIt) {
  SurfaceMap map{EveryPixel()};
  See(map, {3.0, 0.0, 8.0});
  // the box's top, clear of its edges, and the ground beside its long sides
  for (double x = 2.25; x < 3.8; x += 0.1) {
    for (double y = -0.75; y < 0.8; y += 0.1)
      EXPECT_NEAR(map.TopAt(x, y), 1.8, 1e-5) << x << " " << y;
  }
  for (double x = 2.25; x < 3.8; x += 0.1) {
    EXPECT_NEAR(map.TopAt(x, 2.55), 0.0, 1e-5) << x;
    EXPECT_NEAR(map.TopAt(x, -2.55), 0.0, 1e-5) << x;
  }
  // out of the view (ground x 3 +- 6.2 m, y +- 4.6 m at 8 m) and in the box's shadow: unseen
  EXPECT_TRUE(std::isnan(map.TopAt(3.0, 8.0)));
  EXPECT_TRUE(std::isnan(map.TopAt(3.0, 0.95)));
  EXPECT_TRUE(std::isnan(map.TopAt(-4.0, 0.0)));
  EXPECT_GT(map.cells_seen(), 1000u);
  EXPECT_GT(map.memory_bytes(), 0u);
}

// what drops away round a point: nothing round the middle of the top; beside its +y edge the
// ground seen beyond the top's shadow (y > 0.9 * 8 / 6.2 = 1.16 m). a cell counts once a point
// fell in it, so the cells from y = 1.1 m on: the circular segment of the 1 m circle about
// (3, 0.75) cut 0.35 m from its centre, acos(0.35) - 0.35 sqrt(1 - 0.35^2) = 0.885 m^2, to the
// cells whose centres lie inside it
TEST(SurfaceMap, AreaBelowIsTheSeenGroundThatDropsAwayRoundAPoint) {
  SurfaceMap map{EveryPixel()};
  See(map, {3.0, 0.0, 8.0});
  EXPECT_EQ(map.AreaBelow({3.0, 0.0}, 0.5, 0.8), 0.0);
  const double segment = std::acos(0.35) - 0.35 * std::sqrt(1.0 - 0.35 * 0.35);
  EXPECT_NEAR(map.AreaBelow({3.0, 0.75}, 1.0, 0.8), segment, 0.05);
  // below the ground: nothing; above the top: every seen cell of the circle (the shadow is not)
  EXPECT_EQ(map.AreaBelow({3.0, 0.75}, 1.0, -0.5), 0.0);
  EXPECT_LT(map.AreaBelow({3.0, 0.75}, 1.0, 2.0), M_PI - 0.1);
  EXPECT_GT(map.AreaBelow({3.0, 0.75}, 1.0, 2.0), M_PI - 0.6);
}

TEST(SurfaceMap, AnotherViewFillsTheShadowAndKeepsTheTop) {
  SurfaceMap map{EveryPixel()};
  See(map, {3.0, 0.0, 8.0});
  // from beside the box the ground its top hid from above is seen (up to y = 1.16 m); the cell
  // at the +y face (y = 0.9 m) holds that face's points too, so the one beyond it is checked
  ASSERT_TRUE(std::isnan(map.TopAt(3.0, 1.05)));
  See(map, {3.0, 3.0, 8.0});
  EXPECT_NEAR(map.TopAt(3.0, 1.05), 0.0, 1e-5);
  for (double x = 2.25; x < 3.8; x += 0.1) EXPECT_NEAR(map.TopAt(x, 0.0), 1.8, 1e-5) << x;
}

TEST(SurfaceMap, DepthNoiseAveragesOutOverTheFrames) {
  // 50 views with 0.1 m of gaussian noise on every depth: a cell's mean over at least one point
  // a frame is within 4 sigma / sqrt(50) = 0.057 m of the truth
  test_support::Scene scene = test_support::Ground();
  scene.boxes.push_back(kBox);
  const Eigen::Isometry3d T = test_support::LookingDown({3.0, 0.0, 8.0});
  const cv::Mat exact = test_support::RenderDepth(scene, Intrinsics(), T);
  SurfaceMap map{EveryPixel()};
  std::mt19937 rng(7);
  std::normal_distribution<float> noise(0.0f, 0.1f);
  for (int frame = 0; frame < 50; ++frame) {
    cv::Mat depth = exact.clone();
    for (auto it = depth.begin<float>(); it != depth.end<float>(); ++it) *it += noise(rng);
    map.Insert(depth, Intrinsics(), T);
  }
  for (double x = 2.25; x < 3.8; x += 0.1) {
    for (double y = -0.75; y < 0.8; y += 0.1)
      EXPECT_NEAR(map.TopAt(x, y), 1.8, 0.057) << x << " " << y;
    EXPECT_NEAR(map.TopAt(x, 2.55), 0.0, 0.057) << x;
  }
}

TEST(SurfaceMap, DepthBeyondTheRangeIsNotUsed) {
  SurfaceMapOptions options = EveryPixel();
  options.max_range = 7.0;  // the ground is 8 m below the camera, the box's top 6.2 m
  SurfaceMap map{options};
  See(map, {3.0, 0.0, 8.0});
  EXPECT_NEAR(map.TopAt(3.0, 0.0), 1.8, 1e-5);
  EXPECT_TRUE(std::isnan(map.TopAt(3.0, 2.55)));
}

}  // namespace
}  // namespace lander::mapping
