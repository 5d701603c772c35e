#include "autonomy/mapping/mesh_writer.h"

#include <assimp/material.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Exporter.hpp>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace lander::mapping {

namespace {

std::string Lowercase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// one mesh under the root node, one default material; the scene owns (and frees) it all
void Fill(const TriangleMesh& mesh, bool y_up, aiScene* scene) {
  auto* m = new aiMesh();
  scene->mMeshes = new aiMesh* [1] { m };
  scene->mNumMeshes = 1;
  scene->mMaterials = new aiMaterial* [1] { new aiMaterial() };
  scene->mNumMaterials = 1;
  scene->mRootNode = new aiNode("tsdf_mesh");
  scene->mRootNode->mMeshes = new unsigned int[1]{0};
  scene->mRootNode->mNumMeshes = 1;
  if (y_up) {
    // gltf is y-up: (x, y, z)_W -> (x, z, -y)
    scene->mRootNode->mTransformation =
        aiMatrix4x4(1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1);
  }

  const unsigned int n = static_cast<unsigned int>(mesh.vertices_W.size());
  m->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  m->mMaterialIndex = 0;
  m->mNumVertices = n;
  m->mVertices = new aiVector3D[n];
  for (unsigned int i = 0; i < n; ++i) {
    const Eigen::Vector3d& p = mesh.vertices_W[i];
    m->mVertices[i] =
        aiVector3D(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()));
  }
  if (mesh.normals_W.size() == n) {
    m->mNormals = new aiVector3D[n];
    for (unsigned int i = 0; i < n; ++i) {
      const Eigen::Vector3d& q = mesh.normals_W[i];
      m->mNormals[i] = aiVector3D(static_cast<float>(q.x()), static_cast<float>(q.y()),
                                  static_cast<float>(q.z()));
    }
  }
  if (mesh.colours.size() == n) {
    m->mColors[0] = new aiColor4D[n];
    for (unsigned int i = 0; i < n; ++i) {
      const Eigen::Vector3f& c = mesh.colours[i];
      m->mColors[0][i] = aiColor4D(c.x(), c.y(), c.z(), 1.0f);
    }
  }
  m->mNumFaces = static_cast<unsigned int>(mesh.triangles.size());
  m->mFaces = new aiFace[m->mNumFaces];
  for (unsigned int f = 0; f < m->mNumFaces; ++f) {
    m->mFaces[f].mNumIndices = 3;
    m->mFaces[f].mIndices = new unsigned int[3];
    for (int k = 0; k < 3; ++k) m->mFaces[f].mIndices[k] = mesh.triangles[f][k];
  }
}

MeshWriteResult Fail(MeshWriteStatus status, const std::string& path, const std::string& why) {
  return MeshWriteResult{status, path + ": " + why};
}

}  // namespace

const char* ToString(MeshWriteStatus status) {
  switch (status) {
    case MeshWriteStatus::kOk:
      return "ok";
    case MeshWriteStatus::kUnknownFormat:
      return "unknown format";
    case MeshWriteStatus::kInvalidMesh:
      return "invalid mesh";
    case MeshWriteStatus::kWriteFailed:
      return "write failed";
  }
  return "unknown";
}

MeshWriteResult WriteMesh(const TriangleMesh& mesh, const std::string& path) {
  const std::string extension = Lowercase(std::filesystem::path(path).extension().string());
  const char* format = extension == ".ply" ? "ply" : extension == ".glb" ? "glb2" : nullptr;
  if (format == nullptr) {
    return Fail(MeshWriteStatus::kUnknownFormat, path, "unknown mesh format (use .ply or .glb)");
  }
  if (mesh.vertices_W.empty() || mesh.triangles.empty()) {
    return Fail(MeshWriteStatus::kInvalidMesh, path, "the mesh has no triangles");
  }
  const int n = static_cast<int>(mesh.vertices_W.size());
  for (const Eigen::Vector3i& t : mesh.triangles) {
    if ((t.array() < 0).any() || (t.array() >= n).any()) {
      return Fail(MeshWriteStatus::kInvalidMesh, path, "a triangle indexes a missing vertex");
    }
  }

  aiScene scene;
  Fill(mesh, extension == ".glb", &scene);
  Assimp::Exporter exporter;
  const aiExportDataBlob* blob = exporter.ExportToBlob(&scene, format);
  if (blob == nullptr || blob->next != nullptr) {
    return Fail(MeshWriteStatus::kWriteFailed, path,
                std::string("assimp export failed: ") + exporter.GetErrorString());
  }

  // write beside the target and rename: readers never see a partial file
  const std::string partial = path + ".partial";
  {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    out.write(static_cast<const char*>(blob->data), static_cast<std::streamsize>(blob->size));
    out.close();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(partial, ignored);
      return Fail(MeshWriteStatus::kWriteFailed, path, "cannot write the file");
    }
  }
  std::error_code error;
  std::filesystem::rename(partial, path, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(partial, ignored);
    return Fail(MeshWriteStatus::kWriteFailed, path,
                "cannot rename into place: " + error.message());
  }
  return MeshWriteResult{};
}

}  // namespace lander::mapping
