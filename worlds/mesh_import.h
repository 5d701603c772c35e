#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace lander::worlds {

// a triangle soup in metres, in W's axes (z up)
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> faces;  // counter-clockwise seen from outside
};

struct MeshLoadOptions {
  double scale = 1.0;  // metres per file unit
  bool y_up = false;   // the data comes +y up (many obj files, assimp's 3ds reader): turn it to +z
  double max_extent = 5000.0;  // m, a larger mesh is taken for a broken file
  int64_t max_triangles = 10'000'000;
  int64_t max_file_bytes = int64_t{1} << 30;  // 1 GiB

  std::string Validate() const;
};

// reads any format assimp reads (obj, ply, stl, gltf/glb, 3ds, collada, fbx, ...): every mesh of
// the file with its node transforms applied, triangulated, points and lines dropped. a broken or
// hostile file (unreadable, no faces, non-finite vertices, out-of-range indices, missing buffers,
// absurd size) throws one std::runtime_error "<path>: <problem>", never crashes
TriangleMesh LoadMesh(const std::string& path, const MeshLoadOptions& options = {});

// the same checks on a mesh built in memory; throws std::runtime_error "<what>: <problem>"
void CheckMesh(const TriangleMesh& mesh, const std::string& what, const MeshLoadOptions& options);

}  // namespace lander::worlds
