#include "autonomy/estimation/row_match.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace lander::estimation {
namespace {

constexpr int kHalf = 5;  // 11 x 11 patch
constexpr int kSide = 2 * kHalf + 1;

// sum of absolute differences of the 11 x 11 patches whose top-left corners are a and b
int PatchSad(const uint8_t* a, const uint8_t* b, size_t step) {
#if defined(__SSE2__)
  // 16 bytes per row with the last five masked out: one psadbw per row. the caller keeps the
  // five extra bytes inside the image
  const __m128i mask = _mm_set_epi8(0, 0, 0, 0, 0, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1);
  __m128i sum = _mm_setzero_si128();
  for (int r = 0; r < kSide; ++r, a += step, b += step) {
    const __m128i x = _mm_and_si128(_mm_loadu_si128(reinterpret_cast<const __m128i*>(a)), mask);
    const __m128i y = _mm_and_si128(_mm_loadu_si128(reinterpret_cast<const __m128i*>(b)), mask);
    sum = _mm_add_epi64(sum, _mm_sad_epu8(x, y));
  }
  return _mm_cvtsi128_si32(sum) + _mm_cvtsi128_si32(_mm_srli_si128(sum, 8));
#else
  int sum = 0;
  for (int r = 0; r < kSide; ++r, a += step, b += step) {
    for (int c = 0; c < kSide; ++c) sum += std::abs(int{a[c]} - int{b[c]});
  }
  return sum;
#endif
}

}  // namespace

double MatchAlongRow(const cv::Mat& left, const cv::Mat& right, int u, int v,
                     const RowMatchOptions& options) {
  // the 16-byte loads read five bytes past the patch
  constexpr int kRead = 16;
  if (v - kHalf < 0 || v + kHalf >= left.rows || u - kHalf < 0 || u - kHalf + kRead > left.cols)
    return -1.0;
  // the right patch starts at u - d - kHalf >= 0
  const int d_max = std::min(options.max_disparity, u - kHalf);
  const int d_min = std::max(options.min_disparity, 0);
  if (d_max - d_min < 2) return -1.0;
  const size_t step = left.step;
  const uint8_t* a = left.ptr<uint8_t>(v - kHalf) + (u - kHalf);
  const uint8_t* row = right.ptr<uint8_t>(v - kHalf);
  int costs[256];
  const int n = std::min(d_max - d_min + 1, 256);
  int best = 0;
  for (int k = 0; k < n; ++k) {
    costs[k] = PatchSad(a, row + (u - (d_min + k) - kHalf), step);
    if (costs[k] < costs[best]) best = k;
  }
  if (best == 0 || best == n - 1) return -1.0;
  if (costs[best] > options.max_mean_difference * kSide * kSide) return -1.0;
  int second = std::numeric_limits<int>::max();
  for (int k = 0; k < n; ++k) {
    if (std::abs(k - best) > 1) second = std::min(second, costs[k]);
  }
  if (costs[best] > options.uniqueness * second) return -1.0;
  const double c0 = costs[best - 1], c1 = costs[best], c2 = costs[best + 1];
  const double denominator = c0 - 2.0 * c1 + c2;
  const double offset = denominator > 0.0 ? 0.5 * (c0 - c2) / denominator : 0.0;
  // the cost at index k is that of disparity d_min + k; the right point moves left as d grows
  return d_min + best + offset;
}

}  // namespace lander::estimation
