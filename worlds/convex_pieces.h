#pragma once

#include <Eigen/Core>
#include <vector>

#include "worlds/mesh_import.h"

namespace lander::worlds {

// a convex decomposition by a grid partition: the mesh's bounding box is cut into cubes of about
// cell metres, and each cube's piece is the convex hull of the surface clipped to the cube plus
// the cube's corners inside the solid (closed meshes) or the clipped surface thickened by
// `thickness` against its normals (open meshes). concave shapes keep their hollows to within
// the curvature inside one cube, so a ball dropped into a bowl reaches its bottom. returns one
// point set per piece (mujoco takes their hulls), each spanning three dimensions
std::vector<std::vector<Eigen::Vector3d>> ConvexPieces(const TriangleMesh& mesh, double cell,
                                                       double thickness);

// every edge shared by exactly two faces (vertices merged by position)
bool IsClosed(const TriangleMesh& mesh);

}  // namespace lander::worlds
