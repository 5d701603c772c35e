#include "autonomy/perception/dense_sites.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "autonomy/perception/steepness.h"

namespace lander::perception {

int ExtractDenseSites(const DenseSiteInputs& in, CellTable& cells, cv::Mat& candidate_mask,
                      std::vector<DenseSite>& sites, PixelVerdicts* verdicts) {
  const int rows = in.decision->rows, cols = in.decision->cols;
  candidate_mask.create(rows, cols, CV_8U);
  if (verdicts) {
    verdicts->verdict.create(rows, cols, CV_8U);
    verdicts->score.create(rows, cols, CV_32F);
    verdicts->score.setTo(std::numeric_limits<float>::quiet_NaN());
  }
  cells.Clear();
  sites.clear();
  const float threshold = static_cast<float>(in.threshold);
  // the footprint's radius in px at 1 m depth
  const float footprint = static_cast<float>(in.focal_px * in.footprint_radius);
  const double inv_cell = 1.0 / in.cell_size;
  int candidates = 0;
  for (int v = 0; v < rows; ++v) {
    const float* j = in.decision->ptr<float>(v);
    const float* d = in.depth->ptr<float>(v);
    const float* fl = in.j_fl->ptr<float>(v);
    const float* c = in.cos_tilt->ptr<float>(v);
    const float* p = in.points->ptr<float>(v);
    uint8_t* mask = candidate_mask.ptr<uint8_t>(v);
    uint8_t* verdict = verdicts ? verdicts->verdict.ptr<uint8_t>(v) : nullptr;
    float* score = verdicts ? verdicts->score.ptr<float>(v) : nullptr;
    const float border_v = static_cast<float>(std::min(v + 1, rows - v));
    for (int u = 0; u < cols; ++u) {
      const float radius = footprint / d[u];  // NaN depth: every test below is false
      const float border = std::min(border_v, static_cast<float>(std::min(u + 1, cols - u)));
      const bool in_view = border >= radius;
      const bool geometry_ok = c[u] >= in.min_cos_tilt && fl[u] >= radius;
      const bool judged = in_view && j[u] == j[u];
      const bool ok = j[u] > threshold && geometry_ok && in_view;
      mask[u] = ok ? 255 : 0;
      if (verdict) {
        verdict[u] = static_cast<uint8_t>(!judged       ? PixelVerdict::kUnjudged
                                          : geometry_ok ? PixelVerdict::kSafe
                                                        : PixelVerdict::kUnsafe);
        if (judged && geometry_ok) score[u] = j[u];
      }
      if (!ok) continue;
      ++candidates;
      // world cell of the point, and how far (in cells) it is from that cell's centre
      const double x = (in.camera_p_W.x() + p[3 * u]) * inv_cell;
      const double y = (in.camera_p_W.y() + p[3 * u + 1]) * inv_cell;
      const double z = (in.camera_p_W.z() + p[3 * u + 2]) * inv_cell;
      const double fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
      const double ex = x - fx - 0.5, ey = y - fy - 0.5, ez = z - fz - 0.5;
      cells.Offer(static_cast<int64_t>(fx), static_cast<int64_t>(fy), static_cast<int64_t>(fz),
                  v * cols + u, static_cast<float>(ex * ex + ey * ey + ez * ez));
    }
  }

  std::vector<int> kept = cells.Items();
  std::sort(kept.begin(), kept.end());  // raster order
  sites.reserve(kept.size());
  for (const int index : kept) {
    const int v = index / cols, u = index % cols;
    const cv::Vec3f p = in.points->at<cv::Vec3f>(v, u);
    DenseSite s;
    s.p_W = in.camera_p_W + Eigen::Vector3d(p[0], p[1], p[2]);
    s.normal_W = NormalAt(*in.du, *in.dv, u, v);
    s.pixel = cv::Point2f(static_cast<float>(u), static_cast<float>(v));
    s.score = in.decision->at<float>(v, u);
    const float cos_tilt = std::clamp(in.cos_tilt->at<float>(v, u), -1.0f, 1.0f);
    s.slope_deg = static_cast<float>(std::acos(static_cast<double>(cos_tilt)) * 180.0 / M_PI);
    // px to m at this depth: D / f
    s.clearance =
        static_cast<float>(in.j_fl->at<float>(v, u) * in.depth->at<float>(v, u) / in.focal_px);
    sites.push_back(s);
  }
  return candidates;
}

}  // namespace lander::perception
