#include "worlds/polytope.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace lander::worlds {
namespace {

constexpr double kOnPlane = 1e-7;  // m, a vertex lies on a plane within this distance

}  // namespace

Planes BoxPlanes(const Eigen::Vector3d& half) {
  Planes planes;
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {1.0, -1.0}) {
      Eigen::Vector4d p = Eigen::Vector4d::Zero();
      p[axis] = sign;
      p[3] = half[axis];
      planes.push_back(p);
    }
  }
  return planes;
}

std::vector<Eigen::Vector3d> PolytopeVertices(const Planes& planes) {
  std::vector<Eigen::Vector3d> vertices;
  const size_t n = planes.size();
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 1; j < n; ++j) {
      for (size_t k = j + 1; k < n; ++k) {
        Eigen::Matrix3d A;
        A.row(0) = planes[i].head<3>();
        A.row(1) = planes[j].head<3>();
        A.row(2) = planes[k].head<3>();
        if (std::abs(A.determinant()) < 1e-9) continue;
        const Eigen::Vector3d x =
            A.partialPivLu().solve(Eigen::Vector3d(planes[i][3], planes[j][3], planes[k][3]));
        bool inside = true;
        for (const Eigen::Vector4d& p : planes) {
          if (p.head<3>().dot(x) > p[3] + kOnPlane) {
            inside = false;
            break;
          }
        }
        if (!inside) continue;
        const bool duplicate = std::any_of(vertices.begin(), vertices.end(), [&](const auto& v) {
          return (v - x).squaredNorm() < 1e-12;
        });
        if (!duplicate) vertices.push_back(x);
      }
    }
  }
  return vertices;
}

MeshAsset PolytopeMesh(const std::string& name, const Planes& planes, double texture_period) {
  MeshAsset mesh;
  mesh.name = name;
  const std::vector<Eigen::Vector3d> vertices = PolytopeVertices(planes);
  for (const Eigen::Vector4d& plane : planes) {
    const Eigen::Vector3d normal = plane.head<3>();
    std::vector<Eigen::Vector3d> face;
    for (const Eigen::Vector3d& v : vertices) {
      if (std::abs(normal.dot(v) - plane[3]) < 10 * kOnPlane) face.push_back(v);
    }
    if (face.size() < 3) continue;
    // an in-plane basis (u, w, normal) right-handed, so ascending angle is counter-clockwise
    // seen from outside
    const Eigen::Vector3d u = normal.unitOrthogonal();
    const Eigen::Vector3d w = normal.cross(u);
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const auto& v : face) centre += v;
    centre /= static_cast<double>(face.size());
    std::sort(face.begin(), face.end(), [&](const auto& a, const auto& b) {
      return std::atan2((a - centre).dot(w), (a - centre).dot(u)) <
             std::atan2((b - centre).dot(w), (b - centre).dot(u));
    });
    const int first = static_cast<int>(mesh.vertices.size());
    for (const Eigen::Vector3d& v : face) {
      mesh.vertices.push_back(v.cast<float>());
      mesh.texcoords.emplace_back(static_cast<float>(v.dot(u) / texture_period),
                                  static_cast<float>(v.dot(w) / texture_period));
    }
    for (int i = 1; i + 1 < static_cast<int>(face.size()); ++i) {
      mesh.faces.emplace_back(first, first + i, first + i + 1);
    }
  }
  return mesh;
}

bool ClipLine(const Planes& planes, const Eigen::Vector3d& p, const Eigen::Vector3d& v,
              double* t_in, double* t_out) {
  double lo = -1e300, hi = 1e300;
  for (const Eigen::Vector4d& plane : planes) {
    const double nv = plane.head<3>().dot(v);
    const double slack = plane[3] - plane.head<3>().dot(p);
    if (std::abs(nv) < 1e-15) {
      if (slack < 0) return false;  // parallel and outside
      continue;
    }
    const double t = slack / nv;
    if (nv > 0) {
      hi = std::min(hi, t);
    } else {
      lo = std::max(lo, t);
    }
    if (lo > hi) return false;
  }
  *t_in = lo;
  *t_out = hi;
  return true;
}

}  // namespace lander::worlds
