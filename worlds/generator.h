#pragma once

#include <Eigen/Geometry>

#include "sim/world_mjcf.h"
#include "worlds/scene.h"
#include "worlds/world_spec.h"

namespace lander::worlds {

// a generated world: the mjcf the simulator takes, and what it was made from
struct World {
  WorldSpec spec;
  sim::WorldMjcf mjcf;
  Eigen::AlignedBox2d area;  // m, the extent of the ground in W (x, y)
};

// the scene of a spec: textures and materials, ground, buildings, clutter, then debris dropped
// onto all of it. throws std::invalid_argument naming the field of an invalid spec
Scene BuildScene(const WorldSpec& spec);

// BuildScene written as mjcf. same spec (seed included) ⇒ byte-identical fragments and files
World Generate(const WorldSpec& spec);

}  // namespace lander::worlds
