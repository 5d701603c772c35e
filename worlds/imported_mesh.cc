#include "worlds/imported_mesh.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "core/validation.h"
#include "worlds/convex_pieces.h"
#include "worlds/ground.h"
#include "worlds/materials.h"
#include "worlds/scene_mjcf.h"
#include "worlds/textures.h"

namespace lander::worlds {
namespace {

TriangleMesh Placed(const TriangleMesh& mesh, const MeshPlacement& placement) {
  TriangleMesh out = mesh;
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(placement.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (Eigen::Vector3d& v : out.vertices) v = placement.position + R * v;
  return out;
}

// the rendered mesh in W coordinates: each face textured by projection along its dominant axis
// (vertices split per axis), so steep and flat faces alike carry undistorted texture
MeshAsset VisualMesh(const TriangleMesh& mesh, const std::string& name, double period) {
  MeshAsset out;
  out.name = name;
  out.as_file = true;
  std::map<std::pair<int, int>, int> copies;  // (vertex, axis) -> new index
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(HUGE_VAL), hi = -lo;
  for (const Eigen::Vector3i& f : mesh.faces) {
    const Eigen::Vector3d n = (mesh.vertices[f[1]] - mesh.vertices[f[0]])
                                  .cross(mesh.vertices[f[2]] - mesh.vertices[f[0]]);
    int axis;
    n.cwiseAbs().maxCoeff(&axis);
    Eigen::Vector3i face;
    for (int k = 0; k < 3; ++k) {
      const auto [it, added] =
          copies.emplace(std::make_pair(f[k], axis), static_cast<int>(out.vertices.size()));
      if (added) {
        const Eigen::Vector3d& v = mesh.vertices[f[k]];
        lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
        out.vertices.push_back(v.cast<float>());
        const int u = (axis + 1) % 3, w = (axis + 2) % 3;
        out.texcoords.emplace_back(static_cast<float>(v[u] / period),
                                   static_cast<float>(v[w] / period));
      }
      face[k] = it->second;
    }
    out.faces.push_back(face);
  }
  // mujoco builds a convex hull of every mesh and fails on a flat one: one unused vertex below
  // the middle keeps the hull solid (it is never drawn; the mesh does not collide)
  const Eigen::Vector3d centre = 0.5 * (lo + hi);
  out.vertices.emplace_back(
      static_cast<float>(centre.x()), static_cast<float>(centre.y()),
      static_cast<float>(lo.z() - 0.01 * std::max(1.0, (hi - lo).maxCoeff())));
  out.texcoords.emplace_back(0.0f, 0.0f);
  return out;
}

void AddVisual(Scene& scene, const TriangleMesh& mesh, const std::string& name) {
  scene.meshes.push_back(VisualMesh(mesh, name, scene.texture_period));
  Geom g;
  g.name = name;
  g.type = GeomType::kMesh;
  g.asset = name;
  g.material = materials::kImported;
  g.collide = false;
  scene.geoms.push_back(g);
}

// the highest triangle over every node of a grid (cell metres) covering the mesh's footprint
Ground RasteriseTop(const TriangleMesh& mesh, double cell) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(HUGE_VAL), hi = -lo;
  for (const Eigen::Vector3i& f : mesh.faces) {
    for (int k = 0; k < 3; ++k)
      lo = lo.cwiseMin(mesh.vertices[f[k]]), hi = hi.cwiseMax(mesh.vertices[f[k]]);
  }
  const int cols = std::max(2, static_cast<int>(std::ceil((hi.x() - lo.x()) / cell)) + 1);
  const int rows = std::max(2, static_cast<int>(std::ceil((hi.y() - lo.y()) / cell)) + 1);
  const double x0 = 0.5 * (lo.x() + hi.x()) - 0.5 * cell * (cols - 1);
  const double y0 = 0.5 * (lo.y() + hi.y()) - 0.5 * cell * (rows - 1);
  std::vector<float> z(static_cast<size_t>(rows) * cols, -HUGE_VALF);
  for (const Eigen::Vector3i& f : mesh.faces) {
    const Eigen::Vector3d& a = mesh.vertices[f[0]];
    const Eigen::Vector3d& b = mesh.vertices[f[1]];
    const Eigen::Vector3d& c = mesh.vertices[f[2]];
    const double det = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
    if (std::abs(det) < 1e-14) continue;  // vertical: seen edge-on from above
    const int c0 =
        std::max(0, static_cast<int>(std::floor((std::min({a.x(), b.x(), c.x()}) - x0) / cell)));
    const int c1 = std::min(
        cols - 1, static_cast<int>(std::ceil((std::max({a.x(), b.x(), c.x()}) - x0) / cell)));
    const int r0 =
        std::max(0, static_cast<int>(std::floor((std::min({a.y(), b.y(), c.y()}) - y0) / cell)));
    const int r1 = std::min(
        rows - 1, static_cast<int>(std::ceil((std::max({a.y(), b.y(), c.y()}) - y0) / cell)));
    for (int r = r0; r <= r1; ++r) {
      for (int col = c0; col <= c1; ++col) {
        const double x = x0 + col * cell, y = y0 + r * cell;
        const double u = ((x - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (y - a.y())) / det;
        const double v = ((b.x() - a.x()) * (y - a.y()) - (x - a.x()) * (b.y() - a.y())) / det;
        const double eps = 1e-9;
        if (u < -eps || v < -eps || u + v > 1 + eps) continue;
        float& node = z[static_cast<size_t>(r) * cols + col];
        node =
            std::max(node, static_cast<float>(a.z() + u * (b.z() - a.z()) + v * (c.z() - a.z())));
      }
    }
  }
  // holes (no triangle above the node) take the lowest height of the mesh
  for (float& node : z) {
    if (!std::isfinite(node)) node = static_cast<float>(lo.z());
  }
  return Ground(std::move(z), rows, cols, x0, y0, cell);
}

}  // namespace

std::string MeshPlacement::Validate() const {
  if (!position.allFinite()) return FieldError("position", position.norm(), "must be finite");
  if (!std::isfinite(yaw)) return FieldError("yaw", yaw, "must be finite");
  if (!IsPositive(terrain_cell)) return FieldError("terrain_cell", terrain_cell, "must be > 0");
  if (!IsPositive(piece_size)) return FieldError("piece_size", piece_size, "must be > 0");
  if (!IsPositive(piece_thickness))
    return FieldError("piece_thickness", piece_thickness, "must be > 0");
  return "";
}

Eigen::AlignedBox2d AddTerrainMesh(Scene& scene, const TriangleMesh& mesh, const std::string& name,
                                   const MeshPlacement& placement) {
  if (const std::string e = placement.Validate(); !e.empty())
    throw std::invalid_argument("mesh placement: " + e);
  const TriangleMesh placed = Placed(mesh, placement);
  AddVisual(scene, placed, name);
  const Ground top = RasteriseTop(placed, placement.terrain_cell);
  if (static_cast<double>(top.rows()) * top.cols() > 2.0e7) {
    throw std::invalid_argument(name + ": terrain needs " + std::to_string(top.rows()) + " x " +
                                std::to_string(top.cols()) +
                                " heightfield samples; raise terrain_cell");
  }
  top.AddTo(scene, name + "_collision", "", false);
  return top.Area();
}

void AddObjectMesh(Scene& scene, const TriangleMesh& mesh, const std::string& name,
                   const MeshPlacement& placement) {
  if (const std::string e = placement.Validate(); !e.empty())
    throw std::invalid_argument("mesh placement: " + e);
  const TriangleMesh placed = Placed(mesh, placement);
  AddVisual(scene, placed, name);
  const auto pieces = ConvexPieces(placed, placement.piece_size, placement.piece_thickness);
  for (size_t k = 0; k < pieces.size(); ++k) {
    MeshAsset piece;
    piece.name = name + "_piece" + std::to_string(k);
    for (const Eigen::Vector3d& p : pieces[k]) piece.vertices.push_back(p.cast<float>());
    scene.meshes.push_back(piece);
    Geom g;
    g.name = piece.name;
    g.type = GeomType::kMesh;
    g.asset = piece.name;
    g.visible = false;
    scene.geoms.push_back(g);
  }
}

World WorldAroundMesh(const TriangleMesh& mesh, bool as_terrain, const MeshPlacement& placement,
                      const WorldSpec& spec) {
  if (const std::string e = spec.Validate(); !e.empty())
    throw std::invalid_argument("world spec: " + e);
  Scene scene;
  AddStandardMaterials(scene, spec.seed, spec.texture_size, spec.texture_period);
  World world;
  world.spec = spec;
  if (as_terrain) {
    world.area = AddTerrainMesh(scene, mesh, "terrain", placement);
  } else {
    const Ground ground = MakeGround(spec);
    ground.AddTo(scene, "ground", materials::kGround, true);
    // the object's lowest point on the ground under its origin
    MeshPlacement resting = placement;
    double lowest = HUGE_VAL;
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(placement.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    for (const Eigen::Vector3d& v : mesh.vertices) lowest = std::min(lowest, (R * v).z());
    resting.position.z() += ground.Height(placement.position.x(), placement.position.y()) - lowest;
    AddObjectMesh(scene, mesh, "object", resting);
    world.area = Eigen::AlignedBox2d(Eigen::Vector2d(-0.5 * spec.size_x, -0.5 * spec.size_y),
                                     Eigen::Vector2d(0.5 * spec.size_x, 0.5 * spec.size_y));
  }
  world.mjcf = ToWorldMjcf(scene);
  return world;
}

}  // namespace lander::worlds
