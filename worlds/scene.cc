#include "worlds/scene.h"

namespace lander::worlds {

const MeshAsset* Scene::FindMesh(const std::string& name) const {
  for (const MeshAsset& m : meshes) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

const HfieldAsset* Scene::FindHfield(const std::string& name) const {
  for (const HfieldAsset& h : hfields) {
    if (h.name == name) return &h;
  }
  return nullptr;
}

}  // namespace lander::worlds
