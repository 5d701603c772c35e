#include "autonomy/planning/landing_planner.h"

#include <gtest/gtest.h>

#include "tests/support/planning_scene.h"

namespace lander::planning {
namespace {

using test_support::Box;
using test_support::BuildScene;
using test_support::GroundAndWall;
using test_support::OccupiedLeaves;

// the observed region: covers the planner's search box for start (0, 0, 5) and site (20, 0, 0)
const Eigen::Vector3d kSceneMin(-13, -13, -1), kSceneMax(33, 13, 18);

msgs::StateEstimate At(const Eigen::Vector3d& p_W, double t = 3.0) {
  msgs::StateEstimate state;
  state.t = t;
  state.p_W = p_W;
  return state;
}

// every 0.05 m of arc (and at both ends), the clearance the vehicle radius needs: the approach
// against everything, the descent against everything but the ground it lands on
void ExpectClearOfObstacles(const LandingPlan& plan, const OccupiedLeaves& all,
                            const OccupiedLeaves& without_ground, double radius) {
  const PolynomialTrajectory& trajectory = plan.trajectory;
  double arc = 0.0, closest = std::numeric_limits<double>::infinity();
  int checks = 0;
  Eigen::Vector3d previous = trajectory.Evaluate(trajectory.start_time(), 0);
  auto check = [&](double t, const Eigen::Vector3d& p) {
    const OccupiedLeaves& leaves = t < plan.descent_start_time ? all : without_ground;
    const double d = leaves.Distance(p);
    closest = std::min(closest, d);
    ++checks;
    EXPECT_GE(d, radius) << "t = " << t << " p = " << p.transpose();
  };
  check(trajectory.start_time(), previous);
  for (double t = trajectory.start_time(); t <= trajectory.end_time(); t += 1e-3) {
    const Eigen::Vector3d p = trajectory.Evaluate(t, 0);
    arc += (p - previous).norm();
    previous = p;
    if (arc >= 0.05) {
      check(t, p);
      arc = 0.0;
    }
  }
  check(trajectory.end_time(), trajectory.Evaluate(trajectory.end_time(), 0));
  EXPECT_GT(checks, 100);
  ::testing::Test::RecordProperty("closest_approach_m", std::to_string(closest));
}

void ExpectLandsVerticallyOnTheSite(const LandingPlan& plan, const Eigen::Vector3d& site,
                                    const LandingPlannerOptions& options) {
  const PolynomialTrajectory& trajectory = plan.trajectory;
  EXPECT_LT((trajectory.Evaluate(plan.descent_start_time, 0) - plan.hover_W).norm(), 1e-3);
  EXPECT_LT((plan.hover_W - site - Eigen::Vector3d(0, 0, options.hover_height)).norm(), 1e-12);
  for (double t = plan.descent_start_time; t <= trajectory.end_time(); t += 0.05) {
    const Eigen::Vector3d p = trajectory.Evaluate(t, 0);
    EXPECT_LT((p.head<2>() - site.head<2>()).norm(), 1e-6) << t;
    EXPECT_LE(trajectory.Evaluate(t, 1).norm(), options.descent_speed * 1.001) << t;
  }
  const msgs::TrajectorySample end = trajectory.Sample(trajectory.end_time());
  EXPECT_LT((end.p_W - site - Eigen::Vector3d(0, 0, options.touchdown_height)).norm(), 1e-3);
  EXPECT_LT(end.v_W.norm(), 1e-6);
}

TEST(LandingPlanner, FliesAroundAWall) {
  const std::vector<Box> boxes = GroundAndWall(10.0, 5.0, 20.0, 0.0, 0.0);
  const octomap::OcTree tree = BuildScene(boxes, kSceneMin, kSceneMax);
  const octomap::OcTree walls = BuildScene({boxes.begin() + 1, boxes.end()}, kSceneMin, kSceneMax);
  const Eigen::Vector3d site(20, 0, 0);
  const LandingPlannerOptions options;
  const LandingPlan plan = PlanLanding(tree, At({0, 0, 5}), site, options);
  ASSERT_EQ(plan.status, LandingPlanStatus::kSuccess) << plan.message;
  EXPECT_GE(plan.waypoints_W.size(), 3u);
  EXPECT_GT(plan.summary.iterations, 0);
  EXPECT_DOUBLE_EQ(plan.trajectory.start_time(), 3.0);
  EXPECT_LT((plan.trajectory.Sample(3.0).p_W - Eigen::Vector3d(0, 0, 5)).norm(), 1e-9);
  ExpectClearOfObstacles(plan, OccupiedLeaves(tree), OccupiedLeaves(walls),
                         options.collision.vehicle_radius);
  ExpectLandsVerticallyOnTheSite(plan, site, options);
  EXPECT_TRUE(plan.feasibility.feasible) << plan.feasibility.violation;
  // it went round a side of the wall (|y| beyond the wall's half span)
  bool around = false;
  for (double t = plan.trajectory.start_time(); t < plan.descent_start_time; t += 0.01) {
    const Eigen::Vector3d p = plan.trajectory.Evaluate(t, 0);
    around |= std::abs(p.x() - 10.0) < 0.6 && std::abs(p.y()) > 5.0;
  }
  EXPECT_TRUE(around);
}

TEST(LandingPlanner, FliesThroughAWindow) {
  // the wall spans the whole search box; the only way is a 3 m window centred at z = 5
  const std::vector<Box> boxes = GroundAndWall(10.0, 40.0, 40.0, 3.0, 5.0);
  const octomap::OcTree tree = BuildScene(boxes, kSceneMin, kSceneMax);
  const octomap::OcTree walls = BuildScene({boxes.begin() + 1, boxes.end()}, kSceneMin, kSceneMax);
  const Eigen::Vector3d site(20, 3, 0);
  const LandingPlannerOptions options;
  const LandingPlan plan = PlanLanding(tree, At({0, -2, 4}), site, options);
  ASSERT_EQ(plan.status, LandingPlanStatus::kSuccess) << plan.message;
  ExpectClearOfObstacles(plan, OccupiedLeaves(tree), OccupiedLeaves(walls),
                         options.collision.vehicle_radius);
  ExpectLandsVerticallyOnTheSite(plan, site, options);
  bool through = false;
  for (double t = plan.trajectory.start_time(); t < plan.descent_start_time; t += 0.01) {
    const Eigen::Vector3d p = plan.trajectory.Evaluate(t, 0);
    through |= std::abs(p.x() - 10.0) < 0.1 && std::abs(p.y()) < 1.5 && std::abs(p.z() - 5) < 1.5;
  }
  EXPECT_TRUE(through);
}

TEST(LandingPlanner, VerticalOnlyWhenStartingAboveTheSite) {
  const octomap::OcTree tree =
      BuildScene(GroundAndWall(10.0, 5.0, 20.0, 0.0, 0.0), kSceneMin, kSceneMax);
  const Eigen::Vector3d site(2, 1, 0);
  LandingPlannerOptions options;
  const LandingPlan plan = PlanLanding(tree, At({2, 1, 9}), site, options);
  ASSERT_EQ(plan.status, LandingPlanStatus::kSuccess) << plan.message;
  EXPECT_EQ(plan.summary.iterations, 0);  // the straight line was clear
  ASSERT_EQ(plan.waypoints_W.size(), 2u);
  for (double t = plan.trajectory.start_time(); t <= plan.trajectory.end_time(); t += 0.02) {
    const msgs::TrajectorySample s = plan.trajectory.Sample(t);
    EXPECT_LT((s.p_W.head<2>() - site.head<2>()).norm(), 1e-9) << t;
    EXPECT_TRUE(std::isfinite(s.yaw));
    EXPECT_NEAR(s.yaw, 0.0, 1e-12);  // the estimate's heading: no direction of travel
  }
  ExpectLandsVerticallyOnTheSite(plan, site, options);
}

TEST(LandingPlanner, BeginsWithTheEstimatesVelocity) {
  const octomap::OcTree tree =
      BuildScene(GroundAndWall(10.0, 5.0, 20.0, 0.0, 0.0), kSceneMin, kSceneMax);
  msgs::StateEstimate state = At({0, 6, 5});
  state.v_W = Eigen::Vector3d(1.0, 0.5, 0.0);
  const LandingPlan plan = PlanLanding(tree, state, {-4, 8, 0}, LandingPlannerOptions{});
  ASSERT_EQ(plan.status, LandingPlanStatus::kSuccess) << plan.message;
  EXPECT_LT((plan.trajectory.Sample(state.t).v_W - state.v_W).norm(), 1e-9);
}

TEST(LandingPlanner, SameSeedGivesTheSamePlan) {
  const octomap::OcTree tree =
      BuildScene(GroundAndWall(10.0, 5.0, 20.0, 0.0, 0.0), kSceneMin, kSceneMax);
  LandingPlannerOptions options;
  options.rrt.time_limit = 60.0;  // end by iterations or cost, never by the clock
  const LandingPlan a = PlanLanding(tree, At({0, 0, 5}), {20, 0, 0}, options);
  const LandingPlan b = PlanLanding(tree, At({0, 0, 5}), {20, 0, 0}, options);
  ASSERT_EQ(a.status, LandingPlanStatus::kSuccess) << a.message;
  ASSERT_EQ(a.path_W, b.path_W);
  ASSERT_EQ(a.waypoints_W, b.waypoints_W);
  EXPECT_EQ(a.trajectory.Duration(), b.trajectory.Duration());
  for (double t = a.trajectory.start_time(); t <= a.trajectory.end_time(); t += 0.1) {
    EXPECT_EQ(a.trajectory.Sample(t).p_W, b.trajectory.Sample(t).p_W);
  }
}

TEST(LandingPlanner, NoPathCasesGiveTheirStatus) {
  std::vector<Box> boxes = GroundAndWall(10.0, 5.0, 20.0, 0.0, 0.0);
  boxes.push_back({{24, -1, 2.5}, {26, 1, 3.5}});  // a slab 2.5 m above the site (25, 0)
  // a post 0.5 m beside the site (-6, 3.25): inside the descent column's clearance (vehicle
  // radius + descent margin, 0.65 m) at every height, above the post too
  boxes.push_back({{-5.5, 3, 0}, {-5, 3.5, 1.5}});
  // a closed shell around the site (0.25, -8.25): a courtyard with a roof
  boxes.push_back({{-3, -11, 0}, {3.5, -10.5, 6}});
  boxes.push_back({{-3, -6, 0}, {3.5, -5.5, 6}});
  boxes.push_back({{-3, -11, 0}, {-2.5, -5.5, 6}});
  boxes.push_back({{3, -11, 0}, {3.5, -5.5, 6}});
  boxes.push_back({{-3, -11, 5.5}, {3.5, -5.5, 6}});
  const octomap::OcTree tree = BuildScene(boxes, kSceneMin, kSceneMax);
  LandingPlannerOptions options;
  options.rrt.max_iterations = 300;
  options.rrt.time_limit = 60.0;
  const msgs::StateEstimate start = At({0, 0, 5});

  const LandingPlan in_wall = PlanLanding(tree, At({10, 0, 5}), {20, 0, 0}, options);
  EXPECT_EQ(in_wall.status, LandingPlanStatus::kStartInvalid) << in_wall.message;
  // above the slab the hover points are free, but every descent from them meets the slab: the
  // descent start adapts to the site (DescentStart) and finds no height that clears it
  const LandingPlan under_slab = PlanLanding(tree, start, {25, 0, 0}, options);
  EXPECT_EQ(under_slab.status, LandingPlanStatus::kDescentBlocked) << under_slab.message;
  EXPECT_NE(under_slab.message.find(", 2.75) m"), std::string::npos) << under_slab.message;
  ASSERT_LT(0.5, options.collision.DescentClearanceRadius());
  const LandingPlan beside_post = PlanLanding(tree, start, {-6.0, 3.25, 0}, options);
  EXPECT_EQ(beside_post.status, LandingPlanStatus::kDescentBlocked) << beside_post.message;
  const LandingPlan enclosed = PlanLanding(tree, start, {0.25, -8.25, 0}, options);
  EXPECT_EQ(enclosed.status, LandingPlanStatus::kNoPath) << enclosed.message;
  EXPECT_NE(enclosed.message.find("iterations"), std::string::npos);
  for (const LandingPlan* p : {&in_wall, &under_slab, &beside_post, &enclosed}) {
    EXPECT_FALSE(p->message.empty());
    EXPECT_TRUE(p->trajectory.empty());
  }
}

TEST(LandingPlanner, RejectsInvalidOptionsByName) {
  const octomap::OcTree tree = BuildScene({}, {-5, -5, -5}, {5, 5, 5});
  LandingPlannerOptions options;
  options.rrt.range = -1.0;
  const LandingPlan plan = PlanLanding(tree, At({0, 0, 3}), {0, 0, 0}, options);
  EXPECT_EQ(plan.status, LandingPlanStatus::kInvalidOptions);
  EXPECT_EQ(plan.message.rfind("rrt.range", 0), 0u) << plan.message;
}

}  // namespace
}  // namespace lander::planning
