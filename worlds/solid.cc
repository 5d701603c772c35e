#include "worlds/solid.h"

#include <mujoco/mujoco.h>

#include <cmath>

namespace lander::worlds {
namespace {

double BoundingRadius(const Solid& s) {
  const Eigen::Vector3d& z = s.geom.size;
  switch (s.geom.type) {
    case GeomType::kSphere:
      return z[0];
    case GeomType::kCapsule:
      return z[0] + z[1];
    case GeomType::kCylinder:
      return std::hypot(z[0], z[1]);
    case GeomType::kEllipsoid:
      return z.maxCoeff();
    default:
      break;
  }
  double r = 0;
  for (const auto& v : s.vertices) r = std::max(r, v.norm());
  return r;
}

int MujocoType(GeomType type) {
  switch (type) {
    case GeomType::kSphere:
      return mjGEOM_SPHERE;
    case GeomType::kCapsule:
      return mjGEOM_CAPSULE;
    case GeomType::kCylinder:
      return mjGEOM_CYLINDER;
    default:
      return mjGEOM_ELLIPSOID;
  }
}

// vertex pairs that lie together on two of the planes
std::vector<std::pair<int, int>> Edges(const Planes& planes,
                                       const std::vector<Eigen::Vector3d>& v) {
  std::vector<std::pair<int, int>> edges;
  for (size_t a = 0; a < v.size(); ++a) {
    for (size_t b = a + 1; b < v.size(); ++b) {
      int shared = 0;
      for (const Eigen::Vector4d& p : planes) {
        if (std::abs(p.head<3>().dot(v[a]) - p[3]) < 1e-6 &&
            std::abs(p.head<3>().dot(v[b]) - p[3]) < 1e-6)
          ++shared;
      }
      if (shared >= 2) edges.emplace_back(static_cast<int>(a), static_cast<int>(b));
    }
  }
  return edges;
}

}  // namespace

bool Solid::VerticalSpan(double x, double y, double* bottom, double* top) const {
  const Eigen::Matrix3d R = geom.quat.toRotationMatrix();
  if (!planes.empty()) {
    // the line (x, y, z) in the geom frame: p + t v with v the local image of +z
    const Eigen::Vector3d p = R.transpose() * (Eigen::Vector3d(x, y, geom.pos.z()) - geom.pos);
    const Eigen::Vector3d v = R.transpose().col(2);
    double t_in, t_out;
    if (!ClipLine(planes, p, v, &t_in, &t_out)) return false;
    *bottom = geom.pos.z() + t_in;
    *top = geom.pos.z() + t_out;
    return true;
  }
  // mujoco's ray functions, cast down from above and up from below
  const double r = BoundingRadius(*this) + 1.0;
  mjtNum pos[3] = {geom.pos.x(), geom.pos.y(), geom.pos.z()};
  mjtNum mat[9];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) mat[3 * i + j] = R(i, j);
  }
  mjtNum size[3] = {geom.size[0], geom.size[1], geom.size[2]};
  const int type = MujocoType(geom.type);
  mjtNum from_above[3] = {x, y, geom.pos.z() + r}, down[3] = {0, 0, -1};
  const mjtNum d_down = mju_rayGeom(pos, mat, size, from_above, down, type);
  if (d_down < 0) return false;
  mjtNum from_below[3] = {x, y, geom.pos.z() - r}, up[3] = {0, 0, 1};
  const mjtNum d_up = mju_rayGeom(pos, mat, size, from_below, up, type);
  *top = geom.pos.z() + r - d_down;
  *bottom = d_up < 0 ? *top : geom.pos.z() - r + d_up;
  return true;
}

Eigen::AlignedBox3d Solid::Bounds() const {
  Eigen::AlignedBox3d box;
  if (!vertices.empty()) {
    for (const auto& v : WorldVertices()) box.extend(v);
    return box;
  }
  const Eigen::Matrix3d R = geom.quat.toRotationMatrix();
  const Eigen::Vector3d& z = geom.size;
  Eigen::Vector3d half;
  switch (geom.type) {
    case GeomType::kSphere:
      half.setConstant(z[0]);
      break;
    case GeomType::kCapsule:
      half = R.col(2).cwiseAbs() * z[1] + Eigen::Vector3d::Constant(z[0]);
      break;
    case GeomType::kCylinder:
      // a disc of radius r spans r sqrt(1 - a_i^2) along axis i when the cylinder axis is a
      for (int i = 0; i < 3; ++i) {
        const double a = R(i, 2);
        half[i] = std::abs(a) * z[1] + z[0] * std::sqrt(std::max(0.0, 1.0 - a * a));
      }
      break;
    default:  // ellipsoid: support function of R diag(s)
      for (int i = 0; i < 3; ++i) half[i] = (R.row(i).transpose().cwiseProduct(z)).norm();
      break;
  }
  box.extend(geom.pos - half);
  box.extend(geom.pos + half);
  return box;
}

std::vector<Eigen::Vector3d> Solid::WorldVertices() const {
  std::vector<Eigen::Vector3d> out;
  const Eigen::Matrix3d R = geom.quat.toRotationMatrix();
  for (const auto& v : vertices) out.push_back(geom.pos + R * v);
  return out;
}

Solid BoxSolid(const std::string& name, const Eigen::Vector3d& pos, const Eigen::Quaterniond& q,
               const Eigen::Vector3d& half, const std::string& material) {
  Solid s;
  s.geom.name = name;
  s.geom.type = GeomType::kBox;
  s.geom.pos = pos;
  s.geom.quat = q.normalized();
  s.geom.size = half;
  s.geom.material = material;
  s.planes = BoxPlanes(half);
  s.vertices = PolytopeVertices(s.planes);
  s.edges = Edges(s.planes, s.vertices);
  return s;
}

Solid PolytopeSolid(Scene& scene, const std::string& name, const Eigen::Vector3d& pos,
                    const Eigen::Quaterniond& q, const Planes& planes,
                    const std::string& material) {
  Solid s;
  s.geom.name = name;
  s.geom.type = GeomType::kMesh;
  s.geom.asset = name;
  s.geom.pos = pos;
  s.geom.quat = q.normalized();
  s.geom.material = material;
  s.planes = planes;
  s.vertices = PolytopeVertices(planes);
  s.edges = Edges(s.planes, s.vertices);
  scene.meshes.push_back(PolytopeMesh(name, planes, scene.texture_period));
  return s;
}

Solid RoundSolid(GeomType type, const std::string& name, const Eigen::Vector3d& pos,
                 const Eigen::Quaterniond& q, const Eigen::Vector3d& size,
                 const std::string& material) {
  Solid s;
  s.geom.name = name;
  s.geom.type = type;
  s.geom.pos = pos;
  s.geom.quat = q.normalized();
  s.geom.size = size;
  s.geom.material = material;
  return s;
}

Eigen::Quaterniond ZTo(const Eigen::Vector3d& d, double spin) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d.normalized()) *
         Eigen::AngleAxisd(spin, Eigen::Vector3d::UnitZ());
}

}  // namespace lander::worlds
