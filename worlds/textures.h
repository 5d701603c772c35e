#pragma once

#include <cstdint>
#include <string>

#include "worlds/scene.h"

namespace lander::worlds {

enum class TextureStyle {
  kGrain,    // multi-scale noise: concrete, soil, paint under dust
  kSpeckle,  // grain with pebbles: rubble, gravel, asphalt
  kBlotch,   // soft leafy blobs: foliage
};

// a seeded, tileable grey-level noise texture as png bytes (size x size, one channel). its
// energy sits at 3..50 texels, so at the default 4 m period (0.8 cm texels) a 640x480 camera
// with a 60 deg field of view sees correspondences from 1 m up to beyond 10 m altitude
std::string NoiseTexturePng(uint64_t seed, const std::string& name, TextureStyle style, int size);

// the textures and materials every generated world uses (materials named in materials.h)
void AddStandardMaterials(Scene& scene, uint64_t seed, int texture_size, double texture_period);

}  // namespace lander::worlds
