#include "tests/support/stereo_noise.h"

#include <cmath>
#include <random>

namespace lander::test_support {

void AddStereoNoise(cv::Mat& depth, double focal_px, double baseline, double sigma_d,
                    uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma_d);
  const double fb = focal_px * baseline;
  for (int v = 0; v < depth.rows; ++v) {
    float* z = depth.ptr<float>(v);
    for (int u = 0; u < depth.cols; ++u) {
      if (std::isnan(z[u])) continue;
      z[u] = static_cast<float>(fb / (fb / z[u] + noise(rng)));
    }
  }
}

}  // namespace lander::test_support
