#include "autonomy/perception/paper_detector_options.h"

#include <cmath>

#include "core/validation.h"

namespace lander::perception {

std::string PaperDetectorOptions::Validate() const {
  if (!IsPositive(min_depth)) return FieldError("min_depth", min_depth, "must be > 0");
  if (!(IsPositive(max_depth) && max_depth > min_depth))
    return FieldError("max_depth", max_depth, "must be finite and > min_depth");
  const struct {
    const char* name;
    double value;
  } weights[] = {{"weight_depth_accuracy", weight_depth_accuracy},
                 {"weight_flatness", weight_flatness},
                 {"weight_steepness", weight_steepness},
                 {"weight_energy", weight_energy}};
  double sum = 0.0;
  for (const auto& w : weights) {
    if (!IsInUnitInterval(w.value)) return FieldError(w.name, w.value, "must be in [0, 1]");
    sum += w.value;
  }
  // eq. 7 constrains the weights to sum to one; 1e-6 forgives decimal round-off only
  if (std::abs(sum - 1.0) > 1e-6)
    return FieldError(
        "weights (weight_depth_accuracy + weight_flatness + weight_steepness + "
        "weight_energy)",
        sum, "must sum to 1");
  if (!IsInUnitInterval(threshold)) return FieldError("threshold", threshold, "must be in [0, 1]");
  if (!(flatness_full_clearance == 0.0 ||
        (flatness_full_clearance >= 1.0 && flatness_full_clearance <= 100.0))) {
    return FieldError("flatness_full_clearance", flatness_full_clearance,
                      "must be 0 (uncapped) or in [1, 100] footprint radii");
  }
  if (!IsPositive(canny_low_step))
    return FieldError("canny_low_step", canny_low_step, "must be > 0");
  if (!(IsPositive(canny_high_step) && canny_high_step >= canny_low_step))
    return FieldError("canny_high_step", canny_high_step, "must be finite and >= canny_low_step");
  if (!IsPositive(quantisation_min_step))
    return FieldError("quantisation_min_step", quantisation_min_step, "must be > 0");
  if (!(std::isfinite(max_slope_deg) && max_slope_deg > 0.0 && max_slope_deg < 90.0))
    return FieldError("max_slope_deg", max_slope_deg, "must be in (0, 90)");
  if (!(std::isfinite(max_slope_noise_deg) && max_slope_noise_deg >= 0.0 &&
        max_slope_noise_deg < max_slope_deg))
    return FieldError("max_slope_noise_deg", max_slope_noise_deg, "must be in [0, max_slope_deg)");
  if (normal_window != 3 && normal_window != 5 && normal_window != 7)
    return FieldError("normal_window", normal_window, "must be 3, 5 or 7 (a Sobel aperture)");
  if (!IsPositive(dense_cell_size))
    return FieldError("dense_cell_size", dense_cell_size, "must be > 0");
  return "";
}

}  // namespace lander::perception
