#include "tests/support/ray_caster.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <random>

namespace lander::test_support {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double HitPlane(const Plane& p, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  const double denom = p.normal.dot(d);
  if (std::abs(denom) < 1e-12) return kInf;
  const double t = p.normal.dot(p.point - o) / denom;
  return t > 0.0 ? t : kInf;
}

// slab test: the entry parameter of the ray into the box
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

double HitSphere(const Sphere& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  const Eigen::Vector3d oc = o - s.centre;
  const double a = d.squaredNorm(), b = oc.dot(d), c = oc.squaredNorm() - s.radius * s.radius;
  const double disc = b * b - a * c;
  if (disc < 0.0) return kInf;
  const double t = (-b - std::sqrt(disc)) / a;
  return t > 0.0 ? t : kInf;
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

double BoxDistance(const Box& box, const Eigen::Vector3d& p) {
  const Eigen::AlignedBox3d b(box.min, box.max);
  if (b.contains(p)) {
    const Eigen::Vector3d below = p - b.min(), above = b.max() - p;
    return std::min(below.minCoeff(), above.minCoeff());
  }
  return b.exteriorDistance(p);
}

// a ray with z_C = 1 through pixel (u, v): its parameter at a hit is the planar depth
Eigen::Vector3d PixelRay(const msgs::CameraIntrinsics& k, const Eigen::Isometry3d& T_W_C, int u,
                         int v) {
  return T_W_C.linear() * Eigen::Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
}

}  // namespace

double Scene::Cast(const Eigen::Vector3d& o, const Eigen::Vector3d& d, cv::Vec3b* bgr) const {
  double best = kInf;
  cv::Vec3b colour(0, 0, 0);
  const auto take = [&](double t, const cv::Vec3b& c) {
    if (t < best) {
      best = t;
      colour = c;
    }
  };
  for (const Plane& p : planes) {
    const double t = HitPlane(p, o, d);
    if (t < best) take(t, (o + t * d).x() < p.point.x() ? p.bgr_west : p.bgr_east);
  }
  for (const Box& b : boxes) take(HitBox(b, o, d), b.bgr);
  if (columns) take(HitColumns(*columns, o, d), columns->bgr);
  for (const Sphere& s : spheres) take(HitSphere(s, o, d), s.bgr);
  if (bgr != nullptr) *bgr = colour;
  return best;
}

double Scene::Distance(const Eigen::Vector3d& p) const {
  double best = kInf;
  for (const Plane& q : planes) best = std::min(best, std::abs(q.normal.dot(p - q.point)));
  for (const Box& b : boxes) best = std::min(best, BoxDistance(b, p));
  for (const Sphere& s : spheres) best = std::min(best, std::abs((p - s.centre).norm() - s.radius));
  return best;
}

cv::Mat RenderDepth(const Scene& scene, const msgs::CameraIntrinsics& k,
                    const Eigen::Isometry3d& T_W_C) {
  cv::Mat depth(k.height, k.width, CV_32F);
  const Eigen::Vector3d o = T_W_C.translation();
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const double t = scene.Cast(o, PixelRay(k, T_W_C, u, v));
      depth.at<float>(v, u) =
          std::isfinite(t) ? static_cast<float>(t) : std::numeric_limits<float>::quiet_NaN();
    }
  }
  return depth;
}

Image Render(const Scene& scene, const msgs::CameraIntrinsics& k, const Eigen::Isometry3d& T_W_C) {
  Image image{cv::Mat(k.height, k.width, CV_32F), cv::Mat(k.height, k.width, CV_8UC3)};
  const Eigen::Vector3d o = T_W_C.translation();
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const double t = scene.Cast(o, PixelRay(k, T_W_C, u, v), &image.left.at<cv::Vec3b>(v, u));
      image.depth.at<float>(v, u) =
          std::isfinite(t) ? static_cast<float>(t) : std::numeric_limits<float>::quiet_NaN();
    }
  }
  return image;
}

Plane TiltedPlane(double slope_deg, const Eigen::Vector3d& point) {
  const double s = slope_deg * M_PI / 180.0;
  return {point, Eigen::Vector3d(std::sin(s), 0.0, std::cos(s))};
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

}  // namespace lander::test_support
