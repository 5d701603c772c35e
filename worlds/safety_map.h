#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "worlds/map_frame.h"

namespace lander::worlds {

// when a spot is safe to land on: a plane fitted to the surface within the vehicle's footprint
// has a gentle slope, the surface stays close to it, and nothing stands above it
struct SafetyOptions {
  double footprint_radius = 0.5;  // m, the vehicle's footprint (rotor tips) around the spot
  double max_slope_deg = 15.0;    // deg, of the fitted plane (the paper's theta_th)
  double max_roughness = 0.05;    // m, largest |residual| of the surface from the plane
  double max_protrusion = 0.05;   // m, largest height of anything above the plane

  std::string Validate() const;  // "" or the first offending field
};

// per-cell results, all on the height map's frame
struct SafetyMaps {
  cv::Mat slope;      // CV_32F deg, of the fitted plane; NaN where the footprint leaves the surface
  cv::Mat roughness;  // CV_32F m, largest |residual|; NaN likewise
  cv::Mat protrusion;  // CV_32F m, largest residual above the plane; NaN likewise
  cv::Mat safe;        // CV_8U, 255 safe, 0 not
};

// least-squares planes z = a + b x + c y over the disc around every cell. offsets from the cell's
// centre make the normal equations diagonal (sums of x and y and x y vanish over a disc), so the
// plane needs only the sums of z, x z and y z: row prefix sums give them in one lookup per disc
// row. one pass over the disc's cells then gives the residuals
SafetyMaps ComputeSafety(const cv::Mat& height, const MapFrame& frame,
                         const SafetyOptions& options);

}  // namespace lander::worlds
