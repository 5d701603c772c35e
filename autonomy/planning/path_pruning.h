#pragma once

#include <Eigen/Core>
#include <vector>

#include "autonomy/planning/collision_checker.h"

namespace lander::planning {

// line-of-sight pruning (paper, section III-D): the fewest of the path's states such that each
// consecutive pair sees each other (a valid straight motion), ties broken by the shorter length.
// a shortest path over the path's visibility graph, so it is the minimum among the path's own
// states, not just greedy. keeps the first and last state; drops repeated points. a path whose
// own edges are invalid is returned with those edges kept.
std::vector<Eigen::Vector3d> PrunePath(const std::vector<Eigen::Vector3d>& path_W,
                                       const CollisionChecker& checker);

// m, summed length of the polyline
double PathLength(const std::vector<Eigen::Vector3d>& path_W);

}  // namespace lander::planning
