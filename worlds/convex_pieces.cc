#include "worlds/convex_pieces.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>

namespace lander::worlds {
namespace {

using Polygon = std::vector<Eigen::Vector3d>;

// sutherland-hodgman: the part of the polygon with x[axis] * sign <= limit * sign
Polygon ClipAxis(const Polygon& in, int axis, double limit, double sign) {
  Polygon out;
  for (size_t i = 0; i < in.size(); ++i) {
    const Eigen::Vector3d& a = in[i];
    const Eigen::Vector3d& b = in[(i + 1) % in.size()];
    const double da = sign * (a[axis] - limit), db = sign * (b[axis] - limit);
    if (da <= 0) out.push_back(a);
    if ((da < 0 && db > 0) || (da > 0 && db < 0)) out.push_back(a + (b - a) * (da / (da - db)));
  }
  return out;
}

// vertex indices merged by exact position (formats repeat vertices per face)
std::vector<int> MergedIndex(const TriangleMesh& mesh) {
  std::map<std::tuple<double, double, double>, int> seen;
  std::vector<int> index(mesh.vertices.size());
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const auto& v = mesh.vertices[i];
    index[i] =
        seen.emplace(std::make_tuple(v.x(), v.y(), v.z()), static_cast<int>(i)).first->second;
  }
  return index;
}

// inside a closed mesh: odd number of crossings of a ray towards +z (slightly skewed to miss
// edges and vertices)
bool Inside(const TriangleMesh& mesh, const Eigen::Vector3d& p) {
  const Eigen::Vector3d dir = Eigen::Vector3d(1e-4, 2.3e-4, 1).normalized();
  int crossings = 0;
  for (const Eigen::Vector3i& f : mesh.faces) {
    // moller-trumbore
    const Eigen::Vector3d& a = mesh.vertices[f[0]];
    const Eigen::Vector3d e1 = mesh.vertices[f[1]] - a, e2 = mesh.vertices[f[2]] - a;
    const Eigen::Vector3d q = dir.cross(e2);
    const double det = e1.dot(q);
    if (std::abs(det) < 1e-15) continue;
    const Eigen::Vector3d s = p - a;
    const double u = s.dot(q) / det;
    if (u < 0 || u > 1) continue;
    const Eigen::Vector3d r = s.cross(e1);
    const double v = dir.dot(r) / det;
    if (v < 0 || u + v > 1) continue;
    if (e2.dot(r) / det > 0) ++crossings;
  }
  return crossings % 2 == 1;
}

// the smallest spread of the points about their mean: ~0 for a flat or linear set
double Thinness(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : points) cov += (p - mean) * (p - mean).transpose();
  return std::sqrt(std::max(
      0.0, Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov / points.size()).eigenvalues()[0]));
}

// at most ~100 points per piece: the extreme point along each of a fixed fan of directions (a
// subset of the hull's vertices), so a dense mesh does not make huge piece meshes
void Thin(std::vector<Eigen::Vector3d>& points) {
  std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  constexpr int kDirections = 98;
  if (points.size() <= kDirections) return;
  std::vector<Eigen::Vector3d> kept;
  for (int d = 0; d < kDirections; ++d) {
    // fibonacci sphere
    const double z = 1.0 - 2.0 * (d + 0.5) / kDirections, r = std::sqrt(1.0 - z * z);
    const double phi = d * M_PI * (3.0 - std::sqrt(5.0));
    const Eigen::Vector3d u(r * std::cos(phi), r * std::sin(phi), z);
    kept.push_back(
        *std::max_element(points.begin(), points.end(),
                          [&](const auto& a, const auto& b) { return a.dot(u) < b.dot(u); }));
  }
  std::sort(kept.begin(), kept.end(), [](const auto& a, const auto& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  });
  kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
  points = std::move(kept);
}

}  // namespace

bool IsClosed(const TriangleMesh& mesh) {
  const std::vector<int> index = MergedIndex(mesh);
  std::map<std::pair<int, int>, int> edges;
  for (const Eigen::Vector3i& f : mesh.faces) {
    // a triangle with two corners in one place (a pole of a revolved surface) has no area
    if (index[f[0]] == index[f[1]] || index[f[1]] == index[f[2]] || index[f[2]] == index[f[0]])
      continue;
    for (int k = 0; k < 3; ++k) {
      const int a = index[f[k]], b = index[f[(k + 1) % 3]];
      ++edges[std::minmax(a, b)];
    }
  }
  return std::all_of(edges.begin(), edges.end(), [](const auto& e) { return e.second == 2; });
}

