#include "render/depth_buffer.h"

#include <limits>

namespace lander::render {

DepthPlanes ModelDepthPlanes(const mjModel* model) {
  return {model->vis.map.znear * model->stat.extent, model->vis.map.zfar * model->stat.extent};
}

cv::Mat LinearizeDepth(const float* buffer, int width, int height, DepthPlanes planes) {
  cv::Mat depth(height, width, CV_32F);
  const double shrink = 1.0 - planes.near / planes.far;
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  for (int row = 0; row < height; ++row) {
    const float* in = buffer + static_cast<size_t>(height - 1 - row) * width;
    float* out = depth.ptr<float>(row);
    // double arithmetic: near 1 the float subtraction would lose the buffer's last bits
    for (int col = 0; col < width; ++col) {
      const double d = in[col];
      out[col] = d >= 1.0 ? kNaN : static_cast<float>(planes.near / (1.0 - d * shrink));
    }
  }
  return depth;
}

}  // namespace lander::render
