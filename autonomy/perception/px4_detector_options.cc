#include "autonomy/perception/px4_detector_options.h"

#include <cmath>

#include "core/validation.h"

namespace lander::perception {

std::string Px4DetectorOptions::Validate() const {
  if (!IsPositive(cell_size)) return FieldError("cell_size", cell_size, "must be > 0");
  if (!(IsPositive(grid_size) && grid_size >= cell_size && grid_size / cell_size <= 4096))
    return FieldError("grid_size", grid_size, "must be >= cell_size and <= 4096 cells");
  if (!IsNonNegative(n_points_threshold))
    return FieldError("n_points_threshold", n_points_threshold, "must be >= 0");
  if (!IsNonNegative(std_dev_threshold))
    return FieldError("std_dev_threshold", std_dev_threshold, "must be >= 0");
  if (smoothing_size < 0 || smoothing_size > 100)
    return FieldError("smoothing_size", smoothing_size, "must be in [0, 100]");
  if (!IsNonNegative(mean_diff_threshold))
    return FieldError("mean_diff_threshold", mean_diff_threshold, "must be >= 0");
  if (max_n_mean_diff_cells < 0)
    return FieldError("max_n_mean_diff_cells", max_n_mean_diff_cells, "must be >= 0");
  if (min_n_land_cells < 0) return FieldError("min_n_land_cells", min_n_land_cells, "must be >= 0");
  if (!IsInUnitInterval(alpha)) return FieldError("alpha", alpha, "must be in [0, 1]");
  if (!IsInUnitInterval(can_land_threshold))
    return FieldError("can_land_threshold", can_land_threshold, "must be in [0, 1]");
  if (smoothing_land_cell < 0 || smoothing_land_cell > 100)
    return FieldError("smoothing_land_cell", smoothing_land_cell, "must be in [0, 100]");
  if (!IsInUnitInterval(beta)) return FieldError("beta", beta, "must be in [0, 1]");
  if (!IsPositive(min_depth)) return FieldError("min_depth", min_depth, "must be > 0");
  if (!(IsPositive(max_depth) && max_depth > min_depth))
    return FieldError("max_depth", max_depth, "must be finite and > min_depth");
  return "";
}

}  // namespace lander::perception
