#include "autonomy/mapping/occupancy_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "tests/support/ray_caster.h"

namespace lander::mapping {
namespace {

// an analytic scene: the ground plane z = 0 and a solid box (m). its faces lie inside leaves,
// not on leaf boundaries, so "a leaf inside the solid" is unambiguous at 0.5 m
const test_support::Box kBox{{2.1, -0.9, 0.0}, {3.9, 0.9, 1.8}};

bool InsideBox(const Eigen::Vector3d& p, double margin = 0.0) {
  for (int i = 0; i < 3; ++i) {
    if (p[i] < kBox.min[i] + margin || p[i] > kBox.max[i] - margin) return false;
  }
  return true;
}

// distance from p to the scene's surface (ground or box faces), for points outside the box
double DistanceToSurface(const Eigen::Vector3d& p) {
  Eigen::Vector3d q;
  for (int i = 0; i < 3; ++i) q[i] = std::clamp(p[i], kBox.min[i], kBox.max[i]);
  return std::min(std::abs(p.z()), (p - q).norm());
}

msgs::CameraIntrinsics Intrinsics() {
  msgs::CameraIntrinsics K;
  K.width = 160;
  K.height = 120;
  K.fx = K.fy = 104.0;
  K.cx = 79.5;
  K.cy = 59.5;
  return K;
}

// a downward camera at p_W (image top towards +x)
Eigen::Isometry3d DownwardCamera(const Eigen::Vector3d& p_W) {
  Eigen::Matrix3d R;
  R.col(0) = -Eigen::Vector3d::UnitY();
  R.col(1) = -Eigen::Vector3d::UnitX();
  R.col(2) = -Eigen::Vector3d::UnitZ();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = p_W;
  return T;
}

OccupancyMap Survey() {
  OccupancyMap map{OccupancyMapOptions{}};
  const msgs::CameraIntrinsics K = Intrinsics();
  test_support::Scene scene = test_support::Ground();
  scene.boxes.push_back(kBox);
  for (double x = -2.0; x <= 8.0; x += 2.0) {
    for (double y = -4.0; y <= 4.0; y += 2.0) {
      const Eigen::Isometry3d T = DownwardCamera({x, y, 8.0});
      map.Insert(test_support::RenderDepth(scene, K, T), K, T);
    }
  }
  return map;
}

TEST(OccupancyMap, DefaultOptionsAreValidAndBadOnesNamed) {
  EXPECT_EQ(OccupancyMapOptions{}.Validate(), "");
  OccupancyMapOptions o;
  o.resolution = 0.0;
  EXPECT_NE(o.Validate().find("resolution"), std::string::npos);
  o = OccupancyMapOptions{};
  o.probability_hit = 0.3;
  EXPECT_NE(o.Validate().find("probability_hit"), std::string::npos);
}

TEST(OccupancyMap, OccupiedCellsLieOnTheSurfaceAndNoneInsideTheSolidIsFree) {
  const OccupancyMap map = Survey();
  const double r = map.options().resolution;
  int occupied = 0, near_surface = 0, free_inside = 0;
  for (auto it = map.tree().begin_leafs(); it != map.tree().end_leafs(); ++it) {
    const Eigen::Vector3d c(it.getX(), it.getY(), it.getZ());
    const double size = it.getSize();
    if (map.tree().isNodeOccupied(*it)) {
      ++occupied;
      // within one cell of the surface: the leaf centre's distance minus half its diagonal
      near_surface += DistanceToSurface(c) - 0.5 * std::sqrt(3.0) * size <= r;
    } else if (InsideBox(c, 0.5 * size)) {
      ++free_inside;
    }
  }
  std::printf(
      "  measured: %d occupied leaves, %.1f%% within one cell of the surface, %d free inside the "
      "box\n",
      occupied, 100.0 * near_surface / occupied, free_inside);
  ASSERT_GT(occupied, 100);
  EXPECT_GE(near_surface, 0.95 * occupied);
  EXPECT_EQ(free_inside, 0);
  // queries: the air above is free, the box top is occupied, under the ground is unknown
  EXPECT_EQ(map.At({0.0, 0.0, 4.0}), Occupancy::kFree);
  EXPECT_EQ(map.At({3.0, 0.0, 1.7}), Occupancy::kOccupied);
  EXPECT_EQ(map.At({0.0, 0.0, -3.0}), Occupancy::kUnknown);
  EXPECT_TRUE(map.IsClear({0.0, 0.0, 5.0}, 0.6, false));
  EXPECT_FALSE(map.IsClear({3.0, 0.0, 2.6}, 0.6, false));
}

TEST(OccupancyMap, SavedFileReReadsWithOctomap) {
  const OccupancyMap map = Survey();
  const std::filesystem::path path = std::filesystem::path(::testing::TempDir()) / "survey.bt";
  map.Save(path.string());
  octomap::OcTree read(0.1);
  ASSERT_TRUE(read.readBinary(path.string()));
  EXPECT_DOUBLE_EQ(read.getResolution(), map.options().resolution);
  EXPECT_EQ(read.getNumLeafNodes(), map.tree().getNumLeafNodes());
  std::filesystem::remove(path);
}

TEST(OccupancyMap, InvalidDepthIsIgnored) {
  OccupancyMap map{OccupancyMapOptions{}};
  const msgs::CameraIntrinsics K = Intrinsics();
  cv::Mat depth(K.height, K.width, CV_32F, cv::Scalar(NAN));
  EXPECT_EQ(map.Insert(depth, K, DownwardCamera({0, 0, 5})), 0);
  EXPECT_EQ(map.Insert(cv::Mat(), K, DownwardCamera({0, 0, 5})), 0);
}

}  // namespace
}  // namespace lander::mapping
