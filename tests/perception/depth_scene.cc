#include "tests/perception/depth_scene.h"

#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <random>

namespace lander::perception::testing {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double HitPlane(const Plane& p, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  const double denom = p.normal.dot(d);
  if (std::abs(denom) < 1e-12) return kInf;
  const double t = p.normal.dot(p.point - o) / denom;
  return t > 0.0 ? t : kInf;
}

double HitBox(const Box& b, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double t0 = 0.0, t1 = kInf;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-15) {
      if (o[a] < b.min[a] || o[a] > b.max[a]) return kInf;
      continue;
    }
    double n = (b.min[a] - o[a]) / d[a], f = (b.max[a] - o[a]) / d[a];
    if (n > f) std::swap(n, f);
    t0 = std::max(t0, n);
    t1 = std::min(t1, f);
    if (t0 > t1) return kInf;
  }
  return t0 > 0.0 ? t0 : kInf;
}

double ColumnHeight(const Columns& c, double x, double y) {
  const double fi = std::floor((x - c.origin.x()) / c.cell),
               fj = std::floor((y - c.origin.y()) / c.cell);
  if (fi < 0 || fj < 0 || fi >= c.heights.cols || fj >= c.heights.rows) return -kInf;
  return c.heights.at<double>(static_cast<int>(fj), static_cast<int>(fi));
}

// march down the ray through the columns' height range, then bisect the first crossing
double HitColumns(const Columns& c, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double top = -kInf;
  cv::minMaxLoc(c.heights, nullptr, &top);
  if (d.z() >= 0.0 || o.z() <= top) return kInf;
  const double t_start = (top - o.z()) / d.z();
  const double t_end = t_start + (top + 0.01) / -d.z();  // below the lowest possible column
  const double step = c.cell / 8.0 / d.norm();
  auto inside = [&](double t) {
    const Eigen::Vector3d p = o + t * d;
    return p.z() <= ColumnHeight(c, p.x(), p.y());
  };
  double prev = t_start;
  for (double t = t_start; t <= t_end; t += step) {
    if (inside(t)) {
      double lo = prev, hi = t;
      for (int i = 0; i < 40; ++i) {
        const double mid = 0.5 * (lo + hi);
        (inside(mid) ? hi : lo) = mid;
      }
      return hi;
    }
    prev = t;
  }
  return kInf;
}

}  // namespace

Eigen::Isometry3d LookingDown(const Eigen::Vector3d& p_W, double roll_deg) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = p_W;
  T.linear() = (Eigen::AngleAxisd(roll_deg * M_PI / 180.0, Eigen::Vector3d::UnitX()) *
                Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return T;
}

Plane TiltedPlane(double slope_deg, const Eigen::Vector3d& point) {
  const double s = slope_deg * M_PI / 180.0;
  return {point, Eigen::Vector3d(std::sin(s), 0.0, std::cos(s))};
}

cv::Mat RenderDepth(const Scene& scene, const msgs::CameraIntrinsics& k,
                    const Eigen::Isometry3d& T_W_C) {
  cv::Mat depth(k.height, k.width, CV_32F);
  const Eigen::Vector3d o = T_W_C.translation();
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      // a ray with z_C = 1: its parameter at the hit is the planar depth
      const Eigen::Vector3d d =
          T_W_C.linear() * Eigen::Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
      double t = kInf;
      for (const Plane& p : scene.planes) t = std::min(t, HitPlane(p, o, d));
      for (const Box& b : scene.boxes) t = std::min(t, HitBox(b, o, d));
      if (scene.columns) t = std::min(t, HitColumns(*scene.columns, o, d));
      depth.at<float>(v, u) =
          std::isfinite(t) ? static_cast<float>(t) : std::numeric_limits<float>::quiet_NaN();
    }
  return depth;
}

Columns RandomColumns(const Eigen::Vector2d& origin, int nx, int ny, double cell, double max_height,
                      uint32_t seed) {
  Columns c;
  c.origin = origin;
  c.cell = cell;
  c.heights.create(ny, nx, CV_64F);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> height(0.0, max_height);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) c.heights.at<double>(j, i) = height(rng);
  return c;
}

void AddStereoNoise(cv::Mat& depth, double focal_px, double baseline, double sigma_d,
                    uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma_d);
  const double fb = focal_px * baseline;
  for (int v = 0; v < depth.rows; ++v) {
    float* z = depth.ptr<float>(v);
    for (int u = 0; u < depth.cols; ++u) {
      if (std::isnan(z[u])) continue;
      z[u] = static_cast<float>(fb / (fb / z[u] + noise(rng)));
    }
  }
}

Eigen::Vector3d PixelToWorld(const msgs::CameraIntrinsics& k, const Eigen::Isometry3d& T_W_C,
                             double u, double v, double d) {
  return T_W_C * Eigen::Vector3d((u - k.cx) / k.fx * d, (v - k.cy) / k.fy * d, d);
}

}  // namespace lander::perception::testing
