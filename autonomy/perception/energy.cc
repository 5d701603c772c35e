#include "autonomy/perception/energy.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/core/hal/intrin.hpp>

namespace lander::perception {

EnergyStats ComputeEnergy(const cv::Mat& points, const Eigen::Vector3d& offset,
                          const cv::Mat& valid, cv::Mat& j_ec) {
  j_ec.create(points.rows, points.cols, CV_32F);
  const float ox = static_cast<float>(offset.x()), oy = static_cast<float>(offset.y()),
              oz = static_cast<float>(offset.z());
  const float inf = std::numeric_limits<float>::infinity();
  float lo = inf, hi = -inf;
  for (int v = 0; v < points.rows; ++v) {
    const float* p = points.ptr<float>(v);
    const uint8_t* ok = valid.ptr<uint8_t>(v);
    float* e = j_ec.ptr<float>(v);
    int u = 0;
#if CV_SIMD
    // invalid pixels have NaN points, so d == d is the validity mask here
    cv::v_float32 vlo = cv::vx_setall_f32(inf), vhi = cv::vx_setall_f32(-inf);
    const cv::v_float32 vox = cv::vx_setall_f32(ox), voy = cv::vx_setall_f32(oy),
                        voz = cv::vx_setall_f32(oz);
    for (; u + cv::v_float32::nlanes <= points.cols; u += cv::v_float32::nlanes) {
      cv::v_float32 x, y, z;
      cv::v_load_deinterleave(p + 3 * u, x, y, z);
      x = x + vox;
      y = y + voy;
      z = z + voz;
      const cv::v_float32 d = cv::v_sqrt(x * x + y * y + z * z);
      cv::v_store(e + u, d);
      const cv::v_float32 finite = d == d;
      vlo = cv::v_min(vlo, cv::v_select(finite, d, cv::vx_setall_f32(inf)));
      vhi = cv::v_max(vhi, cv::v_select(finite, d, cv::vx_setall_f32(-inf)));
    }
    lo = std::min(lo, cv::v_reduce_min(vlo));
    hi = std::max(hi, cv::v_reduce_max(vhi));
#endif
    for (; u < points.cols; ++u) {
      const float x = p[3 * u] + ox, y = p[3 * u + 1] + oy, z = p[3 * u + 2] + oz;
      const float d = std::sqrt(x * x + y * y + z * z);
      e[u] = d;
      lo = ok[u] ? std::min(lo, d) : lo;
      hi = ok[u] ? std::max(hi, d) : hi;
    }
  }
  return {lo, hi};
}

}  // namespace lander::perception
