#include "tests/support/planning_scene.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lander::test_support {

octomap::OcTree BuildScene(const std::vector<Box>& occupied, const Eigen::Vector3d& min_W,
                           const Eigen::Vector3d& max_W, double resolution) {
  octomap::OcTree tree(resolution);
  const Eigen::Vector3i lo = (min_W / resolution).array().floor().cast<int>();
  const Eigen::Vector3i hi = (max_W / resolution).array().ceil().cast<int>();
  for (int iz = lo.z(); iz < hi.z(); ++iz) {
    for (int iy = lo.y(); iy < hi.y(); ++iy) {
      for (int ix = lo.x(); ix < hi.x(); ++ix) {
        const Eigen::Vector3d c = (Eigen::Vector3d(ix, iy, iz).array() + 0.5) * resolution;
        const bool inside = std::any_of(occupied.begin(), occupied.end(), [&](const Box& b) {
          return (c.array() >= b.min.array()).all() && (c.array() <= b.max.array()).all();
        });
        tree.updateNode(octomap::point3d(float(c.x()), float(c.y()), float(c.z())), inside, true);
      }
    }
  }
  tree.updateInnerOccupancy();
  tree.prune();
  return tree;
}

OccupiedLeaves::OccupiedLeaves(const octomap::OcTree& tree) {
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const octomap::point3d c = it.getCoordinate();
    const Eigen::Vector3d centre(c.x(), c.y(), c.z());
    const double half = 0.5 * it.getSize();
    boxes_.push_back({centre.array() - half, centre.array() + half});
  }
}

double OccupiedLeaves::Distance(const Eigen::Vector3d& p_W) const {
  double best = std::numeric_limits<double>::infinity();
  for (const Box& b : boxes_) {
    const Eigen::Vector3d gap =
        (b.min - p_W).cwiseMax(p_W - b.max).cwiseMax(Eigen::Vector3d::Zero());
    best = std::min(best, gap.norm());
  }
  return best;
}

std::vector<Box> GroundAndWall(double wall_x, double half_span, double height, double window_size,
                               double window_z) {
  std::vector<Box> boxes;
  boxes.push_back({{-100, -100, -1.0}, {100, 100, 0.0}});  // ground
  const double x0 = wall_x - 0.5, x1 = wall_x + 0.5;
  if (window_size <= 0.0) {
    boxes.push_back({{x0, -half_span, 0.0}, {x1, half_span, height}});
    return boxes;
  }
  const double h = 0.5 * window_size;
  boxes.push_back({{x0, -half_span, 0.0}, {x1, -h, height}});  // left of the window
  boxes.push_back({{x0, h, 0.0}, {x1, half_span, height}});    // right of the window
  boxes.push_back({{x0, -h, 0.0}, {x1, h, window_z - h}});     // below
  boxes.push_back({{x0, -h, window_z + h}, {x1, h, height}});  // above
  return boxes;
}

}  // namespace lander::test_support
