#pragma once

#include <opencv2/core/mat.hpp>

namespace lander::perception {

// the affine map a * x + b of a min-max normalisation (paper section III-B, "Dense Landing Sites
// Detection"). a map with no spread carries no preference: it normalises to 1 everywhere, so it
// neither vetoes nor favours any pixel.
struct Normalisation {
  float a = 0.0f;
  float b = 1.0f;
  // (x - lo) / (hi - lo); with flip, (hi - x) / (hi - lo)
  static Normalisation MinMax(float lo, float hi, bool flip = false);
};

struct DecisionInputs {
  const cv::Mat* j_de;  // eq. 1, raw
  const cv::Mat* j_fl;  // eq. 3, px
  const cv::Mat* j_n;  // eq. 5, already in [0, 1], not normalised (the paper normalises the others)
  const cv::Mat* j_ec;  // distance, m
  Normalisation de, fl, ec;
  float c1, c2, c3, c4;  // eq. 7 weights
};

// J = c1 J_DE + c2 J_FL + c3 J_N + c4 J_EC (eq. 7) over the normalised maps; NaN where invalid
// (where J_DE is NaN)
void ComputeDecisionMap(const DecisionInputs& in, cv::Mat& decision);

}  // namespace lander::perception
