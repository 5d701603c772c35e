#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "worlds/polytope.h"
#include "worlds/scene.h"

namespace lander::worlds {

// a static geom together with the exact shape the generator needs to stack things on it:
// boxes and convex meshes as polytopes, round primitives through mujoco's own ray functions
struct Solid {
  Geom geom;
  Planes planes;                           // polytope in the geom frame; empty for round shapes
  std::vector<Eigen::Vector3d> vertices;   // polytope vertices in the geom frame
  std::vector<std::pair<int, int>> edges;  // polytope edges: vertex pairs sharing two planes

  // where the vertical line through (x, y) is inside the solid: [bottom, top] in W; false if not
  bool VerticalSpan(double x, double y, double* bottom, double* top) const;
  Eigen::AlignedBox3d Bounds() const;                  // axis-aligned box in W
  std::vector<Eigen::Vector3d> WorldVertices() const;  // polytope vertices in W (none if round)
  void Shift(double dz) { geom.pos.z() += dz; }
};

Solid BoxSolid(const std::string& name, const Eigen::Vector3d& pos, const Eigen::Quaterniond& q,
               const Eigen::Vector3d& half, const std::string& material);

// a convex mesh piece: the polytope's mesh is added to the scene under the solid's name
Solid PolytopeSolid(Scene& scene, const std::string& name, const Eigen::Vector3d& pos,
                    const Eigen::Quaterniond& q, const Planes& planes, const std::string& material);

// sphere, capsule, cylinder or ellipsoid (mujoco sizes, see Geom)
Solid RoundSolid(GeomType type, const std::string& name, const Eigen::Vector3d& pos,
                 const Eigen::Quaterniond& q, const Eigen::Vector3d& size,
                 const std::string& material);

// rotation taking the local z axis to direction d (unit), with a turn about it
Eigen::Quaterniond ZTo(const Eigen::Vector3d& d, double spin = 0.0);

}  // namespace lander::worlds
