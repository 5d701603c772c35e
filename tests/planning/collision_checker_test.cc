#include "autonomy/planning/collision_checker.h"

#include <gtest/gtest.h>

#include <memory>

#include "tests/support/planning_scene.h"

namespace lander::planning {
namespace {

using test_support::Box;
using test_support::BuildScene;

// one occupied voxel [0, 0.5]^3 in an observed 10 m cube
octomap::OcTree OneVoxel() {
  return BuildScene({{{0, 0, 0}, {0.5, 0.5, 0.5}}}, {-5, -5, -5}, {5, 5, 5});
}

TEST(OccupancyGrid, DistanceToOneVoxelIsTheBoxDistance) {
  const octomap::OcTree tree = OneVoxel();
  const OccupancyGrid grid(tree, {-4, -4, -4}, {4, 4, 4});
  EXPECT_EQ(grid.At(grid.IndexOf({0.25, 0.25, 0.25})), OccupancyGrid::Cell::kOccupied);
  EXPECT_EQ(grid.At(grid.IndexOf({1.25, 0.25, 0.25})), OccupancyGrid::Cell::kFree);
  EXPECT_EQ(grid.At(grid.IndexOf({40, 0, 0})), OccupancyGrid::Cell::kUnknown);  // off the grid
  // straight out from a face, off an edge, off a corner
  EXPECT_NEAR(grid.DistanceTo({1.5, 0.25, 0.25}, OccupancyGrid::Cell::kOccupied, 3.0), 1.0, 1e-9);
  EXPECT_NEAR(grid.DistanceTo({-0.3, -0.4, 0.2}, OccupancyGrid::Cell::kOccupied, 3.0), 0.5, 1e-9);
  EXPECT_NEAR(grid.DistanceTo({1.5, 1.5, 1.5}, OccupancyGrid::Cell::kOccupied, 3.0), std::sqrt(3.0),
              1e-9);
  EXPECT_EQ(grid.DistanceTo({0.1, 0.1, 0.1}, OccupancyGrid::Cell::kOccupied, 3.0), 0.0);
  // beyond max_distance the answer only has to be at least max_distance
  EXPECT_GE(grid.DistanceTo({3.5, 0.25, 0.25}, OccupancyGrid::Cell::kOccupied, 1.0), 1.0);
}

TEST(OccupancyGrid, PrunedLeavesCoverTheirCells) {
  // a 2 m occupied cube prunes into coarse leaves; every cell inside must read occupied
  const octomap::OcTree tree = BuildScene({{{0, 0, 0}, {2, 2, 2}}}, {-4, -4, -4}, {4, 4, 4});
  const OccupancyGrid grid(tree, {-3, -3, -3}, {3, 3, 3});
  for (double x = 0.25; x < 2; x += 0.5)
    for (double y = 0.25; y < 2; y += 0.5)
      for (double z = 0.25; z < 2; z += 0.5)
        EXPECT_EQ(grid.At(grid.IndexOf({x, y, z})), OccupancyGrid::Cell::kOccupied);
  EXPECT_EQ(grid.At(grid.IndexOf({2.25, 1, 1})), OccupancyGrid::Cell::kFree);
}

TEST(CollisionChecker, StateIsValidExactlyOutsideTheClearanceRadius) {
  const octomap::OcTree tree = OneVoxel();
  CollisionOptions options;  // 0.5 + 0.3 m
  CollisionChecker checker(
      std::make_shared<OccupancyGrid>(tree, Eigen::Vector3d(-4, -4, -4), Eigen::Vector3d(4, 4, 4)),
      options);
  EXPECT_FALSE(checker.IsStateValid({0.5 + 0.79, 0.25, 0.25}));
  EXPECT_TRUE(checker.IsStateValid({0.5 + 0.81, 0.25, 0.25}));
  EXPECT_FALSE(checker.IsMotionValid({-2, 0.25, 0.25}, {2, 0.25, 0.25}));
  EXPECT_TRUE(checker.IsMotionValid({-2, 1.4, 0.25}, {2, 1.4, 0.25}));
}

TEST(CollisionChecker, UnknownBlocksNearTheGoalAndWhereConfigured) {
  // observed only below z = 3: above is unknown
  const octomap::OcTree tree = BuildScene({}, {-5, -5, -5}, {5, 5, 3});
  auto grid =
      std::make_shared<OccupancyGrid>(tree, Eigen::Vector3d(-4, -4, -4), Eigen::Vector3d(4, 4, 4));
  CollisionOptions options;
  CollisionChecker free_unknown(grid, options);
  EXPECT_TRUE(free_unknown.IsStateValid({0, 0, 3.5}));
  free_unknown.SetGoal({2.5, 2.5, 3.0}, {2.5, 2.5, 1.0});
  EXPECT_TRUE(free_unknown.IsStateValid({-2, -2, 3.5}));     // away from the goal
  EXPECT_FALSE(free_unknown.IsStateValid({2.5, 2.5, 2.8}));  // near the goal, unknown above
  EXPECT_TRUE(free_unknown.IsStateValid({2.5, 2.5, 1.5}));   // goal region, all observed

  options.unknown_is_free = false;
  CollisionChecker blocked(grid, options);
  EXPECT_FALSE(blocked.IsStateValid({0, 0, 3.5}));
  EXPECT_TRUE(blocked.IsStateValid({0, 0, 1.0}));
}

TEST(CollisionChecker, DescentColumnSeesAPostBesideTheSite) {
  using Boxes = std::vector<Box>;
  const Boxes ground = {{{-10, -10, -1}, {10, 10, 0}}};
  Boxes with_post = ground;
  // 1.5 m post, 0.6 m beside the site: inside the descent clearance (0.5 + 0.15 m)
  with_post.push_back({{1.0, 0, 0}, {1.5, 0.5, 1.5}});
  Boxes with_pebble = ground;
  with_pebble.push_back({{1.0, 0, 0}, {1.5, 0.5, 0.5}});  // within the ground tolerance

  const Eigen::Vector3d site(0.4, 0.25, 0.0), hover = site + Eigen::Vector3d(0, 0, 2);
  for (const auto& [boxes, clear] :
       {std::pair{ground, true}, std::pair{with_post, false}, std::pair{with_pebble, true}}) {
    const octomap::OcTree tree = BuildScene(boxes, {-6, -6, -2}, {6, 6, 6});
    CollisionChecker checker(std::make_shared<OccupancyGrid>(tree, Eigen::Vector3d(-5, -5, -2),
                                                             Eigen::Vector3d(5, 5, 5)),
                             CollisionOptions{});
    checker.SetGoal(hover, site);
    const DescentCheck check = checker.CheckDescent();
    EXPECT_EQ(check.clear, clear) << check.message;
    if (!clear) {
      EXPECT_NE(check.message.find("occupied"), std::string::npos) << check.message;
    }
  }
}

// the site's height comes from depth, a few cm off the mapped surface; a surface just above
// a cell boundary fills the cell above it, whose top is then more than a cell above the site
TEST(CollisionChecker, DescentColumnIgnoresTheGroundCellAboveABoundary) {
  const std::vector<Box> ground = {{{-10, -10, -1}, {10, 10, 0.05}}};
  const Eigen::Vector3d site(0.25, 0.25, -0.03), hover = site + Eigen::Vector3d(0, 0, 2);
  const octomap::OcTree tree = BuildScene(ground, {-6, -6, -2}, {6, 6, 6});
  CollisionChecker checker(
      std::make_shared<OccupancyGrid>(tree, Eigen::Vector3d(-5, -5, -2), Eigen::Vector3d(5, 5, 5)),
      CollisionOptions{});
  checker.SetGoal(hover, site);
  const DescentCheck check = checker.CheckDescent();
  EXPECT_TRUE(check.clear) << check.message;
}

TEST(CollisionChecker, DescentColumnRejectsUnknownSpace) {
  const octomap::OcTree tree =
      BuildScene({{{-10, -10, -1}, {10, 10, 0}}}, {-6, -6, -2}, {6, 6, 1.5});
  CollisionChecker checker(
      std::make_shared<OccupancyGrid>(tree, Eigen::Vector3d(-5, -5, -2), Eigen::Vector3d(5, 5, 5)),
      CollisionOptions{});
  checker.SetGoal({0.25, 0.25, 2.0}, {0.25, 0.25, 0.0});
  const DescentCheck check = checker.CheckDescent();
  EXPECT_FALSE(check.clear);
  EXPECT_NE(check.message.find("unknown"), std::string::npos) << check.message;
}

}  // namespace
}  // namespace lander::planning
