#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "worlds/scene.h"

namespace lander::worlds {

// a bounded convex polytope as half-spaces n . x <= d, each stored as (n, d) with |n| = 1
using Planes = std::vector<Eigen::Vector4d>;

Planes BoxPlanes(const Eigen::Vector3d& half);

// the polytope's vertices (each meeting three planes, deduplicated), in the polytope's frame
std::vector<Eigen::Vector3d> PolytopeVertices(const Planes& planes);

// a rendered mesh of the polytope: each face a fan of triangles with its own vertex copies,
// texcoords planar on the face (metres / texture_period), so every face carries undistorted
// texture. mujoco collides it as the convex hull of these vertices, which is the polytope
MeshAsset PolytopeMesh(const std::string& name, const Planes& planes, double texture_period);

// the parameter interval [t_in, t_out] of the line p + t v inside the polytope; false if missed
bool ClipLine(const Planes& planes, const Eigen::Vector3d& p, const Eigen::Vector3d& v,
              double* t_in, double* t_out);

}  // namespace lander::worlds
