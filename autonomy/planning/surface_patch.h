#pragma once

#include <Eigen/Core>
#include <cmath>
#include <vector>

namespace lander::planning {

// the top surface round a site on a fine horizontal grid (a copy of the on-board surface map,
// mapping/surface_map.h): what the vertical descent checks instead of the 0.5 m OctoMap where
// the camera saw every cell of the column
struct SurfacePatch {
  Eigen::Vector2d origin_W = Eigen::Vector2d::Zero();  // m, W x y of the corner of cell (0, 0)
  double cell_size = 0.1;                              // m
  int cols = 0;                                        // along +x
  int rows = 0;                                        // along +y
  std::vector<float> top;  // m, W z of the top surface, row-major (row = y); NaN unseen

  bool empty() const { return cols <= 0 || rows <= 0; }
  // NaN outside the patch or where unseen
  float At(int col, int row) const {
    if (col < 0 || row < 0 || col >= cols || row >= rows) return NAN;
    return top[static_cast<size_t>(row) * cols + col];
  }
};

}  // namespace lander::planning
