#include "autonomy/perception/decision_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/core/hal/intrin.hpp>

namespace lander::perception {

Normalisation Normalisation::MinMax(float lo, float hi, bool flip) {
  // spreads under 1e-6 of the magnitude are float noise of a constant map
  const float span = hi - lo;
  if (!(span > 1e-6f * std::max(1.0f, std::abs(hi)))) return {0.0f, 1.0f};
  return flip ? Normalisation{-1.0f / span, hi / span} : Normalisation{1.0f / span, -lo / span};
}

void ComputeDecisionMap(const DecisionInputs& in, cv::Mat& decision) {
  const int rows = in.j_de->rows, cols = in.j_de->cols;
  decision.create(rows, cols, CV_32F);
  // fold the normalisations into one affine combination per pixel
  const float k_de = in.c1 * in.de.a, k_fl = in.c2 * in.fl.a, k_ec = in.c4 * in.ec.a;
  const float bias = in.c1 * in.de.b + in.c2 * in.fl.b + in.c4 * in.ec.b;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // J_DE is NaN exactly where the depth is invalid, so it carries the mask
  const bool use_de = k_de != 0.0f, use_ec = k_ec != 0.0f;
  for (int v = 0; v < rows; ++v) {
    const float* de = in.j_de->ptr<float>(v);
    const float* fl = in.j_fl->ptr<float>(v);
    const float* n = in.j_n->ptr<float>(v);
    const float* ec = in.j_ec->ptr<float>(v);
    float* j = decision.ptr<float>(v);
    int u = 0;
#if CV_SIMD
    const cv::v_float32 vb = cv::vx_setall_f32(bias), vde = cv::vx_setall_f32(use_de ? k_de : 0.0f),
                        vfl = cv::vx_setall_f32(k_fl), vn = cv::vx_setall_f32(in.c3),
                        vec = cv::vx_setall_f32(use_ec ? k_ec : 0.0f),
                        vnan = cv::vx_setall_f32(nan), vzero = cv::vx_setzero_f32();
    for (; u + cv::v_float32::nlanes <= cols; u += cv::v_float32::nlanes) {
      const cv::v_float32 d = cv::vx_load(de + u), e = cv::vx_load(ec + u);
      // a zero factor (constant map) must not turn a NaN input into a number or vice versa
      const cv::v_float32 de_term = use_de ? d * vde : vzero;
      const cv::v_float32 ec_term = use_ec ? e * vec : vzero;
      const cv::v_float32 sum =
          cv::v_muladd(cv::vx_load(fl + u), vfl, cv::v_muladd(cv::vx_load(n + u), vn, vb)) +
          de_term + ec_term;
      cv::v_store(j + u, cv::v_select(d == d, sum, vnan));
    }
#endif
    for (; u < cols; ++u) {
      const float de_term = use_de ? k_de * de[u] : 0.0f;
      const float ec_term = use_ec ? k_ec * ec[u] : 0.0f;
      const float sum = bias + de_term + k_fl * fl[u] + in.c3 * n[u] + ec_term;
      j[u] = de[u] == de[u] ? sum : nan;
    }
  }
}

}  // namespace lander::perception
