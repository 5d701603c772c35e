#include "worlds/safety_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <vector>

#include "core/validation.h"

namespace lander::worlds {

std::string SafetyOptions::Validate() const {
  if (!IsPositive(footprint_radius) || footprint_radius > 20.0) {
    return FieldError("footprint_radius", footprint_radius, "must be in (0, 20]");
  }
  if (!IsNonNegative(max_slope_deg) || max_slope_deg >= 90.0) {
    return FieldError("max_slope_deg", max_slope_deg, "must be in [0, 90) deg");
  }
  if (!IsNonNegative(max_roughness))
    return FieldError("max_roughness", max_roughness, "must be >= 0");
  if (!IsNonNegative(max_protrusion))
    return FieldError("max_protrusion", max_protrusion, "must be >= 0");
  return "";
}

SafetyMaps ComputeSafety(const cv::Mat& height, const MapFrame& frame,
                         const SafetyOptions& options) {
  if (const std::string error = options.Validate(); !error.empty()) {
    throw std::invalid_argument("safety options: " + error);
  }
  CV_Assert(height.type() == CV_32F && height.rows == frame.rows && height.cols == frame.cols);
  const double h = frame.cell;
  const int radius = static_cast<int>(std::floor(options.footprint_radius / h + 1e-9));
  const int side = 2 * radius + 1;

  // the disc's cells: offsets (i rows down, j columns east) within the footprint radius.
  // per disc row i the columns run over [-span[i], span[i]]
  std::vector<int> span(side);
  double count = 0, sxx = 0, syy = 0;
  for (int i = -radius; i <= radius; ++i) {
    span[i + radius] = static_cast<int>(
        std::floor(std::sqrt(std::max(0.0, radius * radius - double(i) * i)) + 1e-9));
    for (int j = -span[i + radius]; j <= span[i + radius]; ++j) {
      const double x = j * h, y = -i * h;  // rows run south
      count += 1, sxx += x * x, syy += y * y;
    }
  }

  // per map row, prefix sums of validity, z and column * z: a disc row's sums are then two
  // lookups, so each cell's plane moments cost one pass over the disc's rows, not its cells.
  // a disc spans `side` rows, so only that many rows of sums are held, in a ring (at a 5 cm cell
  // all rows of a 200 m map would take 380 MB)
  const int rows = frame.rows, cols = frame.cols;
  const size_t stride = static_cast<size_t>(cols) + 1;
  std::vector<double> pn(side * stride), pz(pn.size()), pcz(pn.size());
  int summed = 0;  // rows whose sums have been taken
  auto SumRowsTo = [&](int last) {
    for (; summed <= last; ++summed) {
      const float* z = height.ptr<float>(summed);
      const size_t base = static_cast<size_t>(summed % side) * stride;
      double* n = &pn[base];
      double* sz = &pz[base];
      double* scz = &pcz[base];
      n[0] = sz[0] = scz[0] = 0;
      for (int c = 0; c < cols; ++c) {
        const bool ok = std::isfinite(z[c]);
        n[c + 1] = n[c] + (ok ? 1 : 0);
        sz[c + 1] = sz[c] + (ok ? z[c] : 0);
        scz[c + 1] = scz[c] + (ok ? double(c) * z[c] : 0);
      }
    }
  };

  const float nan = std::numeric_limits<float>::quiet_NaN();
  SafetyMaps out;
  out.slope.create(frame.rows, frame.cols, CV_32F);
  out.roughness.create(frame.rows, frame.cols, CV_32F);
  out.protrusion.create(frame.rows, frame.cols, CV_32F);
  out.safe = cv::Mat::zeros(frame.rows, frame.cols, CV_8U);
  const double tan_max = std::tan(options.max_slope_deg * M_PI / 180.0);
  double m_z = 0, m_xz = 0, m_yz = 0;
  // sums of z, x z and y z over the disc around (r, c) (x, y relative to the cell's centre);
  // false when a disc cell has no surface
  auto PlaneMoments = [&](int r, int c) {
    m_z = m_xz = m_yz = 0;
    for (int i = -radius; i <= radius; ++i) {
      const size_t base = static_cast<size_t>((r + i) % side) * stride;
      const int lo = c - span[i + radius], hi = c + span[i + radius] + 1;
      if (pn[base + hi] - pn[base + lo] < hi - lo - 0.5) return false;
      const double row_z = pz[base + hi] - pz[base + lo];
      m_z += row_z;
      m_xz += h * ((pcz[base + hi] - pcz[base + lo]) - c * row_z);
      m_yz += -i * h * row_z;
    }
    return true;
  };
  // per map row: the planes of its cells, then the residuals offset by offset over the disc,
  // with the cells of the row innermost so the loop runs over contiguous floats (vectorised)
  std::vector<float> plane_a(cols), plane_x(cols), plane_y(cols), high(cols), low(cols);
  std::vector<uint8_t> full(cols);
  for (int r = 0; r < rows; ++r) {
    float* slope = out.slope.ptr<float>(r);
    float* roughness = out.roughness.ptr<float>(r);
    float* protrusion = out.protrusion.ptr<float>(r);
    std::fill(slope, slope + cols, nan);
    std::fill(roughness, roughness + cols, nan);
    std::fill(protrusion, protrusion + cols, nan);
    if (r < radius || r + radius >= rows || cols <= 2 * radius) continue;
    SumRowsTo(r + radius);
    const int c0 = radius, c1 = cols - radius;  // cells whose disc stays on the map
    for (int c = c0; c < c1; ++c) {
      // the whole footprint must lie on surface
      full[c] = PlaneMoments(r, c);
      plane_a[c] = static_cast<float>(m_z / count);
      plane_x[c] = static_cast<float>(h * m_xz / sxx);   // plane rise per column east
      plane_y[c] = static_cast<float>(-h * m_yz / syy);  // plane rise per row south
      high[c] = -std::numeric_limits<float>::infinity();
      low[c] = std::numeric_limits<float>::infinity();
    }
    for (int i = -radius; i <= radius; ++i) {
      const float* z = height.ptr<float>(r + i);
      const int w = span[i + radius];
      for (int j = -w; j <= w; ++j) {
        const float fi = static_cast<float>(i), fj = static_cast<float>(j);
        const float* zj = z + j;
        for (int c = c0; c < c1; ++c) {
          const float e = zj[c] - (plane_a[c] + fj * plane_x[c] + fi * plane_y[c]);
          high[c] = e > high[c] ? e : high[c];
          low[c] = e < low[c] ? e : low[c];
        }
      }
    }
    for (int c = c0; c < c1; ++c) {
      if (!full[c]) continue;
      const double gradient = std::hypot(plane_x[c], plane_y[c]) / h;
      const float rough = std::max(high[c], -low[c]);
      slope[c] = static_cast<float>(std::atan(gradient) * 180.0 / M_PI);
      roughness[c] = rough;
      protrusion[c] = std::max(0.0f, high[c]);
      if (gradient <= tan_max && rough <= options.max_roughness &&
          high[c] <= options.max_protrusion) {
        out.safe.at<uint8_t>(r, c) = 255;
      }
    }
  }
  return out;
}

}  // namespace lander::worlds
