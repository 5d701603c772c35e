#pragma once

#include <Eigen/Core>
#include <vector>

namespace lander::mapping {

// an indexed triangle mesh in the world frame W, one colour and normal per vertex
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices_W;  // m
  std::vector<Eigen::Vector3d> normals_W;   // unit, pointing out of the surface (towards the
                                            // side the camera saw); empty if none
  std::vector<Eigen::Vector3f> colours;     // rgb in [0, 1], one per vertex
  std::vector<Eigen::Vector3i> triangles;   // vertex indices, counter-clockwise seen from outside
};

}  // namespace lander::mapping
