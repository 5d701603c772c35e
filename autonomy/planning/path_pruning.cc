#include "autonomy/planning/path_pruning.h"

#include <limits>

namespace lander::planning {

double PathLength(const std::vector<Eigen::Vector3d>& path_W) {
  double length = 0.0;
  for (size_t i = 1; i < path_W.size(); ++i) length += (path_W[i] - path_W[i - 1]).norm();
  return length;
}

std::vector<Eigen::Vector3d> PrunePath(const std::vector<Eigen::Vector3d>& path_W,
                                       const CollisionChecker& checker) {
  // repeated points would give zero-length segments, which no polynomial time can fit
  std::vector<Eigen::Vector3d> points;
  for (const Eigen::Vector3d& p : path_W) {
    if (points.empty() || (p - points.back()).norm() > 1e-6) points.push_back(p);
  }
  const int n = int(points.size());
  if (n <= 2) return points;

  // hops[j], length[j]: the best way from points[0] to points[j]; the visibility graph is a DAG
  // along the path, so one sweep in order settles it
  std::vector<int> hops(n, std::numeric_limits<int>::max()), previous(n, -1);
  std::vector<double> length(n, std::numeric_limits<double>::infinity());
  hops[0] = 0;
  length[0] = 0.0;
  for (int j = 1; j < n; ++j) {
    for (int i = 0; i < j; ++i) {
      if (hops[i] == std::numeric_limits<int>::max()) continue;
      const int h = hops[i] + 1;
      const double l = length[i] + (points[j] - points[i]).norm();
      if (h > hops[j] || (h == hops[j] && l >= length[j])) continue;
      // the path's own edge is kept even if invalid, so the sweep always reaches the end
      if (i != j - 1 && !checker.IsMotionValid(points[i], points[j])) continue;
      hops[j] = h;
      length[j] = l;
      previous[j] = i;
    }
  }
  std::vector<Eigen::Vector3d> pruned;
  for (int j = n - 1; j >= 0; j = previous[j]) pruned.insert(pruned.begin(), points[j]);
  return pruned;
}

}  // namespace lander::planning
