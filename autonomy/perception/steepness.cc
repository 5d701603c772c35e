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

namespace {

// eq. 4: cos(theta) = n.z of the unit normal n = dv x du, per pixel
void CosTiltFromGradients(const cv::Mat& du, const cv::Mat& dv, cv::Mat& cos_tilt) {
  const int rows = du.rows, cols = du.cols;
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
}

}  // namespace

void ComputeSteepness(const cv::Mat& points, int window, double theta_th_rad, cv::Mat& du,
                      cv::Mat& dv, cv::Mat& cos_tilt, cv::Mat& j_n) {
  // NaN spreads through the aperture: no normal is made up next to a hole
  cv::Sobel(points, du, CV_32F, 1, 0, window, 1.0, 0.0, cv::BORDER_REPLICATE);
  cv::Sobel(points, dv, CV_32F, 0, 1, window, 1.0, 0.0, cv::BORDER_REPLICATE);
  CosTiltFromGradients(du, dv, cos_tilt);
  SteepnessScore(cos_tilt, theta_th_rad, j_n);
}

void ComputeSteepnessAtScale(const cv::Mat& points, int half_lag, double theta_th_rad, cv::Mat& du,
                             cv::Mat& dv, cv::Mat& cos_tilt, cv::Mat& j_n) {
  const int rows = points.rows, cols = points.cols, h = std::max(1, half_lag);
  du.create(rows, cols, CV_32FC3);
  dv.create(rows, cols, CV_32FC3);
  // the pair of samples 2h apart for pixel i of n: (i - h, i + h), shifted inwards near the border
  // so that both keep whole boxes (of half side h - 1) inside the image: a clipped box, or a
  // shorter lag, would make the border's normals noisier than the rest. the normal there is the
  // one of the nearest full window (the same plane, up to 2h px away)
  const auto first = [h](int i, int n) {
    const int lo = h - 1, hi = n - h - 2 * h;  // first sample in [lo, hi]: both boxes whole
    return hi >= lo ? std::clamp(i - h, lo, hi) : std::max(i - h, 0);
  };
  for (int v = 0; v < rows; ++v) {
    const int v0 = first(v, rows);
    const float* p = points.ptr<float>(v);
    const float* up = points.ptr<float>(v0);
    const float* down = points.ptr<float>(std::min(v0 + 2 * h, rows - 1));
    float* a = du.ptr<float>(v);
    float* b = dv.ptr<float>(v);
    // dv: the rows h above and below
    for (int i = 0; i < 3 * cols; ++i) b[i] = down[i] - up[i];
    // du: the columns h left and right; in the interior (first(u) = u - h) a plain stencil
    const int inner_begin = std::min(2 * h - 1, cols),
              inner_end = std::max(inner_begin, cols - 2 * h + 1);
    const auto border = [&](int u) {
      const int u0 = first(u, cols);
      const float* left = p + 3 * u0;
      const float* right = p + 3 * std::min(u0 + 2 * h, cols - 1);
      for (int c = 0; c < 3; ++c) a[3 * u + c] = right[c] - left[c];
    };
    for (int u = 0; u < inner_begin; ++u) border(u);
    for (int i = 3 * inner_begin; i < 3 * inner_end; ++i) a[i] = p[i + 3 * h] - p[i - 3 * h];
    for (int u = inner_end; u < cols; ++u) border(u);
  }
  CosTiltFromGradients(du, dv, cos_tilt);
  SteepnessScore(cos_tilt, theta_th_rad, j_n);
}

Eigen::Vector3f NormalAt(const cv::Mat& du, const cv::Mat& dv, int u, int v) {
  const cv::Vec3f pu = du.at<cv::Vec3f>(v, u), pv = dv.at<cv::Vec3f>(v, u);
  const Eigen::Vector3f n =
      Eigen::Vector3f(pv[0], pv[1], pv[2]).cross(Eigen::Vector3f(pu[0], pu[1], pu[2]));
  return n / n.norm();
}

}  // namespace lander::perception
