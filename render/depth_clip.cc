#include "render/depth_clip.h"

#include <limits>

namespace lander::render {

void ClipDepth(double d_min, double d_max, cv::Mat* depth) {
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  const float lo = static_cast<float>(d_min), hi = static_cast<float>(d_max);
  for (int row = 0; row < depth->rows; ++row) {
    float* z = depth->ptr<float>(row);
    for (int col = 0; col < depth->cols; ++col) {
      // written so that NaN stays NaN
      if (!(z[col] >= lo && z[col] <= hi)) z[col] = kNaN;
    }
  }
}

}  // namespace lander::render
