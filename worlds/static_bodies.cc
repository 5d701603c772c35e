#include "worlds/static_bodies.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

namespace lander::worlds {
namespace {

// m, a bound on how far the broadphase's box of geom g reaches from g.pos in any frame. mujoco
// moves a mesh's origin to its centre of mass (inside the hull, so within r of pos) and bounds
// it by the farthest vertex from there (within 2 r): 3 r in all
double Reach(const Geom& g, const std::unordered_map<std::string, double>& mesh_radius) {
  const Eigen::Vector3d& s = g.size;
  switch (g.type) {
    case GeomType::kBox:
      return s.norm();
    case GeomType::kSphere:
      return s.x();
    case GeomType::kCapsule:
      return s.x() + s.y();
    case GeomType::kCylinder:
      return std::hypot(s.x(), s.y());
    case GeomType::kEllipsoid:
      return s.maxCoeff();
    case GeomType::kMesh:
      return 3.0 * mesh_radius.at(g.asset);
    case GeomType::kHfield:
      break;
  }
  return 0.0;
}

}  // namespace

StaticLayout GroupStaticGeoms(const Scene& scene) {
  std::unordered_map<std::string, double> mesh_radius;
  for (const MeshAsset& m : scene.meshes) {
    double r = 0;
    for (const Eigen::Vector3f& v : m.vertices) r = std::max(r, static_cast<double>(v.norm()));
    mesh_radius[m.name] = r;
  }

  StaticLayout layout;
  StaticBody visual{kVisualBody, {}};
  std::map<std::pair<int, int>, std::vector<int>> cells;  // (row, column) of the square: geoms
  for (int i = 0; i < static_cast<int>(scene.geoms.size()); ++i) {
    const Geom& g = scene.geoms[i];
    if (!g.collide) {
      visual.geoms.push_back(i);
    } else if (g.type == GeomType::kHfield) {
      layout.world_geoms.push_back(i);
    } else {
      // squares centred on the origin, like the ground's tiles
      cells[{static_cast<int>(std::floor(g.pos.y() / kChunkSide + 0.5)),
             static_cast<int>(std::floor(g.pos.x() / kChunkSide + 0.5))}]
          .push_back(i);
    }
  }
  if (!visual.geoms.empty()) {
    layout.excludes.emplace_back("world", visual.name);
    layout.bodies.push_back(std::move(visual));
  }
  if (cells.empty()) return layout;

  // each square's bounding sphere of its geoms' boxes. the broadphase boxes a body in a frame of
  // its own choosing: two such boxes can only overlap when the spheres' centres are within
  // sqrt(3) times the sum of their radii
  const int row0 = cells.begin()->first.first;
  int col0 = cells.begin()->first.second;
  for (const auto& [cell, geoms] : cells) col0 = std::min(col0, cell.second);
  std::vector<Eigen::Vector3d> centre;
  std::vector<double> radius;
  for (const auto& [cell, geoms] : cells) {
    Eigen::AlignedBox3d box;
    for (int i : geoms) box.extend(scene.geoms[i].pos);
    double r = 0;
    for (int i : geoms) {
      const Geom& g = scene.geoms[i];
      r = std::max(r, (g.pos - box.center()).norm() + Reach(g, mesh_radius));
    }
    centre.push_back(box.center());
    radius.push_back(r);
    layout.bodies.push_back(
        {"chunk_" + std::to_string(cell.first - row0) + "_" + std::to_string(cell.second - col0),
         geoms});
    layout.excludes.emplace_back("world", layout.bodies.back().name);
  }
  const size_t first = layout.bodies.size() - cells.size();
  for (size_t a = 0; a < centre.size(); ++a) {
    for (size_t b = a + 1; b < centre.size(); ++b) {
      if ((centre[a] - centre[b]).norm() <= std::sqrt(3.0) * (radius[a] + radius[b])) {
        layout.excludes.emplace_back(layout.bodies[first + a].name, layout.bodies[first + b].name);
      }
    }
  }
  return layout;
}

}  // namespace lander::worlds
