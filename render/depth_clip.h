#pragma once

#include <opencv2/core/mat.hpp>

namespace lander::render {

// marks depths outside the sensor's valid range [d_min, d_max] (m) as NaN, in place (CV_32F)
void ClipDepth(double d_min, double d_max, cv::Mat* depth);

}  // namespace lander::render
