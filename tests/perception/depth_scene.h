#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <vector>

#include "autonomy/msgs/stereo_frame.h"

namespace lander::perception::testing {

// analytic scenes for the detector tests: depth maps by exact ray intersection through the
// pinhole model, no simulator
struct Plane {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

struct Box {  // axis-aligned in W
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Ones();
};

// flat-topped square columns ("rubble"): heights(row j, col i) over the cell at
// origin + (i, j) * cell; outside the grid the columns are absent
struct Columns {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  double cell = 0.25;
  cv::Mat heights;  // CV_64F
};

struct Scene {
  std::vector<Plane> planes;
  std::vector<Box> boxes;
  std::optional<Columns> columns;
};

// T_W_C of a camera at p_W looking straight down (180 deg about x), then rolled by roll_deg about
// the world x axis (the vehicle banking)
Eigen::Isometry3d LookingDown(const Eigen::Vector3d& p_W, double roll_deg = 0.0);

// a plane through point whose normal is tilted slope_deg from +z towards +x
Plane TiltedPlane(double slope_deg, const Eigen::Vector3d& point = Eigen::Vector3d::Zero());

// planar depth (m, CV_32F) of the nearest surface along each pixel's ray; NaN where none
cv::Mat RenderDepth(const Scene& scene, const msgs::CameraIntrinsics& k,
                    const Eigen::Isometry3d& T_W_C);

// columns of uniformly random height in [0, max_height], seeded
Columns RandomColumns(const Eigen::Vector2d& origin, int nx, int ny, double cell, double max_height,
                      uint32_t seed);

// a stereo camera's depth noise: each valid pixel's disparity f B / z gets independent gaussian
// noise of sigma_d px and the depth is recomputed from it, so sigma_z ~ z^2 sigma_d / (f B) to
// first order (focal px, baseline m); seeded, NaN stays NaN. in place
void AddStereoNoise(cv::Mat& depth, double focal_px, double baseline, double sigma_d,
                    uint32_t seed);

// the world point of pixel (u, v) with planar depth d
Eigen::Vector3d PixelToWorld(const msgs::CameraIntrinsics& k, const Eigen::Isometry3d& T_W_C,
                             double u, double v, double d);

}  // namespace lander::perception::testing
