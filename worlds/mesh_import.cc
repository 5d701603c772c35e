#include "worlds/mesh_import.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "core/validation.h"

namespace lander::worlds {
namespace {

[[noreturn]] void Fail(const std::string& what, const std::string& problem) {
  throw std::runtime_error(what + ": " + problem);
}

// the file must exist, be a regular file we can open, and not be absurdly large
void CheckReadable(const std::string& path, const MeshLoadOptions& options) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (error || !std::filesystem::exists(status))
    Fail(path, "cannot read the file: it does not exist");
  if (!std::filesystem::is_regular_file(status))
    Fail(path, "cannot read the file: not a regular file");
  const auto bytes = std::filesystem::file_size(path, error);
  if (error) Fail(path, "cannot read the file: " + error.message());
  if (bytes == 0) Fail(path, "the file is empty");
  if (static_cast<int64_t>(bytes) > options.max_file_bytes) {
    Fail(path, "the file is " + std::to_string(bytes) + " bytes, more than max_file_bytes");
  }
  std::ifstream probe(path, std::ios::binary);
  if (!probe) Fail(path, "cannot read the file: permission denied or unreadable");
}

void Collect(const aiScene* scene, const std::string& path, TriangleMesh& out) {
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    if (!mesh || !(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    if (mesh->mNumVertices > 0 && !mesh->mVertices)
      Fail(path, "mesh " + std::to_string(m) + " has no vertex buffer");
    const int base = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      out.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by a partial triangulation
      if (!face.mIndices)
        Fail(path, "mesh " + std::to_string(m) + " face " + std::to_string(f) + " has no indices");
      Eigen::Vector3i t;
      for (int k = 0; k < 3; ++k) {
        const unsigned index = face.mIndices[k];
        if (index >= mesh->mNumVertices) {
          Fail(path, "mesh " + std::to_string(m) + " face " + std::to_string(f) +
                         " refers to vertex " + std::to_string(index) + " of " +
                         std::to_string(mesh->mNumVertices));
        }
        t[k] = base + static_cast<int>(index);
      }
      out.faces.push_back(t);
    }
  }
}

}  // namespace

std::string MeshLoadOptions::Validate() const {
  if (!IsPositive(scale)) return FieldError("scale", scale, "must be > 0");
  if (!IsPositive(max_extent)) return FieldError("max_extent", max_extent, "must be > 0");
  if (max_triangles <= 0)
    return FieldError("max_triangles", static_cast<double>(max_triangles), "must be > 0");
  if (max_file_bytes <= 0)
    return FieldError("max_file_bytes", static_cast<double>(max_file_bytes), "must be > 0");
  return "";
}

void CheckMesh(const TriangleMesh& mesh, const std::string& what, const MeshLoadOptions& options) {
  if (mesh.faces.empty()) Fail(what, "no triangles (no faces in any mesh)");
  if (static_cast<int64_t>(mesh.faces.size()) > options.max_triangles) {
    Fail(what, std::to_string(mesh.faces.size()) + " triangles, more than max_triangles");
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(HUGE_VAL), hi = -lo;
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d& v = mesh.vertices[i];
    if (!v.allFinite()) {
      Fail(what, "vertex " + std::to_string(i) + " is not finite (NaN or Inf coordinates)");
    }
  }
  const int n = static_cast<int>(mesh.vertices.size());
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int index = mesh.faces[f][k];
      if (index < 0 || index >= n) {
        Fail(what, "face " + std::to_string(f) + " refers to vertex " + std::to_string(index) +
                       " of " + std::to_string(n));
      }
      lo = lo.cwiseMin(mesh.vertices[index]);
      hi = hi.cwiseMax(mesh.vertices[index]);
    }
  }
  const double extent = (hi - lo).maxCoeff();
  if (!(extent <= options.max_extent)) {
    Fail(what, "the mesh is " + std::to_string(extent) + " m across, more than max_extent (" +
                   std::to_string(options.max_extent) + " m): wrong units or a broken file");
  }
  if (!(extent > 1e-6)) Fail(what, "the mesh has no extent (all vertices coincide)");
}

TriangleMesh LoadMesh(const std::string& path, const MeshLoadOptions& options) {
  if (const std::string error = options.Validate(); !error.empty())
    Fail(path, "mesh options: " + error);
  CheckReadable(path, options);
  Assimp::Importer importer;
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = nullptr;
  try {
    scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                        aiProcess_SortByPType | aiProcess_PreTransformVertices |
                                        aiProcess_ValidateDataStructure);
  } catch (const std::exception& e) {
    Fail(path, std::string("assimp failed: ") + e.what());
  }
  if (!scene) {
    const std::string reason = importer.GetErrorString();
    if (reason.find("bad_alloc") != std::string::npos) {
      Fail(path, "the file claims more data than fits in memory (absurd size): " + reason);
    }
    Fail(path, "assimp cannot read it: " + reason);
  }
  if (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)
    Fail(path, "the file is incomplete (missing buffers or data)");
  if (scene->mNumMeshes == 0 || !scene->mMeshes)
    Fail(path, "no triangles (the file holds no mesh)");

  TriangleMesh mesh;
  Collect(scene, path, mesh);
  CheckMesh(mesh, path, options);
  for (Eigen::Vector3d& v : mesh.vertices) {
    if (options.y_up) v = Eigen::Vector3d(v.x(), -v.z(), v.y());  // +y up becomes +z up
    v *= options.scale;
  }
  CheckMesh(mesh, path, options);  // scale may make it absurd
  return mesh;
}

}  // namespace lander::worlds
