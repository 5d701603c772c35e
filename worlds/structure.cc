#include "worlds/structure.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lander::worlds {
namespace {

double Cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

double SegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

// the circle through two points (their diameter) and through three (circumscribed)
void Circle2(const Eigen::Vector2d& a, const Eigen::Vector2d& b, Eigen::Vector2d* c, double* r) {
  *c = 0.5 * (a + b);
  *r = 0.5 * (a - b).norm();
}

bool Circle3(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p,
             Eigen::Vector2d* c, double* r) {
  const Eigen::Vector2d u = b - a, v = p - a;
  const double d = 2.0 * (u.x() * v.y() - u.y() * v.x());
  if (std::abs(d) < 1e-12) return false;  // collinear: no finite circle
  const double uu = u.squaredNorm(), vv = v.squaredNorm();
  const Eigen::Vector2d o((v.y() * uu - u.y() * vv) / d, (u.x() * vv - v.x() * uu) / d);
  *c = a + o;
  *r = o.norm();
  return true;
}

bool Inside(const Eigen::Vector2d& p, const Eigen::Vector2d& c, double r) {
  return (p - c).norm() <= r * (1.0 + 1e-12) + 1e-12;
}

}  // namespace

const char* ToString(StructureKind kind) {
  switch (kind) {
    case StructureKind::kBuilding:
      return "building";
    case StructureKind::kPile:
      return "pile";
    case StructureKind::kCar:
      return "car";
    case StructureKind::kWall:
      return "wall";
    case StructureKind::kTree:
      return "tree";
    case StructureKind::kPole:
      return "pole";
  }
  return "?";
}

std::vector<std::string> StructureKindNames() {
  return {"building", "pile", "car", "wall", "tree", "pole"};
}

std::optional<StructureKind> ParseStructureKind(std::string_view name) {
  for (StructureKind k : {StructureKind::kBuilding, StructureKind::kPile, StructureKind::kCar,
                          StructureKind::kWall, StructureKind::kTree, StructureKind::kPole}) {
    if (name == ToString(k)) return k;
  }
  return std::nullopt;
}

bool Structure::Contains(const Eigen::Vector2d& p) const {
  return ConvexPolygonContains(footprint, p);
}

double Structure::DistanceTo(const Eigen::Vector2d& p) const {
  return DistanceToConvexPolygon(footprint, p);
}

std::vector<Eigen::Vector2d> ConvexHull(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.y() != b.y() ? a.y() < b.y() : a.x() < b.x();
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  // the monotone chain by y then x: the lower and the upper chain, each turning left
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  size_t k = 0;
  for (const Eigen::Vector2d& p : points) {
    while (k >= 2 && Cross(hull[k - 2], hull[k - 1], p) <= 0.0) --k;
    hull[k++] = p;
  }
  for (size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    const Eigen::Vector2d& p = points[i];
    while (k >= lower && Cross(hull[k - 2], hull[k - 1], p) <= 0.0) --k;
    hull[k++] = p;
  }
  hull.resize(k - 1);  // the last point is the first
  return hull;
}

bool ConvexPolygonContains(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
  const size_t n = polygon.size();
  if (n == 0) return false;
  if (n < 3) return DistanceToConvexPolygon(polygon, p) <= 1e-12;
  for (size_t i = 0; i < n; ++i) {
    if (Cross(polygon[i], polygon[(i + 1) % n], p) < -1e-12) return false;
  }
  return true;
}

double DistanceToConvexPolygon(const std::vector<Eigen::Vector2d>& polygon,
                               const Eigen::Vector2d& p) {
  const size_t n = polygon.size();
  if (n == 0) return std::numeric_limits<double>::infinity();
  if (n == 1) return (polygon[0] - p).norm();
  if (n >= 3 && ConvexPolygonContains(polygon, p)) return 0.0;
  double d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < n; ++i) d = std::min(d, SegmentDistance(p, polygon[i], polygon[(i + 1) % n]));
  return d;
}

void MinimumEnclosingCircle(const std::vector<Eigen::Vector2d>& points, Eigen::Vector2d* centre,
                            double* radius) {
  *centre = Eigen::Vector2d::Zero();
  *radius = 0.0;
  if (points.empty()) return;
  Eigen::Vector2d c = points[0];
  double r = 0.0;
  // each point outside the circle so far lies on the boundary of the circle of the points up to
  // it: with one boundary point fixed, then two, then three (Welzl 1991, iteratively)
  for (size_t i = 1; i < points.size(); ++i) {
    if (Inside(points[i], c, r)) continue;
    c = points[i];
    r = 0.0;
    for (size_t j = 0; j < i; ++j) {
      if (Inside(points[j], c, r)) continue;
      Circle2(points[i], points[j], &c, &r);
      for (size_t k = 0; k < j; ++k) {
        if (Inside(points[k], c, r)) continue;
        if (!Circle3(points[i], points[j], points[k], &c, &r)) {
          // collinear: the two farthest apart span it
          const Eigen::Vector2d* pts[3] = {&points[i], &points[j], &points[k]};
          double best = -1.0;
          for (int a = 0; a < 3; ++a) {
            for (int b = a + 1; b < 3; ++b) {
              if ((*pts[a] - *pts[b]).norm() > best) {
                best = (*pts[a] - *pts[b]).norm();
                Circle2(*pts[a], *pts[b], &c, &r);
              }
            }
          }
        }
      }
    }
  }
  *centre = c;
  *radius = r;
}

}  // namespace lander::worlds
