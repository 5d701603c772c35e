#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "worlds/map_frame.h"

namespace lander::worlds {

// the frame of a map covering the area with square cells (the area rounded outwards)
MapFrame FrameOver(const Eigen::AlignedBox2d& area, double cell);

// the top surface of the world seen from above: one vertical ray per cell centre against every
// static collision geom of the compiled model (mujoco's own ray functions, so the surface is
// the one mujoco collides with). the vehicle and other moving bodies are left out, and so are
// visual-only geoms. CV_32F metres, NaN where a ray meets nothing
cv::Mat RayCastHeightMap(const mjModel* m, const MapFrame& frame);

}  // namespace lander::worlds
