#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

#include "autonomy/planning/occupancy_grid.h"
#include "autonomy/planning/surface_patch.h"

namespace lander::planning {

// what "the vehicle fits here" means on the planning OctoMap (paper, section III-D: the path is
// collision free in the OctoMap of section III-C).
struct CollisionOptions {
  // m, sphere about the body origin holding airframe and rotors (0.325 m arm + 0.165 m rotor)
  double vehicle_radius = 0.5;
  double safety_margin = 0.3;  // m, added to vehicle_radius in every check
  // unknown cells away from the goal region and the descent column: true lets the path through
  // space the downward camera never saw (e.g. above the survey altitude)
  bool unknown_is_free = true;
  double goal_region_radius = 2.0;  // m, about the hover point, where unknown cells always block
  // m, the descent column ignores cells whose top is at most this far above the site: the
  // ground the vehicle lands on. the 0.5 m OctoMap quantises the surface by up to one cell, and
  // the site's height and the mapped points differ by depth noise: a site 3 cm below a cell
  // boundary whose points reach just above it has that cell's top 0.53 m above the site
  double ground_tolerance = 0.6;
  double motion_resolution = 0.1;  // m, spacing of the state checks along a straight motion
  // m, added to vehicle_radius round the vertical descent column, <= safety_margin: the slow
  // descent holds its position over the site far tighter than the approach tracks its polynomial
  double descent_margin = 0.15;
  // m: on the fine surface (SurfacePatch), what stands at most this far above the site within the
  // descent column passes under the airframe: the rotors are the landing gear's 0.25 m above the
  // feet, and the detector has vouched for the footprint itself
  double descent_ground_clearance = 0.15;

  std::string Validate() const;
  double ClearanceRadius() const { return vehicle_radius + safety_margin; }
  double DescentClearanceRadius() const { return vehicle_radius + descent_margin; }
};

// the outcome of checking the vertical descent from the hover point to the site
struct DescentCheck {
  bool clear = false;
  // blocked by space the map has not seen alone (no occupied cell, no surface in the column): a
  // look from above may clear it
  bool unseen = false;
  std::string message;  // what blocks the column, and where
};

// state and motion validity for the planner, on a grid snapshot of the OctoMap
class CollisionChecker {
 public:
  CollisionChecker(std::shared_ptr<const OccupancyGrid> grid, const CollisionOptions& options);

  // the landing site and the hover point above it: unknown cells block near them
  void SetGoal(const Eigen::Vector3d& hover_W, const Eigen::Vector3d& site_W);

  // the vehicle sphere (radius + margin) at p_W touches no occupied cell, and no unknown cell
  // where unknown blocks; p_W must lie inside the grid
  bool IsStateValid(const Eigen::Vector3d& p_W) const;
  // every point of the straight segment: checked at most motion_resolution apart (the margin
  // covers the gaps), in longer steps where the distance transform proves the stretch clear
  bool IsMotionValid(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W) const;
  // the fine top surface round the goal (null: none). where it has seen every cell of the
  // descent column, the column is checked on it instead of on the grid
  void SetSurface(std::shared_ptr<const SurfacePatch> surface) { surface_ = std::move(surface); }
  // the descent column: a vertical cylinder of the descent clearance radius from the site (plus
  // the ground tolerance) up to that radius above the hover point, free of occupied and unknown
  // cells; or, on a surface that saw all of it, no surface in it more than the descent ground
  // clearance above the site
  DescentCheck CheckDescent() const;

  // m, distance from p_W to the nearest occupied cell (exact below max_distance)
  double Clearance(const Eigen::Vector3d& p_W, double max_distance) const;

  const OccupancyGrid& grid() const { return *grid_; }
  const CollisionOptions& options() const { return options_; }

 private:
  bool UnknownBlocks(const Eigen::Vector3d& p_W) const;
  // the column on the surface; false when a cell of it is unseen (the grid decides then)
  bool CheckDescentOnSurface(DescentCheck* check) const;

  std::shared_ptr<const OccupancyGrid> grid_;
  std::shared_ptr<const SurfacePatch> surface_;
  CollisionOptions options_;
  bool has_goal_ = false;
  Eigen::Vector3d hover_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d site_W_ = Eigen::Vector3d::Zero();
};

}  // namespace lander::planning
