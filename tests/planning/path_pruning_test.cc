#include "autonomy/planning/path_pruning.h"

#include <gtest/gtest.h>

#include <memory>

#include "tests/support/planning_scene.h"

namespace lander::planning {
namespace {

class PathPruning : public ::testing::Test {
 protected:
  // a 4 m block at the origin, everything else observed free
  PathPruning()
      : tree_(test_support::BuildScene({{{-2, -2, -2}, {2, 2, 2}}}, {-10, -10, -6}, {10, 10, 6})),
        checker_(std::make_shared<OccupancyGrid>(tree_, Eigen::Vector3d(-9, -9, -5),
                                                 Eigen::Vector3d(9, 9, 5)),
                 CollisionOptions{}) {}
  octomap::OcTree tree_;
  CollisionChecker checker_;
};

TEST_F(PathPruning, CollinearPointsReduceToTheEnds) {
  std::vector<Eigen::Vector3d> path;
  for (double x = -8; x <= 8; x += 1.0) path.push_back({x, 5, 0});
  const auto pruned = PrunePath(path, checker_);
  ASSERT_EQ(pruned.size(), 2u);
  EXPECT_EQ(pruned.front(), path.front());
  EXPECT_EQ(pruned.back(), path.back());
}

TEST_F(PathPruning, AroundABlockKeepsTheFewestCorners) {
  // a wiggly path around the block's corner at (+x, +y)
  const std::vector<Eigen::Vector3d> path = {{-6, 4, 0}, {-3, 4.5, 0}, {0, 4, 0},  {3, 3.5, 0},
                                             {4, 4, 0},  {3.5, 0, 0},  {4, -3, 0}, {4, -6, 0}};
  const auto pruned = PrunePath(path, checker_);
  EXPECT_LT(pruned.size(), path.size());
  EXPECT_GE(pruned.size(), 3u);  // the block hides the end from the start
  EXPECT_FALSE(checker_.IsMotionValid(path.front(), path.back()));
  for (size_t i = 1; i < pruned.size(); ++i) {
    EXPECT_TRUE(checker_.IsMotionValid(pruned[i - 1], pruned[i]));
  }
  EXPECT_LE(PathLength(pruned), PathLength(path));
}

TEST_F(PathPruning, RepeatedAndVerticalPointsWork) {
  const std::vector<Eigen::Vector3d> path = {{6, 6, 4}, {6, 6, 4}, {6, 6, 2}, {6, 6, 0}, {6, 6, 0}};
  const auto pruned = PrunePath(path, checker_);
  ASSERT_EQ(pruned.size(), 2u);
  EXPECT_EQ(pruned.back(), Eigen::Vector3d(6, 6, 0));
  EXPECT_EQ(PrunePath({{1, 1, 1}}, checker_).size(), 1u);
}

}  // namespace
}  // namespace lander::planning
