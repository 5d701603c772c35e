#pragma once

#include <string>

#include "sim/world_mjcf.h"
#include "worlds/scene.h"

namespace lander::worlds {

// geom group of collision-only geoms (heightfields under imported terrain, convex pieces under
// imported objects): mujoco's viewer and renderer hide groups 3..5 by default
inline constexpr int kCollisionOnlyGroup = 3;

// the scene as mjcf fragments plus the files they name (textures, heightfields, big meshes).
// numbers are written in their shortest round-trip form, so the same scene gives the same bytes
sim::WorldMjcf ToWorldMjcf(const Scene& scene);

}  // namespace lander::worlds
