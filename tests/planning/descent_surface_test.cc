// the descent column on the fine top surface (SurfacePatch) against the 0.5 m OctoMap: a slab
// whose top is z = 2 m with a block standing 0.8 m on it. the block's near face is 0.7 m from the
// site, clear of the 0.65 m descent column (the vehicle's 0.5 m radius + 0.15 m descent
// margin); the OctoMap's leaf holding that face spans x 0.5..1.0, so there the column is blocked
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "autonomy/planning/collision_checker.h"
#include "autonomy/planning/landing_planner.h"
#include "tests/support/planning_scene.h"

namespace lander::planning {
namespace {

using test_support::Box;

const Eigen::Vector3d kMin(-10, -10, -2), kMax(10, 10, 12);
const Eigen::Vector3d kSite(0.0, 0.0, 2.0);

// the ground, the slab and the block whose near face is at x = near_x
std::vector<Box> Scene(double near_x, double block_height = 0.8) {
  return {{{-10, -10, -1}, {10, 10, 0}},
          {{-4, -4, 0}, {4, 4, 2}},
          {{near_x, -0.3, 2}, {near_x + 0.4, 0.3, 2 + block_height}}};
}

// the exact top surface of the boxes on a 0.1 m grid round the site (NaN nowhere)
std::shared_ptr<SurfacePatch> Surface(const std::vector<Box>& boxes) {
  auto patch = std::make_shared<SurfacePatch>();
  patch->origin_W = Eigen::Vector2d(-1.5, -1.5);
  patch->cell_size = 0.1;
  patch->cols = patch->rows = 30;
  for (int row = 0; row < patch->rows; ++row) {
    for (int col = 0; col < patch->cols; ++col) {
      const Eigen::Vector2d c = patch->origin_W + 0.1 * Eigen::Vector2d(col + 0.5, row + 0.5);
      float top = -std::numeric_limits<float>::infinity();
      for (const Box& b : boxes) {
        if (c.x() > b.min.x() && c.x() < b.max.x() && c.y() > b.min.y() && c.y() < b.max.y())
          top = std::max(top, static_cast<float>(b.max.z()));
      }
      patch->top.push_back(top);
    }
  }
  return patch;
}

DescentCheck Check(const std::vector<Box>& boxes, std::shared_ptr<const SurfacePatch> surface) {
  const octomap::OcTree tree = test_support::BuildScene(boxes, kMin, kMax);
  CollisionChecker checker(std::make_shared<OccupancyGrid>(tree, Eigen::Vector3d(-9, -9, -1.5),
                                                           Eigen::Vector3d(9, 9, 11)),
                           CollisionOptions{});
  checker.SetGoal(kSite + Eigen::Vector3d(0, 0, 2), kSite);
  checker.SetSurface(std::move(surface));
  return checker.CheckDescent();
}

TEST(DescentSurface, TheOctomapBlocksABlockThatTheSurfaceShowsClear) {
  const std::vector<Box> scene = Scene(0.7);
  const DescentCheck on_grid = Check(scene, nullptr);
  EXPECT_FALSE(on_grid.clear);
  EXPECT_NE(on_grid.message.find("occupied cell at (0.75"), std::string::npos) << on_grid.message;
  const DescentCheck on_surface = Check(scene, Surface(scene));
  EXPECT_TRUE(on_surface.clear) << on_surface.message;
}

TEST(DescentSurface, ABlockInsideTheColumnBlocksItOnTheSurface) {
  const std::vector<Box> scene = Scene(0.6);  // its face cells span x 0.6..0.7: 0.6 < 0.65 m
  const DescentCheck check = Check(scene, Surface(scene));
  EXPECT_FALSE(check.clear);
  EXPECT_NE(check.message.find("surface at (0.65"), std::string::npos) << check.message;
  EXPECT_NE(check.message.find("0.8 m above the site"), std::string::npos) << check.message;
}

TEST(DescentSurface, WhatStandsBelowTheGroundClearancePassesUnderTheAirframe) {
  // 0.1 m and 0.2 m bricks 0.3 m from the site, under the rotors' ring: the default clearance
  // (0.15 m) lets the first through and not the second
  const std::vector<Box> low = Scene(0.3, 0.1), high = Scene(0.3, 0.2);
  EXPECT_TRUE(Check(low, Surface(low)).clear);
  const DescentCheck blocked = Check(high, Surface(high));
  EXPECT_FALSE(blocked.clear);
  EXPECT_NE(blocked.message.find("0.2 m above the site"), std::string::npos) << blocked.message;
}

TEST(DescentSurface, AnUnseenCellInTheColumnLeavesTheDecisionToTheOctomap) {
  const std::vector<Box> scene = Scene(0.7);
  std::shared_ptr<SurfacePatch> surface = Surface(scene);
  surface->top[15 * surface->cols + 12] = NAN;  // the cell at (-0.25, 0.05), inside the column
  const DescentCheck check = Check(scene, surface);
  EXPECT_FALSE(check.clear);
  EXPECT_NE(check.message.find("occupied cell"), std::string::npos) << check.message;
}

TEST(DescentSurface, TheLandingPlanUsesTheSurfaceGivenIt) {
  const std::vector<Box> scene = Scene(0.7);
  const octomap::OcTree tree = test_support::BuildScene(scene, kMin, kMax);
  msgs::StateEstimate state;
  state.t = 10.0;
  state.p_W = Eigen::Vector3d(-3.0, -2.0, 7.0);
  const LandingPlan without = PlanLanding(tree, state, kSite, LandingPlannerOptions{});
  EXPECT_EQ(without.status, LandingPlanStatus::kDescentBlocked) << without.message;
  const LandingPlan with = PlanLanding(tree, state, kSite, LandingPlannerOptions{}, Surface(scene));
  ASSERT_EQ(with.status, LandingPlanStatus::kSuccess) << with.message;
  // the descent ends on the site
  const Eigen::Vector3d end = with.trajectory.Evaluate(with.trajectory.end_time(), 0);
  EXPECT_NEAR((end - (kSite + Eigen::Vector3d(0, 0, 0.25))).norm(), 0.0, 1e-6);
}

}  // namespace
}  // namespace lander::planning
