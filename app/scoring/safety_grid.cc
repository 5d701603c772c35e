#include "app/scoring/safety_grid.h"

#include <opencv2/core.hpp>

namespace lander::scoring {

perception::SafetyGrid SafetyGridFromTruth(const worlds::GroundTruth& truth) {
  const worlds::MapFrame& frame = truth.frame();
  perception::SafetyGrid grid;
  grid.resolution = frame.cell;
  // the southern edge: worlds' last row
  grid.origin_W = Eigen::Vector2d(frame.x_min, frame.y_max - frame.rows * frame.cell);
  cv::flip(truth.safety().safe, grid.safe, 0);
  grid.safe_is_footprint = true;  // worlds fits its plane over the footprint of each cell
  return grid;
}

cv::Mat HeightGridFromTruth(const worlds::GroundTruth& truth) {
  cv::Mat height;
  cv::flip(truth.height(), height, 0);
  return height;
}

}  // namespace lander::scoring
