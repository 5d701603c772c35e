// analytic scenes and their exact images: planes, boxes, spheres and flat-topped columns with
// known colours, ray-cast through the pinhole model (no simulator). what the perception and
// mapping tests look at.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <vector>

#include "autonomy/msgs/stereo_frame.h"

namespace lander::test_support {

struct Plane {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  cv::Vec3b bgr_west{0, 0, 255};  // colour where x < point.x (red)
  cv::Vec3b bgr_east{0, 255, 0};  // colour where x >= point.x (green)
};

struct Box {  // solid, axis-aligned in W
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Ones();
  cv::Vec3b bgr{255, 0, 0};  // blue
};

struct Sphere {  // solid
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 1.0;         // m
  cv::Vec3b bgr{0, 200, 255};  // orange
};

// flat-topped square columns ("rubble"): heights(row j, col i) over the cell at
// origin + (i, j) * cell; outside the grid the columns are absent
struct Columns {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  double cell = 0.25;
  cv::Mat heights;  // CV_64F
  cv::Vec3b bgr{128, 128, 128};
};

struct Scene {
  std::vector<Plane> planes;
  std::vector<Box> boxes;
  std::optional<Columns> columns;
  std::vector<Sphere> spheres = {};  // initialised, so {planes, boxes, columns} may leave it out

  // the first hit along o + t d (d of any length) with t > 0: t, and the colour there when bgr is
  // given; +inf when none
  double Cast(const Eigen::Vector3d& o, const Eigen::Vector3d& d, cv::Vec3b* bgr = nullptr) const;
  // m, from p to the nearest surface of the planes, boxes and spheres, inside a solid or not
  double Distance(const Eigen::Vector3d& p_W) const;
};

// the ground z = 0 alone (red west of x = 0, green east of it)
inline Scene Ground() { return Scene{{Plane{}}, {}, {}, {}}; }

// planar depth (m, CV_32F) of the nearest surface along each pixel's ray; NaN where none
cv::Mat RenderDepth(const Scene& scene, const msgs::CameraIntrinsics& k,
                    const Eigen::Isometry3d& T_W_C);

struct Image {
  cv::Mat depth;  // CV_32F planar depth, NaN where the ray hits nothing
  cv::Mat left;   // CV_8UC3 bgr, black where the ray hits nothing
};

// the planar depth and the colour image at pose T_W_C
Image Render(const Scene& scene, const msgs::CameraIntrinsics& k, const Eigen::Isometry3d& T_W_C);

// a plane through point whose normal is tilted slope_deg from +z towards +x
Plane TiltedPlane(double slope_deg, const Eigen::Vector3d& point = Eigen::Vector3d::Zero());

// columns of uniformly random height in [0, max_height], seeded
Columns RandomColumns(const Eigen::Vector2d& origin, int nx, int ny, double cell, double max_height,
                      uint32_t seed);

}  // namespace lander::test_support
