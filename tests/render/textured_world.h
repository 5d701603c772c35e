// a textured analytic scene with relief for stereo matching: a ground plane and boxes and
// ramps of several heights, every surface carrying seeded multi-scale noise with no specular
// highlight (which would differ between the two views). small and fast to build; the worlds/
// rubble presets are matched too (stereo_depth_test.cc).
#pragma once

#include <cstdint>

#include "sim/world_mjcf.h"

namespace lander::render {

sim::WorldMjcf TexturedReliefWorld(uint64_t seed);

// one textured plane through the origin, tilted by `slope` (rad) about y_W: the depth, and so
// the disparity, changes smoothly across the view, through every subpixel phase
sim::WorldMjcf TexturedSlopeWorld(uint64_t seed, double slope);

// the world the stereo accuracy test and benchmark look at, ~10 m below the camera
inline sim::WorldMjcf StereoTestWorld() { return TexturedReliefWorld(7); }

}  // namespace lander::render
