#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "autonomy/msgs/state_estimate.h"
#include "autonomy/planning/collision_checker.h"
#include "autonomy/planning/feasibility.h"
#include "autonomy/planning/polynomial_trajectory.h"
#include "autonomy/planning/rrt_star.h"
#include "autonomy/planning/time_allocation.h"

namespace octomap {
class OcTree;
}

namespace lander::planning {

// the landing trajectory of the paper's section III-D: RRT* on the OctoMap to a hover point
// above the chosen site, line-of-sight pruning, minimum-snap polynomials through the waypoints
// with optimised segment times, then a vertical descent onto the site. the hover point is the
// lowest from which the vertical descent is free in the map (descent_start.h): beside a parapet
// or under unseen space a site may be reachable only by a descent from higher up
struct LandingPlannerOptions {
  double hover_height = 2.0;        // m above the site: the lowest height the descent may begin at
  double max_hover_height = 6.0;    // m above the site: the highest, >= hover_height
  double hover_height_step = 0.25;  // m between the descent start heights tried
  // descent starts whose approach is planned (each at least 1 m above the last that failed)
  // before the plan fails
  int max_approach_attempts = 3;
  double touchdown_height = 0.25;  // m, body origin above the site at the end (landing gear)
  double descent_speed = 0.5;      // m/s, peak speed of the vertical descent
  // the search box is the box of start, hover point and site grown by these margins
  double bounds_margin_horizontal = 10.0;  // m
  double bounds_margin_up = 10.0;          // m, above the higher of start and hover point
  double bounds_margin_down = 1.0;         // m, below the lower of start and hover point
  // begin with the estimate's velocity (a replan in flight); false begins at rest
  bool use_start_velocity = true;
  // times a segment whose polynomial leaves the free space is split at the midpoint of its
  // straight line and re-solved (Richter, Bry and Roy 2016, "ensuring collision-free trajectories")
  int max_collision_repairs = 10;
  double trajectory_check_spacing = 0.05;  // m of arc between checks of the final trajectory

  CollisionOptions collision;
  RrtStarOptions rrt;
  TimeAllocationOptions time_allocation;
  FeasibilityOptions feasibility;
  YawOptions yaw;             // constant_yaw is replaced by the estimate's yaw when use_start_yaw
  bool use_start_yaw = true;  // start the heading profile at the estimate's heading

  std::string Validate() const;  // "" or e.g. "rrt.range = -1: must be > 0"
};

enum class LandingPlanStatus {
  kSuccess,
  kInvalidOptions,
  kStartInvalid,           // the vehicle's position collides or lies outside the map snapshot
  kGoalInvalid,            // every hover point in the range collides or is near unknown space
  kDescentBlocked,         // something occupied or unknown in the descent column
  kNoPath,                 // RRT* ran out of time or iterations without reaching the goal
  kTrajectoryInCollision,  // the polynomial still collides after max_collision_repairs
  kInfeasible,             // the limits still break after max_stretch_steps
};
const char* ToString(LandingPlanStatus status);

struct LandingPlanSummary {
  double planning_time = 0.0;        // s, wall clock of the whole plan (reported, never decides)
  double search_time = 0.0;          // s, wall clock of RRT*
  int iterations = 0;                // RRT* iterations; 0 when the straight line was clear
  double path_cost = 0.0;            // m, length of the searched path, start to hover point
  double pruned_length = 0.0;        // m, length after line-of-sight pruning
  int num_waypoints = 0;             // of the approach polynomial, start and hover point included
  double trajectory_duration = 0.0;  // s, approach and descent
  double trajectory_length = 0.0;    // m, arc length of approach and descent
  double snap_cost = 0.0;            // m^2/s^7, of the approach
  double stretch_factor = 1.0;       // the uniform time stretch feasibility needed
  int collision_repairs = 0;         // midpoints inserted
  int time_evaluations = 0;          // NLopt cost evaluations

  std::string ToString() const;
};

struct LandingPlan {
  LandingPlanStatus status = LandingPlanStatus::kInvalidOptions;
  std::string message;
  // a kGoalInvalid or kDescentBlocked that space the map has not seen caused alone (nothing
  // occupied near the hover points or in the column): seen from above, the site may be reachable
  bool unseen = false;
  PolynomialTrajectory trajectory;           // sim time, start -> hover point -> touchdown
  std::vector<Eigen::Vector3d> path_W;       // RRT* path, start to hover point
  std::vector<Eigen::Vector3d> waypoints_W;  // approach waypoints, start to hover point
  Eigen::Vector3d hover_W = Eigen::Vector3d::Zero();
  double descent_start_time = 0.0;  // s, sim time the vertical descent begins
  FeasibilityReport feasibility;    // of the whole trajectory
  LandingPlanSummary summary;
};

// plans from the estimate's position (and velocity) to the site: a point on the surface. surface,
// when given, is the fine top surface round the site: the descent column is checked on it
// where it saw the whole column (CollisionChecker::CheckDescent)
LandingPlan PlanLanding(const octomap::OcTree& map, const msgs::StateEstimate& state,
                        const Eigen::Vector3d& site_W, const LandingPlannerOptions& options,
                        std::shared_ptr<const SurfacePatch> surface = nullptr);

}  // namespace lander::planning
