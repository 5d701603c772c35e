#pragma once

#include <Eigen/Core>
#include <cmath>

namespace lander::worlds {

// where a raster map lies in W: row 0 is the northern edge (y = y_max) and columns run east from
// x = x_min, as an image of the ground seen from above with north up. cell (r, c) is the square
// of side cell whose centre is CellCentre(r, c)
struct MapFrame {
  double x_min = 0;    // m, western edge
  double y_max = 0;    // m, northern edge
  double cell = 0.05;  // m
  int rows = 0, cols = 0;

  Eigen::Vector2d CellCentre(int r, int c) const {
    return {x_min + (c + 0.5) * cell, y_max - (r + 0.5) * cell};
  }
  // the cell holding (x, y); false outside the map
  bool CellOf(double x, double y, int* r, int* c) const {
    const double u = std::floor((x - x_min) / cell), v = std::floor((y_max - y) / cell);
    if (!(u >= 0 && v >= 0 && u < cols && v < rows)) return false;
    *r = static_cast<int>(v);
    *c = static_cast<int>(u);
    return true;
  }
};

}  // namespace lander::worlds
