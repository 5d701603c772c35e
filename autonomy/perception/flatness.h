#pragma once

#include <opencv2/core/mat.hpp>

#include "autonomy/perception/depth_accuracy.h"

namespace lander::perception {

struct FlatnessOptions {
  double canny_low_step = 0.05;          // m, depth step that continues an edge
  double canny_high_step = 0.10;         // m, depth step that starts an edge
  double quantisation_min_step = 0.001;  // m per grey level, finest allowed
  // when set, pixels with cos(theta) below min_cos_tilt (or no normal) count as edges too
  const cv::Mat* cos_tilt = nullptr;
  float min_cos_tilt = -2.0f;
  // when set (CV_8U), its non-zero pixels are edges too (noisy depth: RoughEdges)
  const cv::Mat* extra_edges = nullptr;
  // px * m: when > 0, J_FL is capped at full_clearance / D px at each pixel, i.e. at a fixed
  // clearance in metres, before it is normalised. 0: eq. 3 uncapped
  double full_clearance = 0.0;
};

struct FlatnessStats {
  double step = 0.0;      // m per grey level used for this frame
  double low_grey = 0.0;  // Canny thresholds actually used, in Sobel units of grey levels
  double high_grey = 0.0;
  float min = 0.0f;  // px, range of J_FL over valid pixels
  float max = 0.0f;
};

// J_FL (paper eq. 2-3): J_FL(p) = di(Canny(D), p), the Euclidean distance (px) from p to the
// nearest edge pixel.
//
// Canny needs 8 bit, so the depth is quantised deliberately: grey = (D - min D) / step with
//   step = max(depth span / 255, quantisation_min_step)
// i.e. the whole valid span uses the 8-bit range without wrapping or clipping, and the edge
// thresholds stay in metres: a depth step s gives a 3x3 Sobel response of 4 s / step grey levels,
// so the thresholds are 4 * canny_*_step / step. A smooth slope becomes a one-level staircase whose
// Sobel response is at most 4 sqrt(2) ~ 5.7 levels, so both thresholds are kept >= 6 levels: on a
// frame whose span is so large that step > canny_low_step / 1.5, edges need proportionally larger
// steps (the quantisation degrades gracefully instead of inventing edges on slopes).
//
// Invalid pixels (NaN, out of range) count as edges: unknown ground may hold an obstacle, so a
// site keeps its footprint clear of holes too. With options.cos_tilt, pixels steeper than the
// slope limit count as edges as well: the near side of an obstacle seen obliquely is a steep ramp
// in depth, not a step, and Canny may find no edge at its foot. Distances are capped at the image
// diagonal (a frame without any edge would otherwise get OpenCV's "infinity"). With
// options.full_clearance, a pixel farther from every edge than that clearance scores as one just
// that far: eq. 3's distance is normalised per frame, so without a cap a frame that sees open
// street pushes every slab of a pile below the threshold, however clear of edges its centre is.
FlatnessStats ComputeFlatness(const cv::Mat& depth, const cv::Mat& valid, const DepthStats& range,
                              const FlatnessOptions& options, cv::Mat& quantised, cv::Mat& edges,
                              cv::Mat& free_space, cv::Mat& j_fl);

}  // namespace lander::perception
