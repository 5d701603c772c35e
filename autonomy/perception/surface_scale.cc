#include "autonomy/perception/surface_scale.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <tuple>
#include <utility>
#include <vector>

namespace lander::perception {
namespace {

// 1.4826 * median |x| is the standard deviation of gaussian x, robust to outliers
constexpr double kMadToSigma = 1.4826;
// a departure from the surface is an edge beyond this many sigmas of its noise (and rough_step)
constexpr double kRoughSigmas = 4.0;

// tan of the 1-sigma slope noise of gradients over boxes of side `box`, from the second
// differences `s` (delta * f / D, i.e. in units of one pixel's width on the surface); see the
// header: sqrt(2) sigma_b / ((b + 1) px) with sigma_b = 1.4826 med |delta| / sqrt(6)
double SlopeNoise(std::vector<float>& s, int box) {
  if (s.empty()) return 0.0;
  const auto mid = s.begin() + static_cast<std::ptrdiff_t>(s.size() / 2);
  std::nth_element(s.begin(), mid, s.end());
  return kMadToSigma * static_cast<double>(*mid) / (std::sqrt(3.0) * (box + 1));
}

// sums of a box of the integral images; the box is inside the image
struct BoxSums {
  const cv::Mat& sum;    // CV_64F, (rows + 1) x (cols + 1)
  const cv::Mat& count;  // CV_32S, same
  int r;                 // half side

