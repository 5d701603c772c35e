#pragma once

#include <opencv2/core/mat.hpp>

namespace lander::perception {

// range of the valid depth of one frame
struct DepthStats {
  int valid = 0;     // pixels with depth in [min_depth, max_depth]
  float min = 0.0f;  // m, smallest valid depth
  float max = 0.0f;  // m, largest valid depth
};

// masks the input to the valid range and evaluates J_DE (paper eq. 1):
//   J_DE(p) = 1 - (D(p)^2 - min D^2) / max D^2
// depth: input CV_32F; writes depth_out (CV_32F, NaN outside [min_depth, max_depth]),
// valid (CV_8U, 255 where valid) and j_de (CV_32F, NaN where invalid). J_DE lies in
// [min^2/max^2, 1]; the decision map min-max normalises it.
DepthStats ComputeDepthAccuracy(const cv::Mat& depth, double min_depth, double max_depth,
                                cv::Mat& depth_out, cv::Mat& valid, cv::Mat& j_de);

}  // namespace lander::perception
