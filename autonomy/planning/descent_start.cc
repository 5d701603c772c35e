#include "autonomy/planning/descent_start.h"

#include <cstdio>

namespace lander::planning {

DescentStarts FindDescentStarts(CollisionChecker& checker, const Eigen::Vector3d& site_W,
                                double min_height, double max_height, double step) {
  DescentStarts starts;
  const double r = checker.options().ClearanceRadius();
  bool occupied = false;  // an occupied cell refused some hover point
  const int steps = static_cast<int>(std::floor((max_height - min_height) / step + 1e-9));
  for (int i = 0; i <= steps; ++i) {
    const double h = min_height + i * step;
    const Eigen::Vector3d hover_W = site_W + Eigen::Vector3d(0, 0, h);
    checker.SetGoal(hover_W, site_W);
    if (!checker.IsStateValid(hover_W)) {
      occupied = occupied || checker.Clearance(hover_W, r) < r;
      continue;
    }
    const DescentCheck descent = checker.CheckDescent();
    if (!descent.clear) {
      if (starts.heights.empty()) {
        starts.descent_blocked = true;
        starts.unseen = descent.unseen && !occupied;
        starts.message = descent.message;
      }
      break;
    }
    starts.heights.push_back(h);
  }
  if (starts.heights.empty() && !starts.descent_blocked) {
    starts.unseen = !occupied;
    char text[200];
    std::snprintf(text, sizeof(text),
                  "every hover point %.2f to %.2f m above the site is within %.2f m of %s",
                  min_height, max_height, r,
                  occupied ? "an occupied or unknown cell" : "an unknown cell (unseen space)");
    starts.message = text;
  }
  return starts;
}

}  // namespace lander::planning