  // mean depth of the box centred at (u, v), NaN when fewer than half its pixels are valid
  double Mean(int u, int v) const {
    const int u0 = u - r, u1 = u + r + 1, v0 = v - r, v1 = v + r + 1;
    const double* s0 = sum.ptr<double>(v0);
    const double* s1 = sum.ptr<double>(v1);
    const int* c0 = count.ptr<int>(v0);
    const int* c1 = count.ptr<int>(v1);
    const int n = c1[u1] - c1[u0] - c0[u1] + c0[u0];
    const int side = 2 * r + 1;
    if (2 * n < side * side) return std::numeric_limits<double>::quiet_NaN();
    return (s1[u1] - s1[u0] - s0[u1] + s0[u0]) / n;
  }
};

// for a noise that falls as the box grows: the smallest odd box 2 i + 1, i in [lo, hi], whose
// noise meets the bound, by bisection, with that noise; the largest (i = hi) when none does
template <typename NoiseAt, typename Meets>
std::pair<int, double> SmallestOddBox(int lo, int hi, const NoiseAt& noise_at, const Meets& meets) {
  double hi_noise = noise_at(2 * hi + 1);
  if (!meets(hi_noise)) return {2 * hi + 1, hi_noise};
  while (lo < hi) {
    const int i = (lo + hi) / 2;
    const double n = noise_at(2 * i + 1);
    if (meets(n)) {
      hi = i;
      hi_noise = n;
    } else {
      lo = i + 1;
    }
  }
  return {2 * hi + 1, hi_noise};
}

// the smallest odd e < scale.box whose B_e - B_b has a noise of at most rough_step / 4 at the
// median depth (robust sigma over the sample grid, of the departures over B_b^2: axial noise grows
// with depth squared); the largest tried when none has
void ChooseEdgeScale(int rows, int cols, int stride, double rough_step, SurfaceScaleWork& work,
                     SurfaceScale& scale) {
  std::vector<float>& s = work.samples;
  const BoxSums big{work.depth_sum, work.valid_count, (scale.box - 1) / 2};
  const double z2 = scale.median_depth * scale.median_depth;
  // the noise (1/m) of B_e - B_b over depth^2, at edge box e
  const auto noise_at = [&](int e) {
    const BoxSums small{work.depth_sum, work.valid_count, (e - 1) / 2};
    s.clear();
    for (int v = stride / 2 + big.r; v + big.r < rows; v += stride)
      for (int u = stride / 2 + big.r; u + big.r < cols; u += stride) {
        const double b = big.Mean(u, v), d = small.Mean(u, v) - b;
        if (d == d) s.push_back(static_cast<float>(std::abs(d) / (b * b)));
      }
    if (s.empty()) return std::numeric_limits<double>::infinity();
    const auto mid = s.begin() + static_cast<std::ptrdiff_t>(s.size() / 2);
    std::nth_element(s.begin(), mid, s.end());
    return kMadToSigma * static_cast<double>(*mid);
  };
  const auto meets = [&](double noise) { return kRoughSigmas * noise * z2 <= rough_step; };
  const auto [edge_box, edge_noise] = SmallestOddBox(0, (scale.box - 3) / 2, noise_at, meets);
  if (!std::isfinite(edge_noise)) return;
  scale.edge_box = edge_box;
  scale.edge_noise = edge_noise;
}

}  // namespace

SurfaceScale ChooseSurfaceScale(const cv::Mat& depth, const SurfaceScaleOptions& options,
                                SurfaceScaleWork& work) {
  SurfaceScale scale;
  work.has_integrals = false;
  const int rows = depth.rows, cols = depth.cols;
  const int stride = std::max(1, options.sample_stride);
  const double f = options.focal_px;

  // without averaging: second differences at lag 2 (box 1, offset b + 1), along rows and columns
  std::vector<float>& s = work.samples;
  std::vector<float>& depths = work.depths;
  s.clear();
  depths.clear();
  for (int v = stride / 2; v < rows; v += stride) {
    const float* d = depth.ptr<float>(v);
    const float* up = v >= 2 ? depth.ptr<float>(v - 2) : nullptr;
    const float* down = v + 2 < rows ? depth.ptr<float>(v + 2) : nullptr;
    for (int u = stride / 2; u < cols; u += stride) {
      const float z = d[u];
      if (!(z > 0.0f)) continue;  // NaN
      depths.push_back(z);
      const float k = static_cast<float>(f) / z;
      if (u >= 2 && u + 2 < cols) {
        const float delta = d[u - 2] - 2.0f * z + d[u + 2];
        if (delta == delta) s.push_back(std::abs(delta) * k);
      }
      if (up != nullptr && down != nullptr) {
        const float delta = up[u] - 2.0f * z + down[u];
        if (delta == delta) s.push_back(std::abs(delta) * k);
      }
    }
  }
  scale.samples = static_cast<int>(s.size());
  scale.raw_slope_noise = scale.slope_noise = SlopeNoise(s, 1);
  if (depths.empty()) return scale;
  const auto mid = depths.begin() + static_cast<std::ptrdiff_t>(depths.size() / 2);
  std::nth_element(depths.begin(), mid, depths.end());
  scale.median_depth = *mid;
  // the footprint's radius in px at the median depth, odd, at least 1
  const int cap = static_cast<int>(std::floor(f * options.footprint_radius / *mid));
  scale.largest_box = std::max(1, cap % 2 == 1 ? cap : cap - 1);
  if (scale.raw_slope_noise <= options.max_slope_noise || scale.largest_box < 3) return scale;

  // noisy depth: integral images of the depth (NaN as 0) and of its valid pixels
  work.zeroed.create(rows, cols, CV_32F);
  work.valid01.create(rows, cols, CV_8U);
  for (int v = 0; v < rows; ++v) {
    const float* d = depth.ptr<float>(v);
    float* z = work.zeroed.ptr<float>(v);
    uint8_t* m = work.valid01.ptr<uint8_t>(v);
    for (int u = 0; u < cols; ++u) {
      const bool good = d[u] > 0.0f;  // false for NaN
      z[u] = good ? d[u] : 0.0f;
      m[u] = good ? 1 : 0;
    }
  }
  cv::integral(work.zeroed, work.depth_sum, CV_64F);
  cv::integral(work.valid01, work.valid_count, CV_32S);
  work.has_integrals = true;

  // the slope noise at box b, from the same grid
  const auto noise_at = [&](int box) {
    const BoxSums boxes{work.depth_sum, work.valid_count, (box - 1) / 2};
    const int lag = box + 1, reach = lag + boxes.r;
    s.clear();
    for (int v = stride / 2; v < rows; v += stride) {
      for (int u = stride / 2; u < cols; u += stride) {
        if (u < boxes.r || u + boxes.r >= cols || v < boxes.r || v + boxes.r >= rows) continue;
        const double centre = boxes.Mean(u, v);
        if (!(centre > 0.0)) continue;
        const double k = f / centre;
        if (u >= reach && u + reach < cols) {
          const double delta = boxes.Mean(u - lag, v) - 2.0 * centre + boxes.Mean(u + lag, v);
          if (delta == delta) s.push_back(static_cast<float>(std::abs(delta) * k));
        }
        if (v >= reach && v + reach < rows) {
          const double delta = boxes.Mean(u, v - lag) - 2.0 * centre + boxes.Mean(u, v + lag);
          if (delta == delta) s.push_back(static_cast<float>(std::abs(delta) * k));
        }
      }
    }
    return SlopeNoise(s, box);
  };
  std::tie(scale.box, scale.slope_noise) =
      SmallestOddBox(1, (scale.largest_box - 1) / 2, noise_at,
                     [&](double noise) { return noise <= options.max_slope_noise; });
  ChooseEdgeScale(rows, cols, stride, options.rough_step, work, scale);
  return scale;
}

void SmoothDepth(const SurfaceScaleWork& work, int box, cv::Mat& smoothed, cv::Mat& valid) {
  const cv::Mat& depth_sum = work.depth_sum;
  const cv::Mat& valid_count = work.valid_count;
  const int rows = depth_sum.rows - 1, cols = depth_sum.cols - 1, r = (box - 1) / 2;
  smoothed.create(rows, cols, CV_32F);
  valid.create(rows, cols, CV_8U);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < rows; ++v) {
    const int v0 = std::max(v - r, 0), v1 = std::min(v + r + 1, rows);
    const double* s0 = depth_sum.ptr<double>(v0);
    const double* s1 = depth_sum.ptr<double>(v1);
    const int* c0 = valid_count.ptr<int>(v0);
    const int* c1 = valid_count.ptr<int>(v1);
    const int height = v1 - v0;
    float* out = smoothed.ptr<float>(v);
    uint8_t* ok = valid.ptr<uint8_t>(v);
    // the box clipped at the image border
    const auto at = [&](int u) {
      const int u0 = std::max(u - r, 0), u1 = std::min(u + r + 1, cols);
      const int n = c1[u1] - c1[u0] - c0[u1] + c0[u0];
      const bool good = 2 * n >= height * (u1 - u0);
      out[u] = good ? static_cast<float>((s1[u1] - s1[u0] - s0[u1] + s0[u0]) / n) : nan;
      ok[u] = good ? 255 : 0;
    };
    const int inner_end = std::max(r, cols - r);
    for (int u = 0; u < std::min(r, cols); ++u) at(u);
    // the interior: whole columns, a plain stencil the compiler vectorises
    const int area = height * (2 * r + 1);
    for (int u = r; u < inner_end; ++u) {
      const int n = c1[u + r + 1] - c1[u - r] - c0[u + r + 1] + c0[u - r];
      const bool good = 2 * n >= area;
      const double sum = s1[u + r + 1] - s1[u - r] - s0[u + r + 1] + s0[u - r];
      out[u] = good ? static_cast<float>(sum / n) : nan;
      ok[u] = good ? 255 : 0;
    }
    for (int u = inner_end; u < cols; ++u) at(u);
  }
}

