// the final descent's start on a walled roof: a building whose roof (z = 5 m) is ringed by a
// 2.5 m wall, 0.4 m thick. a site 0.7 m from the wall's inner cell face is safe for the descent
// column (the vehicle's 0.5 m radius + 0.15 m descent margin) but a hover point 2 m above it sits
// within the approach clearance (0.5 + 0.3 m) of the wall, which stands higher: the fixed hover
// point loses the site, the adaptive one starts the descent from the lowest height whose hover
// sphere clears the wall's top: 2.5 + sqrt(0.8^2 - 0.7^2) = 2.887 m, i.e. 3.0 m on the 0.25 m
// steps from 2 m
#include <gtest/gtest.h>

#include <cmath>

#include "autonomy/planning/descent_start.h"
#include "autonomy/planning/landing_planner.h"
#include "tests/support/planning_scene.h"

namespace lander::planning {
namespace {

using test_support::Box;
using test_support::BuildScene;
using test_support::OccupiedLeaves;

const Eigen::Vector3d kMin(-12, -12, -2), kMax(12, 12, 16);

// ground (top z = 0), the building (roof z = 5) and its wall ring, 2.5 m above the roof. the
// octomap's 0.5 m voxels fill where their centres lie: the roof's top at 5.0, the wall's inner
// faces at |x|, |y| = 3.5, its top at 7.5
std::vector<Box> WalledRoof(bool with_ground_and_roof = true) {
  std::vector<Box> boxes;
  if (with_ground_and_roof) {
    boxes.push_back({{-12, -12, -1}, {12, 12, 0}});
    boxes.push_back({{-4, -4, 0}, {4, 4, 5}});
  }
  boxes.push_back({{-4, -4, 5}, {-3.6, 4, 7.5}});
  boxes.push_back({{3.6, -4, 5}, {4, 4, 7.5}});
  boxes.push_back({{-4, -4, 5}, {4, -3.6, 7.5}});
  boxes.push_back({{-4, 3.6, 5}, {4, 4, 7.5}});
  return boxes;
}

msgs::StateEstimate Above(const Eigen::Vector3d& p_W) {
  msgs::StateEstimate state;
  state.t = 10.0;
  state.p_W = p_W;
  return state;
}

CollisionChecker Checker(const octomap::OcTree& tree, const CollisionOptions& options = {}) {
  return CollisionChecker(std::make_shared<OccupancyGrid>(tree, Eigen::Vector3d(-11, -11, -1.5),
                                                          Eigen::Vector3d(11, 11, 15)),
                          options);
}

const Eigen::Vector3d kBesideTheWall(-2.8, 0.0, 5.0);  // 0.7 m from the wall's cells

TEST(WalledRoof, TheDescentStartsFromTheLowestHeightWhoseHoverClearsTheWall) {
  const octomap::OcTree tree = BuildScene(WalledRoof(), kMin, kMax);
  CollisionChecker checker = Checker(tree);
  const DescentStarts starts = FindDescentStarts(checker, kBesideTheWall, 2.0, 6.0, 0.25);
  ASSERT_FALSE(starts.heights.empty()) << starts.message;
  EXPECT_DOUBLE_EQ(starts.heights.front(), 3.0);
  // each height above it too: the column stays clear and the sphere only leaves the wall further
  EXPECT_EQ(starts.heights.size(), 13u);  // 3.0, 3.25, ..., 6.0
  // in the middle of the roof the wall is 3.5 m away: 2 m is already clear
  CollisionChecker middle = Checker(tree);
  EXPECT_DOUBLE_EQ(FindDescentStarts(middle, {0.25, 0.25, 5.0}, 2.0, 6.0, 0.25).heights.front(),
                   2.0);
}

TEST(WalledRoof, AFixedHoverPointLosesTheSiteTheAdaptiveOneLandsOnIt) {
  const octomap::OcTree tree = BuildScene(WalledRoof(), kMin, kMax);
  const msgs::StateEstimate start = Above({2.0, 1.0, 12.0});
  LandingPlannerOptions fixed;
  fixed.max_hover_height = fixed.hover_height;  // the old planner: 2 m above, always
  const LandingPlan lost = PlanLanding(tree, start, kBesideTheWall, fixed);
  EXPECT_EQ(lost.status, LandingPlanStatus::kGoalInvalid) << lost.message;
  EXPECT_FALSE(lost.unseen) << "the wall, seen, refused it: no look can mend that";

  const LandingPlannerOptions options;
  const LandingPlan plan = PlanLanding(tree, start, kBesideTheWall, options);
  ASSERT_EQ(plan.status, LandingPlanStatus::kSuccess) << plan.message;
  EXPECT_NEAR(plan.hover_W.z() - kBesideTheWall.z(), 3.0, 1e-12);
  EXPECT_LT((plan.hover_W.head<2>() - kBesideTheWall.head<2>()).norm(), 1e-12);
  // the whole flight clear of the walls by the vehicle's radius, the descent vertical over the
  // site and clear of them by the descent clearance; it ends at the touchdown height
  const OccupiedLeaves walls(BuildScene(WalledRoof(false), kMin, kMax));
  const OccupiedLeaves everything(tree);
  const PolynomialTrajectory& trajectory = plan.trajectory;
  for (double t = trajectory.start_time(); t <= trajectory.end_time(); t += 0.01) {
    const Eigen::Vector3d p = trajectory.Evaluate(t, 0);
    if (t < plan.descent_start_time) {
      EXPECT_GE(everything.Distance(p), options.collision.vehicle_radius) << "t = " << t;
    } else {
      EXPECT_LT((p.head<2>() - kBesideTheWall.head<2>()).norm(), 1e-6) << "t = " << t;
      EXPECT_GE(walls.Distance(p), options.collision.DescentClearanceRadius() - 1e-9)
          << "t = " << t;
    }
  }
  const Eigen::Vector3d end = trajectory.Evaluate(trajectory.end_time(), 0);
  EXPECT_NEAR(end.z() - kBesideTheWall.z(), options.touchdown_height, 1e-3);
}

TEST(WalledRoof, ASiteInsideTheDescentClearanceOfTheWallIsBlockedAtEveryHeight) {
  const octomap::OcTree tree = BuildScene(WalledRoof(), kMin, kMax);
  const Eigen::Vector3d site(-3.0, 0.0, 5.0);  // 0.5 m from the wall's cells: < 0.65 m
  const LandingPlan plan =
      PlanLanding(tree, Above({2.0, 1.0, 12.0}), site, LandingPlannerOptions{});
  EXPECT_EQ(plan.status, LandingPlanStatus::kDescentBlocked) << plan.message;
  EXPECT_FALSE(plan.unseen);
  EXPECT_NE(plan.message.find("occupied"), std::string::npos) << plan.message;
}

// the map was seen only up to 7.5 m: every hover point from 2 m up has unknown space within its
// clearance, and the column above 7.5 m is unknown too: nothing higher can mend it
TEST(WalledRoof, UnknownSpaceOverTheColumnIsReportedNotFlownInto) {
  const octomap::OcTree tree = BuildScene(WalledRoof(), kMin, {12, 12, 7.5});
  const LandingPlan plan =
      PlanLanding(tree, Above({0.25, 0.25, 7.0}), {0.25, 0.25, 5.0}, LandingPlannerOptions{});
  EXPECT_NE(plan.status, LandingPlanStatus::kSuccess);
  EXPECT_TRUE(plan.status == LandingPlanStatus::kGoalInvalid ||
              plan.status == LandingPlanStatus::kDescentBlocked ||
              plan.status == LandingPlanStatus::kStartInvalid)
      << ToString(plan.status) << ": " << plan.message;
}

}  // namespace
}  // namespace lander::planning
