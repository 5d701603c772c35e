#pragma once

#include <string>
#include <utility>
#include <vector>

#include "worlds/scene.h"

namespace lander::worlds {

// the scene's static geoms grouped into bodies for mujoco 2.2.2's collision pass, which has no
// midphase: it tests every geom of the world body against every geom of each moving body in
// every step, and a bigger world made every step dearer. so the world body keeps only the
// ground's collision field, whose cost does not grow with its size; the visual-only geoms (the
// ground's tiles, an imported terrain's mesh) go into one static body that never collides, and
// every other geom into a static body per square of kChunkSide, which the broadphase's
// sweep-and-prune pairs with a moving body only when their boxes overlap. the broadphase would
// still pair the world with every static body and overlapping static bodies with each other, and
// loop over their geoms before finding them welded together; each such pair is excluded instead
struct StaticBody {
  std::string name;
  std::vector<int> geoms;  // indices into Scene::geoms
};

struct StaticLayout {
  std::vector<int> world_geoms;  // indices into Scene::geoms kept in the world body
  std::vector<StaticBody> bodies;
  std::vector<std::pair<std::string, std::string>> excludes;  // body pairs ("world" is body 0)
};

inline constexpr double kChunkSide = 16.0;  // m
inline constexpr const char* kVisualBody = "visual_only";

StaticLayout GroupStaticGeoms(const Scene& scene);

}  // namespace lander::worlds
