#include "autonomy/planning/descent_start.h"

#include <cstdio>

namespace lander::planning {

DescentStarts FindDescentStarts(CollisionChecker& checker, const Eigen::Vector3d& site_W,
                                double min_height, double max_height, double step) {
  DescentStarts starts;
  const int steps = static_cast<int>(std::floor((max_height - min_height) / step + 1e-9));
  for (int i = 0; i <= steps; ++i) {
    const double h = min_height + i * step;
    const Eigen::Vector3d hover_W = site_W + Eigen::Vector3d(0, 0, h);
    checker.SetGoal(hover_W, site_W);
    if (!checker.IsStateValid(hover_W)) continue;
    const DescentCheck descent = checker.CheckDescent();
    if (!descent.clear) {
      if (starts.heights.empty()) {
        starts.descent_blocked = true;
        starts.message = descent.message;
      }
      break;
    }
    starts.heights.push_back(h);
  }
  if (starts.heights.empty() && !starts.descent_blocked) {
    char text[200];
    std::snprintf(text, sizeof(text),
                  "every hover point %.2f to %.2f m above the site is within %.2f m of an "
                  "occupied or unknown cell",
                  min_height, max_height, checker.options().ClearanceRadius());
    starts.message = text;
  }
  return starts;
}

}  // namespace lander::planning
