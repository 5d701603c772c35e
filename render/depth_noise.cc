#include "render/depth_noise.h"

#include <cmath>
#include <opencv2/core.hpp>

#include "core/validation.h"

namespace lander::render {

std::string DepthNoiseOptions::Validate() const {
  if (!IsNonNegative(sigma_base)) return FieldError("sigma_base", sigma_base, "must be >= 0");
  if (!IsNonNegative(sigma_quadratic)) {
    return FieldError("sigma_quadratic", sigma_quadratic, "must be >= 0");
  }
  if (!IsNonNegative(z_offset)) return FieldError("z_offset", z_offset, "must be >= 0");
  return "";
}

void AddAxialNoise(const DepthNoiseOptions& options, RandomStream& stream, cv::Mat* depth) {
  // one unit normal per pixel, drawn for the whole image at once by opencv's generator seeded
  // from the stream: a per-pixel std::normal_distribution costs 6 ms per 640x480 frame
  cv::RNG rng(stream.Bits());
  cv::Mat unit(depth->size(), CV_32F);
  rng.fill(unit, cv::RNG::NORMAL, 0.0, 1.0);
  for (int row = 0; row < depth->rows; ++row) {
    float* z = depth->ptr<float>(row);
    const float* n = unit.ptr<float>(row);
    for (int col = 0; col < depth->cols; ++col) {
      if (std::isnan(z[col])) continue;
      z[col] = static_cast<float>(z[col] + options.Sigma(z[col]) * n[col]);
    }
  }
}

}  // namespace lander::render