void RoughEdges(const SurfaceScaleWork& work, const cv::Mat& smoothed, const SurfaceScale& scale,
                double rough_step, cv::Mat& rough) {
  const cv::Mat& depth_sum = work.depth_sum;
  const cv::Mat& valid_count = work.valid_count;
  const int rows = smoothed.rows, cols = smoothed.cols;
  const int r = (scale.edge_box - 1) / 2, big = (scale.box - 1) / 2;
  rough.create(rows, cols, CV_8U);
  rough.setTo(0);
  const double k = kRoughSigmas * scale.edge_noise;
  const int side = 2 * r + 1;
  // where the larger box is whole: a clipped box at the border is noisier than the threshold
  // assumes (the footprint never reaches there anyway)
  for (int v = big; v + big < rows; ++v) {
    const double* s0 = depth_sum.ptr<double>(v - r);
    const double* s1 = depth_sum.ptr<double>(v + r + 1);
    const int* c0 = valid_count.ptr<int>(v - r);
    const int* c1 = valid_count.ptr<int>(v + r + 1);
    const float* b = smoothed.ptr<float>(v);
    uint8_t* out = rough.ptr<uint8_t>(v);
    for (int u = big; u + big < cols; ++u) {
      const int n = c1[u + r + 1] - c1[u - r] - c0[u + r + 1] + c0[u - r];
      const double z = b[u];
      const double mean = (s1[u + r + 1] - s1[u - r] - s0[u + r + 1] + s0[u - r]) / std::max(n, 1);
      // false for NaN z, and for a box mostly in a hole
      const bool is_rough =
          2 * n >= side * side && std::abs(mean - z) > std::max(rough_step, k * z * z);
      out[u] = is_rough ? 255 : 0;
    }
  }
}

}  // namespace lander::perception
