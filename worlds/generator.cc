#include "worlds/generator.h"

#include <stdexcept>

#include "worlds/generators.h"
#include "worlds/ground.h"
#include "worlds/layout.h"
#include "worlds/materials.h"
#include "worlds/scene_mjcf.h"
#include "worlds/textures.h"

namespace lander::worlds {

Scene BuildScene(const WorldSpec& spec) {
  if (const std::string error = spec.Validate(); !error.empty()) {
    throw std::invalid_argument("world spec: " + error);
  }
  Scene scene;
  AddStandardMaterials(scene, spec.seed, spec.texture_size, spec.texture_period);
  const Ground ground = MakeGround(spec);
  ground.AddTo(scene, "ground", materials::kGround, true);

  Layout layout(scene, ground, -0.5 * spec.size_x, 0.5 * spec.size_x, -0.5 * spec.size_y,
                0.5 * spec.size_y);
  // the launch pad stays empty of everything, debris included
  const double pad = spec.launch_pad_radius;
  layout.Reserve(Eigen::AlignedBox2d(Eigen::Vector2d(-pad, -pad), Eigen::Vector2d(pad, pad)), true);
  const std::vector<Footprint> buildings = AddBuildings(layout, spec);
  AddClutter(layout, spec);
  AddDebris(layout, spec, buildings);
  return scene;
}

World Generate(const WorldSpec& spec) {
  World world;
  world.spec = spec;
  world.mjcf = ToWorldMjcf(BuildScene(spec));
  world.area = Eigen::AlignedBox2d(Eigen::Vector2d(-0.5 * spec.size_x, -0.5 * spec.size_y),
                                   Eigen::Vector2d(0.5 * spec.size_x, 0.5 * spec.size_y));
  return world;
}

}  // namespace lander::worlds
