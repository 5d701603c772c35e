#pragma once

#include <string>

#include "autonomy/mapping/triangle_mesh.h"

namespace lander::mapping {

enum class MeshWriteStatus {
  kOk,
  kUnknownFormat,  // the path ends neither in .ply nor in .glb
  kInvalidMesh,    // no triangles, or a triangle indexes a missing vertex
  kWriteFailed,    // assimp could not write the file (e.g. no such directory, no permission)
};
const char* ToString(MeshWriteStatus status);

struct MeshWriteResult {
  MeshWriteStatus status = MeshWriteStatus::kOk;
  std::string message;  // names the path and why, when not kOk

  bool ok() const { return status == MeshWriteStatus::kOk; }
};

// writes the mesh with assimp, the format by the extension: .ply (ascii, W as is, z up; assimp
// 5.2's binary ply exporter writes float colours under a uchar header, which no reader parses)
// or .glb (gltf 2 binary; the root node turns W's z-up into gltf's y-up, the vertices stay in
// W). the file is written beside the target and renamed onto it, so a failed write leaves no
// half-written file and an existing one untouched
MeshWriteResult WriteMesh(const TriangleMesh& mesh, const std::string& path);

}  // namespace lander::mapping
