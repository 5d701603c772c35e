#include "tests/support/lawn_mower.h"

#include <algorithm>

#include "autonomy/mission/leg_path.h"

namespace lander::test_support {

std::vector<Eigen::Vector3d> LawnMowerFrames(const Eigen::AlignedBox2d& area, double frame_spacing,
                                             double lane_spacing, double altitude) {
  const std::vector<Eigen::Vector3d> corners =
      mission::LawnMowerCorners(area.min(), area.max(), altitude, lane_spacing);
  // one lane's x positions from its west end, accumulated as the frames are flown
  std::vector<double> xs;
  for (double x = area.min().x(); x <= area.max().x() + 1e-9; x += frame_spacing) xs.push_back(x);
  std::vector<Eigen::Vector3d> positions;
  for (size_t i = 0; i + 1 < corners.size(); i += 2) {
    const bool eastward = corners[i].x() <= corners[i + 1].x();
    for (size_t j = 0; j < xs.size(); ++j) {
      const double x = eastward ? xs[j] : xs[xs.size() - 1 - j];
      positions.emplace_back(x, corners[i].y(), altitude);
    }
  }
  return positions;
}

}  // namespace lander::test_support
