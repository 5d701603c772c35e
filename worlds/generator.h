#pragma once

#include <Eigen/Geometry>

#include "sim/world_mjcf.h"
#include "worlds/scene.h"
#include "worlds/structure.h"
#include "worlds/world_spec.h"

namespace lander::worlds {

// a generated world: the mjcf the simulator takes, and what it was made from
struct World {
  WorldSpec spec;
  sim::WorldMjcf mjcf;
  Eigen::AlignedBox2d area;  // m, the extent of the ground in W (x, y)
  // every structure the generator placed (ground truth: never given to the vehicle); empty for
  // worlds around an imported mesh or from an mjcf file
  std::vector<Structure> structures;
};

// the scene of a spec: textures and materials, ground, heaps, buildings, clutter, then debris
// dropped onto all of it; the structures placed, when asked. throws std::invalid_argument naming
// the field of an invalid spec
Scene BuildScene(const WorldSpec& spec, std::vector<Structure>* structures = nullptr);

// the structures of a spec's world, without its textures or mjcf (what a scenario's target is
// checked against). same spec => the same structures as Generate's
std::vector<Structure> GenerateStructures(const WorldSpec& spec);

// BuildScene written as mjcf. same spec (seed included) ⇒ byte-identical fragments and files
World Generate(const WorldSpec& spec);

}  // namespace lander::worlds
