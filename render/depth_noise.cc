#include "render/depth_noise.h"

#include <cmath>

#include "autonomy/core/validation.h"

namespace lander::render {

std::string DepthNoiseOptions::Validate() const {
  if (!IsNonNegative(sigma_base)) return FieldError("sigma_base", sigma_base, "must be >= 0");
  if (!IsNonNegative(sigma_quadratic)) {
    return FieldError("sigma_quadratic", sigma_quadratic, "must be >= 0");
  }
  if (!IsNonNegative(z_offset)) return FieldError("z_offset", z_offset, "must be >= 0");
  return "";
}

void AddAxialNoise(const DepthNoiseOptions& options, sim::RandomStream& stream, cv::Mat* depth) {
  for (int row = 0; row < depth->rows; ++row) {
    float* z = depth->ptr<float>(row);
    for (int col = 0; col < depth->cols; ++col) {
      if (std::isnan(z[col])) continue;
      z[col] = static_cast<float>(z[col] + options.Sigma(z[col]) * stream.Gaussian());
    }
  }
}

}  // namespace lander::render
