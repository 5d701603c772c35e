#include "autonomy/planning/rrt_star.h"

#include <gtest/gtest.h>

#include <memory>

#include "tests/support/planning_scene.h"

namespace lander::planning {
namespace {

using test_support::Box;

// a region with the ground, a wall across x = 10 (|y| <= 5, 20 m tall) and, around
// (20, 10, 5), a closed 1 m thick shell with a 4 m hollow inside
class RrtStar : public ::testing::Test {
 protected:
  static std::vector<Box> Boxes() {
    std::vector<Box> boxes = test_support::GroundAndWall(10.0, 5.0, 20.0, 0.0, 0.0);
    const Eigen::Vector3d c(20, 10, 5);
    const Eigen::Vector3d outer(3, 3, 3), inner(2, 2, 2);
    for (int axis = 0; axis < 3; ++axis) {
      for (double side : {-1.0, 1.0}) {
        Box face{c - outer, c + outer};
        face.min[axis] = side < 0 ? c[axis] - outer[axis] : c[axis] + inner[axis];
        face.max[axis] = side < 0 ? c[axis] - inner[axis] : c[axis] + outer[axis];
        boxes.push_back(face);
      }
    }
    return boxes;
  }

  RrtStar()
      : tree_(test_support::BuildScene(Boxes(), {-6, -12, -1}, {28, 16, 16})),
        checker_(std::make_shared<OccupancyGrid>(tree_, lo_.array() - 1.5, hi_.array() + 1.5),
                 CollisionOptions{}) {}

  RrtStarResult Plan(const Eigen::Vector3d& goal, const RrtStarOptions& options) const {
    return PlanRrtStar(checker_, start_, goal, lo_, hi_, options);
  }

  const Eigen::Vector3d lo_{-4, -10, 1}, hi_{26, 14, 14};
  const Eigen::Vector3d start_{0, 0, 5}, goal_{20, 0, 5};
  octomap::OcTree tree_;
  CollisionChecker checker_;
};

TEST_F(RrtStar, FindsAValidPathAroundTheWall) {
  const RrtStarResult result = Plan(goal_, RrtStarOptions{});
  ASSERT_EQ(result.status, RrtStarStatus::kSuccess) << result.message;
  ASSERT_GE(result.path_W.size(), 3u);  // the wall hides the goal
  EXPECT_LT((result.path_W.front() - start_).norm(), 1e-9);
  EXPECT_LT((result.path_W.back() - goal_).norm(), 1e-9);
  for (size_t i = 1; i < result.path_W.size(); ++i) {
    EXPECT_TRUE(checker_.IsMotionValid(result.path_W[i - 1], result.path_W[i])) << i;
  }
  EXPECT_GT(result.cost, (goal_ - start_).norm());
  EXPECT_GT(result.iterations, 0);
}

TEST_F(RrtStar, SameSeedGivesTheSamePath) {
  RrtStarOptions options;
  options.max_iterations = 1500;
  options.time_limit = 60.0;  // end by iterations only, so the runs are comparable
  const RrtStarResult a = Plan(goal_, options);
  const RrtStarResult b = Plan(goal_, options);
  ASSERT_EQ(a.status, RrtStarStatus::kSuccess) << a.message;
  ASSERT_FALSE(a.ended_by_time);
  ASSERT_EQ(a.path_W.size(), b.path_W.size());
  for (size_t i = 0; i < a.path_W.size(); ++i) EXPECT_EQ(a.path_W[i], b.path_W[i]) << i;
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.iterations, b.iterations);

  options.seed = 7;
  const RrtStarResult c = Plan(goal_, options);
  ASSERT_EQ(c.status, RrtStarStatus::kSuccess);
  bool differs = c.path_W.size() != a.path_W.size();
  for (size_t i = 0; !differs && i < a.path_W.size(); ++i) differs = a.path_W[i] != c.path_W[i];
  EXPECT_TRUE(differs);
}

TEST_F(RrtStar, InvalidStartAndGoalAreNamed) {
  const RrtStarResult in_wall = PlanRrtStar(checker_, {10, 0, 5}, goal_, lo_, hi_, {});
  EXPECT_EQ(in_wall.status, RrtStarStatus::kStartInvalid) << in_wall.message;
  EXPECT_NE(in_wall.message.find("start"), std::string::npos);
  const RrtStarResult low_goal = Plan({20, 0, 0.3}, {});  // inside the ground's clearance
  EXPECT_EQ(low_goal.status, RrtStarStatus::kGoalInvalid) << low_goal.message;
  const RrtStarResult outside = Plan({40, 0, 5}, {});
  EXPECT_EQ(outside.status, RrtStarStatus::kGoalInvalid) << outside.message;
}

TEST_F(RrtStar, EnclosedGoalRunsOutOfIterationsOrTime) {
  const Eigen::Vector3d enclosed(20, 10, 5);
  ASSERT_TRUE(checker_.IsStateValid(enclosed));
  RrtStarOptions options;
  options.max_iterations = 300;
  options.time_limit = 60.0;
  const RrtStarResult by_iterations = Plan(enclosed, options);
  EXPECT_EQ(by_iterations.status, RrtStarStatus::kIterationLimit) << by_iterations.message;
  EXPECT_NE(by_iterations.message.find("max_iterations"), std::string::npos);

  options.max_iterations = 100000000;
  options.time_limit = 0.05;
  const RrtStarResult by_time = Plan(enclosed, options);
  EXPECT_EQ(by_time.status, RrtStarStatus::kTimeout) << by_time.message;
  EXPECT_TRUE(by_time.ended_by_time);
}

TEST_F(RrtStar, InvalidOptionsAreRejected) {
  RrtStarOptions options;
  options.range = 0.0;
  const RrtStarResult result = Plan(goal_, options);
  EXPECT_EQ(result.status, RrtStarStatus::kInvalidOptions);
  EXPECT_NE(result.message.find("range"), std::string::npos) << result.message;
}

}  // namespace
}  // namespace lander::planning
