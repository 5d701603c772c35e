#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "autonomy/planning/collision_checker.h"

namespace lander::planning {

// where the final vertical descent onto a site may begin: the heights above the site (m) from
// which the descent is free in the OctoMap, lowest first
struct DescentStarts {
  std::vector<double> heights;  // m above the site, ascending
  // why there are none: the hover point is within the clearance radius everywhere in the range
  // (goal_invalid), or the column below the lowest valid one is blocked (descent_blocked)
  bool descent_blocked = false;
  // no occupied cell refused a hover point or blocked the column: unknown space alone did (the
  // camera looks down, so what lies level with or above it stays unseen). a look from above may
  // reveal it
  bool unseen = false;
  std::string message;
};

// from min_height up to max_height in steps of step (m): a height is a descent start when the
// vehicle sphere there (the approach clearance, unknown space blocking near it) is clear and the
// vertical column from it down to the site (the descent clearance) is free. the column only
// grows with the height, so the search ends at the first blocked column; a hover point that is
// within the clearance of an obstacle or of unknown space (a parapet beside the site, the unseen
// space below a wall's top) may be clear higher up. the checker's goal is left at the last
// height checked
DescentStarts FindDescentStarts(CollisionChecker& checker, const Eigen::Vector3d& site_W,
                                double min_height, double max_height, double step);

}  // namespace lander::planning
