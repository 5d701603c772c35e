// a high top seen by a downward camera flying just above it: a building whose top (8.6 m) lies
// 2.4 m under the survey (11 m), two lanes 1 m either side of the site. the camera's rays start at
// its centre and fan out downwards, so the air level with it and above is never crossed, and the
// clearance of every hover point from 2 m above the site (10.6 m) reaches into it: every hover
// point is refused, and for unseen space alone. one frame from 8 m above the site (what the
// mission's look flies to) crosses all of it, and the same site plans
#include <gtest/gtest.h>

#include "autonomy/mapping/occupancy_map.h"
#include "autonomy/planning/landing_planner.h"
#include "tests/support/camera_poses.h"
#include "tests/support/ray_caster.h"

namespace lander::planning {
namespace {

using test_support::LookingDown;

msgs::CameraIntrinsics Camera() {  // the vehicle's: 640 x 480, 60 deg vertical field of view
  return msgs::CameraIntrinsics::FromFovy(640, 480, 60.0);
}

test_support::Scene Building() {
  test_support::Scene scene = test_support::Ground();
  scene.boxes.push_back({{-4.1, -4.1, 0.0}, {4.1, 4.1, 8.6}});
  return scene;
}

const Eigen::Vector3d kSite(0.25, 0.25, 8.6);

void Look(mapping::OccupancyMap& map, const Eigen::Vector3d& camera_W) {
  const Eigen::Isometry3d T_W_C = LookingDown(camera_W);
  map.Insert(test_support::RenderDepth(Building(), Camera(), T_W_C), Camera(), T_W_C);
}

mapping::OccupancyMap Surveyed() {
  mapping::OccupancyMap map{mapping::OccupancyMapOptions{}};
  for (const double y : {-0.75, 1.25}) {
    for (double x = -8.0; x <= 8.0; x += 1.0) Look(map, {x, y, 11.0});
  }
  return map;
}

msgs::StateEstimate At(const Eigen::Vector3d& p_W) {
  msgs::StateEstimate state;
  state.t = 100.0;
  state.p_W = p_W;
  return state;
}

TEST(LookFromAbove, TheSurveyLeavesTheHoverPointsOverAHighTopUnseen) {
  const mapping::OccupancyMap map = Surveyed();
  ASSERT_EQ(map.At(kSite + Eigen::Vector3d(0, 0, 0.15)), mapping::Occupancy::kOccupied)
      << "the survey saw the top itself";
  const LandingPlan plan = PlanLanding(map.tree(), At({6.0, 1.25, 11.0}), kSite, {});
  EXPECT_EQ(plan.status, LandingPlanStatus::kGoalInvalid) << plan.message;
  EXPECT_TRUE(plan.unseen) << plan.message;
  EXPECT_NE(plan.message.find("unseen space"), std::string::npos) << plan.message;
}

TEST(LookFromAbove, OneFrameFromEightMetresAboveTheSiteMakesItPlannable) {
  mapping::OccupancyMap map = Surveyed();
  const Eigen::Vector3d look_W = kSite + Eigen::Vector3d(0, 0, 8.0);
  Look(map, look_W);
  const LandingPlannerOptions options;
  const LandingPlan plan = PlanLanding(map.tree(), At(look_W), kSite, options);
  ASSERT_EQ(plan.status, LandingPlanStatus::kSuccess) << plan.message;
  EXPECT_FALSE(plan.unseen);
  // the lowest descent start: 2 m, the column now seen all the way up
  EXPECT_NEAR(plan.hover_W.z() - kSite.z(), options.hover_height, 1e-12);
}

TEST(LookFromAbove, AHoverPointRefusedForAnObstacleIsNotUnseen) {
  mapping::OccupancyMap map = Surveyed();
  Look(map, kSite + Eigen::Vector3d(0, 0, 8.0));
  // a mast on the top 0.35 m beside the site, up to 12.9 m: its top seen from above, occupied
  // beside the higher hover points, its shadow unknown beside the lower ones
  test_support::Scene scene = Building();
  scene.boxes.push_back({{0.6, -0.3, 8.6}, {1.1, 0.3, 12.9}});
  for (const double x : {-0.5, 0.25, 1.0}) {
    const Eigen::Isometry3d T_W_C = LookingDown({x, 0.25, 16.6});
    map.Insert(test_support::RenderDepth(scene, Camera(), T_W_C), Camera(), T_W_C);
  }
  const LandingPlan plan = PlanLanding(map.tree(), At({0.25, 0.25, 16.6}), kSite, {});
  EXPECT_NE(plan.status, LandingPlanStatus::kSuccess) << plan.message;
  EXPECT_FALSE(plan.unseen) << plan.message;
}

}  // namespace
}  // namespace lander::planning
