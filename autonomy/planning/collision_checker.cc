#include "autonomy/planning/collision_checker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/validation.h"

namespace lander::planning {

std::string CollisionOptions::Validate() const {
  if (!IsPositive(vehicle_radius))
    return FieldError("vehicle_radius", vehicle_radius, "must be > 0");
  if (!IsNonNegative(safety_margin))
    return FieldError("safety_margin", safety_margin, "must be >= 0");
  if (!IsNonNegative(goal_region_radius)) {
    return FieldError("goal_region_radius", goal_region_radius, "must be >= 0");
  }
  if (!IsNonNegative(ground_tolerance)) {
    return FieldError("ground_tolerance", ground_tolerance, "must be >= 0");
  }
  if (!IsPositive(motion_resolution)) {
    return FieldError("motion_resolution", motion_resolution, "must be > 0");
  }
  if (!IsNonNegative(descent_ground_clearance)) {
    return FieldError("descent_ground_clearance", descent_ground_clearance, "must be >= 0");
  }
  if (!IsNonNegative(descent_margin) || descent_margin > safety_margin) {
    return FieldError("descent_margin", descent_margin, "must be in [0, safety_margin] m");
  }
  // a gap between two checks must stay inside the margin, or a thin obstacle slips through
  if (motion_resolution > 2.0 * safety_margin + 1e-12) {
    return FieldError("motion_resolution", motion_resolution, "must be <= 2 * safety_margin");
  }
  return "";
}

CollisionChecker::CollisionChecker(std::shared_ptr<const OccupancyGrid> grid,
                                   const CollisionOptions& options)
    : grid_(std::move(grid)), options_(options) {}

void CollisionChecker::SetGoal(const Eigen::Vector3d& hover_W, const Eigen::Vector3d& site_W) {
  has_goal_ = true;
  hover_W_ = hover_W;
  site_W_ = site_W;
}

bool CollisionChecker::UnknownBlocks(const Eigen::Vector3d& p_W) const {
  if (!options_.unknown_is_free) return true;
  if (!has_goal_) return false;
  if ((p_W - hover_W_).norm() < options_.goal_region_radius) return true;
  // inside the descent column (widened by the clearance radius)
  const double r = options_.ClearanceRadius();
  return (p_W.head<2>() - site_W_.head<2>()).norm() < r && p_W.z() >= site_W_.z() &&
         p_W.z() <= hover_W_.z() + r;
}

bool CollisionChecker::IsStateValid(const Eigen::Vector3d& p_W) const {
  if (!p_W.allFinite()) return false;
  const double r = options_.ClearanceRadius();
  if (grid_->DistanceTo(p_W, OccupancyGrid::Cell::kOccupied, r) < r) return false;
  if (UnknownBlocks(p_W) && grid_->DistanceTo(p_W, OccupancyGrid::Cell::kUnknown, r) < r) {
    return false;
  }
  return true;
}

bool CollisionChecker::IsMotionValid(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W) const {
  const double length = (b_W - a_W).norm();
  const Eigen::Vector3d direction =
      length > 0.0 ? Eigen::Vector3d((b_W - a_W) / length) : Eigen::Vector3d::Zero();
  const double r = options_.ClearanceRadius();
  const bool unknown_may_block = !options_.unknown_is_free || has_goal_;
  // sphere tracing: far from anything that blocks, the distance transform proves a whole stretch
  // valid in one step; near obstacles the steps fall back to motion_resolution
  for (double s = 0.0;;) {
    const Eigen::Vector3d p = a_W + s * direction;
    if (!IsStateValid(p)) return false;
    if (s >= length) return true;
    double slack = grid_->DistanceLowerBound(p, OccupancyGrid::Cell::kOccupied);
    if (unknown_may_block) {
      slack = std::min(slack, grid_->DistanceLowerBound(p, OccupancyGrid::Cell::kUnknown));
    }
    s = std::min(length, s + std::max(options_.motion_resolution, slack - r));
  }
}

double CollisionChecker::Clearance(const Eigen::Vector3d& p_W, double max_distance) const {
  return grid_->DistanceTo(p_W, OccupancyGrid::Cell::kOccupied, max_distance);
}

DescentCheck CollisionChecker::CheckDescent() const {
  DescentCheck check;
  if (!has_goal_) {
    check.message = "no goal set";
    return check;
  }
  if (surface_ && CheckDescentOnSurface(&check)) return check;
  const OccupancyGrid& grid = *grid_;
  const double r = options_.DescentClearanceRadius();
  const double bottom = site_W_.z() + options_.ground_tolerance;
  const double top = hover_W_.z() + r;
  const Eigen::Vector3i lo =
      grid.IndexOf(Eigen::Vector3d(site_W_.x() - r, site_W_.y() - r, bottom));
  const Eigen::Vector3i hi = grid.IndexOf(Eigen::Vector3d(site_W_.x() + r, site_W_.y() + r, top));
  const double res = grid.resolution();
  // an occupied cell is named before an unknown one: only a column with nothing occupied in it
  // is blocked by what the map has not seen alone
  std::string unknown;
  for (int iz = lo.z(); iz <= hi.z(); ++iz) {
    for (int iy = lo.y(); iy <= hi.y(); ++iy) {
      for (int ix = lo.x(); ix <= hi.x(); ++ix) {
        const Eigen::Vector3i index(ix, iy, iz);
        const OccupancyGrid::Cell cell = grid.At(index);
        if (cell == OccupancyGrid::Cell::kFree) continue;
        if (cell == OccupancyGrid::Cell::kUnknown && !unknown.empty()) continue;
        const Eigen::Vector3d box_min = grid.CellMin(index);
        if (box_min.z() + res <= bottom + 1e-9) continue;  // the ground under the site
        // horizontal distance from the column's axis to the cell's footprint
        const Eigen::Vector2d box_lo = box_min.head<2>();
        const Eigen::Vector2d box_hi = box_lo.array() + res;
        const Eigen::Vector2d site = site_W_.head<2>();
        const Eigen::Vector2d gap =
            (box_lo - site).cwiseMax(site - box_hi).cwiseMax(Eigen::Vector2d::Zero());
        if (gap.norm() >= r) continue;
        std::ostringstream out;
        out << (cell == OccupancyGrid::Cell::kOccupied ? "occupied" : "unknown") << " cell at ("
            << box_min.x() + 0.5 * res << ", " << box_min.y() + 0.5 * res << ", "
            << box_min.z() + 0.5 * res << ") m within " << r
            << " m of the descent column above the site";
        if (cell == OccupancyGrid::Cell::kUnknown) {
          unknown = out.str();
          continue;
        }
        check.message = out.str();
        return check;
      }
    }
  }
  if (!unknown.empty()) {
    check.unseen = true;
    check.message = unknown;
    return check;
  }
  check.clear = true;
  return check;
}

bool CollisionChecker::CheckDescentOnSurface(DescentCheck* check) const {
  const SurfacePatch& surface = *surface_;
  const double r = options_.DescentClearanceRadius();
  const double cell = surface.cell_size;
  const Eigen::Vector2d site = site_W_.head<2>();
  const Eigen::Vector2d lo = (site.array() - r - surface.origin_W.array()) / cell;
  const Eigen::Vector2d hi = (site.array() + r - surface.origin_W.array()) / cell;
  const double limit = site_W_.z() + options_.descent_ground_clearance;
  // the highest cell of the column above the limit, if any: the one named
  double worst = -std::numeric_limits<double>::infinity();
  Eigen::Vector2d worst_W = Eigen::Vector2d::Zero();
  for (int row = static_cast<int>(std::floor(lo.y())); row <= static_cast<int>(std::floor(hi.y()));
       ++row) {
    for (int col = static_cast<int>(std::floor(lo.x()));
         col <= static_cast<int>(std::floor(hi.x())); ++col) {
      const Eigen::Vector2d box_lo = surface.origin_W + cell * Eigen::Vector2d(col, row);
      const Eigen::Vector2d box_hi = box_lo.array() + cell;
      const Eigen::Vector2d gap =
          (box_lo - site).cwiseMax(site - box_hi).cwiseMax(Eigen::Vector2d::Zero());
      if (gap.norm() >= r) continue;
      const float top = surface.At(col, row);
      if (std::isnan(top)) return false;  // unseen: the grid decides
      if (top > limit && top > worst) {
        worst = top;
        worst_W = 0.5 * (box_lo + box_hi);
      }
    }
  }
  check->clear = !(worst > limit);
  if (!check->clear) {
    std::ostringstream out;
    out << "surface at (" << worst_W.x() << ", " << worst_W.y() << ", " << worst << ") m, "
        << worst - site_W_.z() << " m above the site, within " << r << " m of the descent column";
    check->message = out.str();
  }
  return true;
}

}  // namespace lander::planning
