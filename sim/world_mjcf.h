#pragma once

#include <map>
#include <string>

namespace lander::sim {

// the part of a MuJoCo model that is the world: MJCF fragments spliced into the model next to
// the vehicle. the worlds module generates these; FlatWorld() is the analytic test world.
struct WorldMjcf {
  std::string assets;     // children of <asset>: textures, materials, meshes, hfields
  std::string worldbody;  // children of <worldbody>: static geoms and bodies, lights
  std::string contact;    // children of <contact>: body pairs excluded from collision
  // files the fragments name (file="..." of meshes, textures, hfields): bare name -> bytes.
  // they go into mujoco's virtual file system, so nothing needs to be on disk
  std::map<std::string, std::string> files;
};

// an infinite flat plane at z = 0 with a checker texture
WorldMjcf FlatWorld();

}  // namespace lander::sim
