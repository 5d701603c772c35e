#include "autonomy/perception/steepness.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace lander::perception {

void BackProjectToWorld(const cv::Mat& depth, const msgs::CameraIntrinsics& k,
                        const Eigen::Matrix3d& R_W_C, cv::Mat& points) {
  const int rows = depth.rows, cols = depth.cols;
  points.create(rows, cols, CV_32FC3);
  // P = D * (x c0 + y c1 + c2) with the columns c of R_W_C: 3 FMAs a coordinate per pixel
  const Eigen::Matrix3f R = R_W_C.cast<float>();
  std::vector<float> ray_x(static_cast<size_t>(cols));
  for (int u = 0; u < cols; ++u) ray_x[u] = static_cast<float>((u - k.cx) / k.fx);
  for (int v = 0; v < rows; ++v) {
    const float y = static_cast<float>((v - k.cy) / k.fy);
    const float bx = y * R(0, 1) + R(0, 2), by = y * R(1, 1) + R(1, 2), bz = y * R(2, 1) + R(2, 2);
    const float* d = depth.ptr<float>(v);
    float* p = points.ptr<float>(v);
    int u = 0;
#if CV_SIMD
    // OpenCV's universal intrinsics: the interleaved xyz stores are what the compiler won't
    // vectorise
    const cv::v_float32 r00 = cv::vx_setall_f32(R(0, 0)), r10 = cv::vx_setall_f32(R(1, 0)),
                        r20 = cv::vx_setall_f32(R(2, 0)), vbx = cv::vx_setall_f32(bx),
                        vby = cv::vx_setall_f32(by), vbz = cv::vx_setall_f32(bz);
    for (; u + cv::v_float32::nlanes <= cols; u += cv::v_float32::nlanes) {
      const cv::v_float32 x = cv::vx_load(ray_x.data() + u), z = cv::vx_load(d + u);
      cv::v_store_interleave(p + 3 * u, z * cv::v_muladd(x, r00, vbx),
                             z * cv::v_muladd(x, r10, vby), z * cv::v_muladd(x, r20, vbz));
    }
#endif
    for (; u < cols; ++u) {
      const float x = ray_x[u], z = d[u];
      p[3 * u + 0] = z * (x * R(0, 0) + bx);
      p[3 * u + 1] = z * (x * R(1, 0) + by);
      p[3 * u + 2] = z * (x * R(2, 0) + bz);
    }
  }
}

namespace {

// Abramowitz & Stegun 4.4.45 on [0, 1], reflected for c < 0: acos(c) = pi - acos(-c)
constexpr float kA0 = 1.5707288f, kA1 = -0.2121144f, kA2 = 0.0742610f, kA3 = -0.0187293f;

}  // namespace

float FastAcos(float c) {
  const float x = std::min(std::abs(c), 1.0f);
  const float r = std::sqrt(1.0f - x) * (kA0 + x * (kA1 + x * (kA2 + x * kA3)));
  return c < 0.0f ? static_cast<float>(M_PI) - r : r;
}

void SteepnessScore(const cv::Mat& cos_tilt, double theta_th_rad, cv::Mat& j_n) {
  const int rows = cos_tilt.rows, cols = cos_tilt.cols;
  j_n.create(rows, cols, CV_32F);
  const float k = static_cast<float>(-1.0 / (2.0 * theta_th_rad * theta_th_rad));
  for (int v = 0; v < rows; ++v) {
    const float* c = cos_tilt.ptr<float>(v);
    float* out = j_n.ptr<float>(v);
    int u = 0;
#if CV_SIMD
    const cv::v_float32 one = cv::vx_setall_f32(1.0f),
                        pi = cv::vx_setall_f32(static_cast<float>(M_PI)),
                        a0 = cv::vx_setall_f32(kA0), a1 = cv::vx_setall_f32(kA1),
                        a2 = cv::vx_setall_f32(kA2), a3 = cv::vx_setall_f32(kA3),
                        vk = cv::vx_setall_f32(k), zero = cv::vx_setzero_f32();
    for (; u + cv::v_float32::nlanes <= cols; u += cv::v_float32::nlanes) {
      const cv::v_float32 cv_ = cv::vx_load(c + u);
      const cv::v_float32 x = cv::v_min(cv::v_abs(cv_), one);  // NaN stays NaN
      cv::v_float32 r =
          cv::v_sqrt(one - x) * cv::v_muladd(x, cv::v_muladd(x, cv::v_muladd(x, a3, a2), a1), a0);
      r = cv::v_select(cv_ < zero, pi - r, r);
      cv::v_store(out + u, r * r * vk);  // -theta^2 / (2 theta_th^2)
    }
#endif
    for (; u < cols; ++u) {
      const float theta = FastAcos(c[u]);
      out[u] = theta * theta * k;
    }
  }
  cv::exp(j_n, j_n);
  cv::patchNaNs(j_n, 0.0);  // no normal: no steepness score
}

void ComputeSteepness(const cv::Mat& points, int window, double theta_th_rad, cv::Mat& du,
                      cv::Mat& dv, cv::Mat& cos_tilt, cv::Mat& j_n) {
  // NaN spreads through the aperture: no normal is made up next to a hole
  cv::Sobel(points, du, CV_32F, 1, 0, window, 1.0, 0.0, cv::BORDER_REPLICATE);
  cv::Sobel(points, dv, CV_32F, 0, 1, window, 1.0, 0.0, cv::BORDER_REPLICATE);

  const int rows = points.rows, cols = points.cols;
  cos_tilt.create(rows, cols, CV_32F);
  for (int v = 0; v < rows; ++v) {
    const float* a = du.ptr<float>(v);
    const float* b = dv.ptr<float>(v);
    float* c = cos_tilt.ptr<float>(v);
    int u = 0;
#if CV_SIMD
    for (; u + cv::v_float32::nlanes <= cols; u += cv::v_float32::nlanes) {
      cv::v_float32 ux, uy, uz, vx, vy, vz;
      cv::v_load_deinterleave(a + 3 * u, ux, uy, uz);
      cv::v_load_deinterleave(b + 3 * u, vx, vy, vz);
      const cv::v_float32 nx = vy * uz - vz * uy, ny = vz * ux - vx * uz, nz = vx * uy - vy * ux;
      cv::v_store(c + u, nz / cv::v_sqrt(nx * nx + ny * ny + nz * nz));
    }
#endif
    for (; u < cols; ++u) {
      const float* pu = a + 3 * u;
      const float* pv = b + 3 * u;
      // n = dv x du
      const float nx = pv[1] * pu[2] - pv[2] * pu[1];
      const float ny = pv[2] * pu[0] - pv[0] * pu[2];
      const float nz = pv[0] * pu[1] - pv[1] * pu[0];
      c[u] = nz / std::sqrt(nx * nx + ny * ny + nz * nz);  // eq. 4: n.z of the unit normal
    }
  }
  SteepnessScore(cos_tilt, theta_th_rad, j_n);
}

Eigen::Vector3f NormalAt(const cv::Mat& du, const cv::Mat& dv, int u, int v) {
  const cv::Vec3f pu = du.at<cv::Vec3f>(v, u), pv = dv.at<cv::Vec3f>(v, u);
  const Eigen::Vector3f n =
      Eigen::Vector3f(pv[0], pv[1], pv[2]).cross(Eigen::Vector3f(pu[0], pu[1], pu[2]));
  return n / n.norm();
}

}  // namespace lander::perception
