// a stereo camera's depth noise on an exact depth image
#pragma once

#include <cstdint>
#include <opencv2/core/mat.hpp>

namespace lander::test_support {

// each valid pixel's disparity f B / z gets independent gaussian noise of sigma_d px and the
// depth is recomputed from it, so sigma_z ~ z^2 sigma_d / (f B) to first order (focal px,
// baseline m); seeded, NaN stays NaN. in place
void AddStereoNoise(cv::Mat& depth, double focal_px, double baseline, double sigma_d,
                    uint32_t seed);

}  // namespace lander::test_support
