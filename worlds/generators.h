#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "worlds/layout.h"
#include "worlds/world_spec.h"

namespace lander::worlds {

// a building's footprint: where the generators heap its rubble
struct Footprint {
  Eigen::Vector2d centre;
  Eigen::Vector2d half;  // m, half sides along the building's own axes
  double yaw = 0;        // rad
};

// collapsed buildings: broken standing walls around pancaked roof slabs, tilted within the
// spec's range (the flat ones are the real landing sites)
std::vector<Footprint> AddBuildings(Layout& layout, const WorldSpec& spec);

// overturned cars, uprooted trees, standing and leaning poles, free-standing broken walls
void AddClutter(Layout& layout, const WorldSpec& spec);

// random convex pieces heaped at the buildings and in piles, and scattered; each dropped onto
// what is below it
void AddDebris(Layout& layout, const WorldSpec& spec, const std::vector<Footprint>& buildings);

}  // namespace lander::worlds
