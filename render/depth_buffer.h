#pragma once

#include <mujoco/mujoco.h>

#include <opencv2/core/mat.hpp>

namespace lander::render {

// the clip planes of mujoco's perspective projection, in metres
struct DepthPlanes {
  double near = 0.0;
  double far = 0.0;
};

// vis.map.znear / zfar scale with the model's extent (mujoco 2.2)
DepthPlanes ModelDepthPlanes(const mjModel* model);

// one least-significant bit of the depth buffer: mujoco 2.2 renders off-screen into a 24-bit
// fixed-point depth attachment
inline constexpr double kDepthBufferStep = 1.0 / 16777215.0;

// planar depth (m) of a window depth value d in [0, 1]: OpenGL stores
// d = (1/near - 1/z) / (1/near - 1/far), so z = near / (1 - d (1 - near/far))
inline double PlanarDepth(double d, DepthPlanes planes) {
  return planes.near / (1.0 - d * (1.0 - planes.near / planes.far));
}

// how far apart (m) two depths around z are when their buffer values differ by `step`:
// dz/dd = z^2 (1/near - 1/far), the buffer's depth resolution at z
inline double DepthResolution(double z, DepthPlanes planes, double step = kDepthBufferStep) {
  return z * z * (1.0 / planes.near - 1.0 / planes.far) * step;
}

// the float depth buffer mujoco reads back (rows bottom-up) as planar metres, rows top-down,
// in a newly allocated CV_32F image; pixels where nothing was drawn (d == 1) become NaN
cv::Mat LinearizeDepth(const float* buffer, int width, int height, DepthPlanes planes);

}  // namespace lander::render
