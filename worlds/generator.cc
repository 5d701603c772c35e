#include "worlds/generator.h"

#include <stdexcept>

#include "worlds/generators.h"
#include "worlds/ground.h"
#include "worlds/heaps.h"
#include "worlds/layout.h"
#include "worlds/materials.h"
#include "worlds/scene_mjcf.h"
#include "worlds/textures.h"

namespace lander::worlds {

namespace {

// everything but the textures and materials
void BuildGeometry(const WorldSpec& spec, Scene& scene, std::vector<Structure>* structures) {
  const Ground ground = MakeGround(spec);
  ground.AddTo(scene, "ground", materials::kGround, true);

  Layout layout(scene, ground, -0.5 * spec.size_x, 0.5 * spec.size_x, -0.5 * spec.size_y,
                0.5 * spec.size_y);
  // the launch pad stays empty of everything, debris included
  const double pad = spec.launch_pad_radius;
  layout.Reserve(Eigen::AlignedBox2d(Eigen::Vector2d(-pad, -pad), Eigen::Vector2d(pad, pad)), true);
  AddHeaps(layout, spec, PlanHeaps(spec));
  const std::vector<Footprint> buildings = AddBuildings(layout, spec);
  AddClutter(layout, spec);
  AddDebris(layout, spec, buildings);
  if (structures) *structures = layout.Structures();
}

void CheckSpec(const WorldSpec& spec) {
  if (const std::string error = spec.Validate(); !error.empty()) {
    throw std::invalid_argument("world spec: " + error);
  }
}

}  // namespace

Scene BuildScene(const WorldSpec& spec, std::vector<Structure>* structures) {
  CheckSpec(spec);
  Scene scene;
  AddStandardMaterials(scene, spec.seed, spec.texture_size, spec.texture_period);
  BuildGeometry(spec, scene, structures);
  return scene;
}

std::vector<Structure> GenerateStructures(const WorldSpec& spec) {
  CheckSpec(spec);
  Scene scene;
  scene.texture_period = spec.texture_period;
  std::vector<Structure> structures;
  BuildGeometry(spec, scene, &structures);
  return structures;
}

World Generate(const WorldSpec& spec) {
  World world;
  world.spec = spec;
  world.mjcf = ToWorldMjcf(BuildScene(spec, &world.structures));
  world.area = Eigen::AlignedBox2d(Eigen::Vector2d(-0.5 * spec.size_x, -0.5 * spec.size_y),
                                   Eigen::Vector2d(0.5 * spec.size_x, 0.5 * spec.size_y));
  return world;
}

}  // namespace lander::worlds
