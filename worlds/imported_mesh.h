#pragma once

#include <Eigen/Geometry>
#include <string>

#include "worlds/generator.h"
#include "worlds/mesh_import.h"
#include "worlds/scene.h"

namespace lander::worlds {

// where and how an imported mesh goes into a world
struct MeshPlacement {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m, W position of the mesh's origin
  double yaw = 0.0;                                    // rad, turn about z
  double terrain_cell = 0.1;      // m, heightfield spacing of terrain collision
  double piece_size = 0.25;       // m, cube side of an object's convex decomposition
  double piece_thickness = 0.05;  // m, thickness given to open surfaces' pieces

  std::string Validate() const;
};

// the mesh as terrain: rendered as the mesh itself, colliding as a heightfield rasterised from
// its top surface (the highest triangle over each sample; holes take the lowest height).
// returns the heightfield's area
Eigen::AlignedBox2d AddTerrainMesh(Scene& scene, const TriangleMesh& mesh, const std::string& name,
                                   const MeshPlacement& placement);

// the mesh as an object: rendered as the mesh, colliding as convex pieces (ConvexPieces)
void AddObjectMesh(Scene& scene, const TriangleMesh& mesh, const std::string& name,
                   const MeshPlacement& placement);

// a world around one imported mesh (`lander world --mesh FILE`): the standard materials, a flat
// textured ground of the spec's size, and the mesh as terrain or as an object on it
World WorldAroundMesh(const TriangleMesh& mesh, bool as_terrain, const MeshPlacement& placement,
                      const WorldSpec& spec);

}  // namespace lander::worlds
