#include "tests/mapping/analytic_scene.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lander::mapping {

namespace {

double BoxDistance(const Eigen::AlignedBox3d& b, const Eigen::Vector3d& p) {
  if (b.contains(p)) {
    const Eigen::Vector3d below = p - b.min(), above = b.max() - p;
    return std::min(below.minCoeff(), above.minCoeff());
  }
  return b.exteriorDistance(p);
}

// slab test: entry distance of the ray into the box, or +inf
double BoxHit(const Eigen::AlignedBox3d& b, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    const double a = (b.min()[i] - o[i]) / d[i], c = (b.max()[i] - o[i]) / d[i];
    t0 = std::max(t0, std::min(a, c));
    t1 = std::min(t1, std::max(a, c));
  }
  return t0 <= t1 && t0 > 0.0 ? t0 : std::numeric_limits<double>::infinity();
}

double SphereHit(const Eigen::Vector4d& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  const Eigen::Vector3d oc = o - s.head<3>();
  const double b = oc.dot(d), c = oc.squaredNorm() - s[3] * s[3];
  const double disc = b * b - c;
  if (disc < 0.0) return std::numeric_limits<double>::infinity();
  const double t = -b - std::sqrt(disc);
  return t > 0.0 ? t : std::numeric_limits<double>::infinity();
}

}  // namespace

double AnalyticScene::Distance(const Eigen::Vector3d& p) const {
  double best = ground ? std::abs(p.z()) : std::numeric_limits<double>::infinity();
  for (const Eigen::AlignedBox3d& b : boxes) best = std::min(best, BoxDistance(b, p));
  for (const Eigen::Vector4d& s : spheres) {
    best = std::min(best, std::abs((p - s.head<3>()).norm() - s[3]));
  }
  return best;
}

bool AnalyticScene::Cast(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double* t,
                         cv::Vec3b* bgr) const {
  double best = std::numeric_limits<double>::infinity();
  if (ground && d.z() < 0.0 && o.z() > 0.0) {
    best = -o.z() / d.z();
    *bgr = (o + best * d).x() < 0.0 ? ground_bgr_west : ground_bgr_east;
  }
  for (const Eigen::AlignedBox3d& b : boxes) {
    if (const double h = BoxHit(b, o, d); h < best) {
      best = h;
      *bgr = box_bgr;
    }
  }
  for (const Eigen::Vector4d& s : spheres) {
    if (const double h = SphereHit(s, o, d); h < best) {
      best = h;
      *bgr = sphere_bgr;
    }
  }
  *t = best;
  return std::isfinite(best);
}

Frame Render(const AnalyticScene& scene, const msgs::CameraIntrinsics& K,
             const Eigen::Isometry3d& T_W_C) {
  Frame f;
  f.depth.create(K.height, K.width, CV_32F);
  f.left.create(K.height, K.width, CV_8UC3);
  for (int v = 0; v < K.height; ++v) {
    for (int u = 0; u < K.width; ++u) {
      const Eigen::Vector3d ray_C((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0);
      const Eigen::Vector3d d_W = T_W_C.linear() * ray_C.normalized();
      double t = 0.0;
      cv::Vec3b bgr(0, 0, 0);
      const bool hit = scene.Cast(T_W_C.translation(), d_W, &t, &bgr);
      // planar depth: the hit's z in C
      f.depth.at<float>(v, u) = hit ? static_cast<float>(t / ray_C.norm()) : NAN;
      f.left.at<cv::Vec3b>(v, u) = bgr;
    }
  }
  return f;
}

Eigen::Isometry3d LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - eye).normalized();
  // image down along -z_W, unless looking straight down: then along -y_W
  Eigen::Vector3d down = -Eigen::Vector3d::UnitZ();
  if (std::abs(z.dot(down)) > 0.99) down = -Eigen::Vector3d::UnitY();
  const Eigen::Vector3d y = (down - down.dot(z) * z).normalized();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = y.cross(z);
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = eye;
  return T;
}

}  // namespace lander::mapping