std::vector<std::vector<Eigen::Vector3d>> ConvexPieces(const TriangleMesh& mesh, double cell,
                                                       double thickness) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(HUGE_VAL), hi = -lo;
  for (const Eigen::Vector3i& f : mesh.faces) {
    for (int k = 0; k < 3; ++k) {
      lo = lo.cwiseMin(mesh.vertices[f[k]]);
      hi = hi.cwiseMax(mesh.vertices[f[k]]);
    }
  }
  // whole cubes over the box, at least one per axis; a tiny margin keeps faces on the box's
  // own planes inside it
  const Eigen::Vector3d margin =
      Eigen::Vector3d::Constant(1e-9 * std::max(1.0, (hi - lo).maxCoeff()));
  lo -= margin, hi += margin;
  Eigen::Vector3i n;
  Eigen::Vector3d size;
  for (int a = 0; a < 3; ++a) {
    n[a] = std::max(1, static_cast<int>(std::ceil((hi[a] - lo[a]) / cell - 1e-9)));
    size[a] = (hi[a] - lo[a]) / n[a];
  }
  const auto key = [&](int i, int j, int k) { return (i * n[1] + j) * n[2] + k; };
  std::vector<std::vector<Eigen::Vector3d>> points(static_cast<size_t>(n.prod()));
  std::vector<Eigen::Vector3d> normals(points.size(), Eigen::Vector3d::Zero());
  const bool closed = IsClosed(mesh);

  for (const Eigen::Vector3i& f : mesh.faces) {
    const Polygon triangle{mesh.vertices[f[0]], mesh.vertices[f[1]], mesh.vertices[f[2]]};
    const Eigen::Vector3d normal = (triangle[1] - triangle[0]).cross(triangle[2] - triangle[0]);
    if (normal.norm() < 1e-18) continue;  // degenerate triangle
    Eigen::Vector3i c0, c1;
    for (int a = 0; a < 3; ++a) {
      const double t0 = std::min({triangle[0][a], triangle[1][a], triangle[2][a]});
      const double t1 = std::max({triangle[0][a], triangle[1][a], triangle[2][a]});
      c0[a] = std::clamp(static_cast<int>(std::floor((t0 - lo[a]) / size[a])), 0, n[a] - 1);
      c1[a] = std::clamp(static_cast<int>(std::floor((t1 - lo[a]) / size[a])), 0, n[a] - 1);
    }
    for (int i = c0[0]; i <= c1[0]; ++i) {
      for (int j = c0[1]; j <= c1[1]; ++j) {
        for (int k = c0[2]; k <= c1[2]; ++k) {
          const Eigen::Vector3d b0 = lo + Eigen::Vector3d(i, j, k).cwiseProduct(size),
                                b1 = b0 + size;
          Polygon p = triangle;
          for (int a = 0; a < 3 && !p.empty(); ++a) {
            p = ClipAxis(p, a, b1[a], 1.0);
            if (!p.empty()) p = ClipAxis(p, a, b0[a], -1.0);
          }
          if (p.size() < 3) continue;
          auto& cell_points = points[key(i, j, k)];
          cell_points.insert(cell_points.end(), p.begin(), p.end());
          normals[key(i, j, k)] += normal.normalized();
        }
      }
    }
  }
  // a closed mesh fills its cubes: add the corners inside it (each corner tested once)
  if (closed) {
    std::vector<int8_t> inside(static_cast<size_t>((n[0] + 1) * (n[1] + 1) * (n[2] + 1)), -1);
    auto corner_inside = [&](int i, int j, int k) {
      int8_t& state = inside[(i * (n[1] + 1) + j) * (n[2] + 1) + k];
      if (state < 0) state = Inside(mesh, lo + Eigen::Vector3d(i, j, k).cwiseProduct(size)) ? 1 : 0;
      return state == 1;
    };
    for (int i = 0; i < n[0]; ++i) {
      for (int j = 0; j < n[1]; ++j) {
        for (int k = 0; k < n[2]; ++k) {
          auto& cell_points = points[key(i, j, k)];
          // cubes with no surface are wholly inside or wholly outside: test one corner
          const bool empty = cell_points.empty();
          if (empty && !corner_inside(i, j, k)) continue;
          for (int c = 0; c < 8; ++c) {
            const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
            if (corner_inside(i + di, j + dj, k + dk)) {
              cell_points.push_back(lo +
                                    Eigen::Vector3d(i + di, j + dj, k + dk).cwiseProduct(size));
            }
          }
        }
      }
    }
  }
  std::vector<std::vector<Eigen::Vector3d>> pieces;
  for (size_t c = 0; c < points.size(); ++c) {
    std::vector<Eigen::Vector3d>& p = points[c];
    if (p.empty()) continue;
    // a flat patch (open surface, or a closed one's face alone in its cube) gets thickness
    // behind it, so its hull is a solid slab
    if (p.size() < 4 || Thinness(p) < 1e-4 * cell) {
      const Eigen::Vector3d nrm =
          normals[c].norm() > 0 ? normals[c].normalized() : Eigen::Vector3d::UnitZ();
      const size_t count = p.size();
      for (size_t i = 0; i < count; ++i) p.push_back(p[i] - thickness * nrm);
    }
    Thin(p);
    if (p.size() >= 4 && Thinness(p) >= 1e-6 * cell) pieces.push_back(std::move(p));
  }
  return pieces;
}

}  // namespace lander::worlds
