#include "autonomy/perception/depth_accuracy.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/core/hal/intrin.hpp>

namespace lander::perception {

DepthStats ComputeDepthAccuracy(const cv::Mat& depth, double min_depth, double max_depth,
                                cv::Mat& depth_out, cv::Mat& valid, cv::Mat& j_de) {
  const int rows = depth.rows, cols = depth.cols;
  depth_out.create(rows, cols, CV_32F);
  valid.create(rows, cols, CV_8U);
  j_de.create(rows, cols, CV_32F);
  const float lo = static_cast<float>(min_depth), hi = static_cast<float>(max_depth);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  float dmin = std::numeric_limits<float>::infinity(), dmax = -dmin;
  int count = 0;
  for (int v = 0; v < rows; ++v) {
    const float* in = depth.ptr<float>(v);
    float* out = depth_out.ptr<float>(v);
    uint8_t* ok = valid.ptr<uint8_t>(v);
    int u = 0;
#if CV_SIMD
    // four float vectors make one byte vector of the mask
    constexpr int kLanes = cv::v_float32::nlanes;
    const cv::v_float32 vlo = cv::vx_setall_f32(lo), vhi = cv::vx_setall_f32(hi),
                        vnan = cv::vx_setall_f32(nan);
    cv::v_float32 vmin = cv::vx_setall_f32(dmin), vmax = cv::vx_setall_f32(dmax);
    cv::v_int32 vcount = cv::vx_setzero_s32();
    for (; u + 4 * kLanes <= cols; u += 4 * kLanes) {
      cv::v_uint32 masks[4];
      for (int i = 0; i < 4; ++i) {
        const cv::v_float32 z = cv::vx_load(in + u + i * kLanes);
        const cv::v_float32 good = (z >= vlo) & (z <= vhi);  // false for NaN
        cv::v_store(out + u + i * kLanes, cv::v_select(good, z, vnan));
        vmin = cv::v_min(vmin, cv::v_select(good, z, vmin));
        vmax = cv::v_max(vmax, cv::v_select(good, z, vmax));
        vcount -= cv::v_reinterpret_as_s32(good);  // a true lane is -1
        masks[i] = cv::v_reinterpret_as_u32(good);
      }
      cv::v_store(ok + u, cv::v_pack_b(masks[0], masks[1], masks[2], masks[3]));
    }
    dmin = std::min(dmin, cv::v_reduce_min(vmin));
    dmax = std::max(dmax, cv::v_reduce_max(vmax));
    count += cv::v_reduce_sum(vcount);
#endif
    for (; u < cols; ++u) {
      const float z = in[u];
      const bool good = z >= lo && z <= hi;  // false for NaN and +-inf
      out[u] = good ? z : nan;
      ok[u] = good ? 255 : 0;
      dmin = good ? std::min(dmin, z) : dmin;
      dmax = good ? std::max(dmax, z) : dmax;
      count += good;
    }
  }
  DepthStats stats;
  stats.valid = count;
  if (count == 0) return stats;
  stats.min = dmin;
  stats.max = dmax;
  // eq. 1 as written: the square reflects the quadratic growth of axial noise with depth
  const float min2 = dmin * dmin, inv_max2 = 1.0f / (dmax * dmax);
  for (int v = 0; v < rows; ++v) {
    const float* z = depth_out.ptr<float>(v);
    float* j = j_de.ptr<float>(v);
    for (int u = 0; u < cols; ++u) j[u] = 1.0f - (z[u] * z[u] - min2) * inv_max2;  // NaN stays
  }
  return stats;
}

}  // namespace lander::perception
