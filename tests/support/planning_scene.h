// the planning tests' scenes: the analytic boxes (ray_caster.h) as a fully observed OctoMap
#pragma once

#include <octomap/OcTree.h>

#include <Eigen/Core>
#include <vector>

#include "tests/support/ray_caster.h"

namespace lander::test_support {

// an OctoMap of a known scene: every 0.5 m voxel in [min_W, max_W] is observed, occupied when
// its centre lies inside one of the boxes, free otherwise (space outside stays unknown)
octomap::OcTree BuildScene(const std::vector<Box>& occupied, const Eigen::Vector3d& min_W,
                           const Eigen::Vector3d& max_W, double resolution = 0.5);

// m, distance from p_W to the nearest occupied leaf of the tree, by brute force over the tree
// itself (independent of the planner's grid)
class OccupiedLeaves {
 public:
  explicit OccupiedLeaves(const octomap::OcTree& tree);
  double Distance(const Eigen::Vector3d& p_W) const;
  size_t size() const { return boxes_.size(); }

 private:
  std::vector<Box> boxes_;
};

// the ground (a slab with its top at z = 0) and a wall across x = wall_x, 1 m thick, spanning
// y in [-half_span, half_span] and z up to height; with a window when window_size > 0
// (centred at y = 0, z = window_z)
std::vector<Box> GroundAndWall(double wall_x, double half_span, double height, double window_size,
                               double window_z);

}  // namespace lander::test_support
