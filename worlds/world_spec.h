#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace lander::worlds {

// what a procedural rubble world contains. the area is centred on the world origin, which is the
// launch point on the ground; a clear flat pad is kept around it. same spec ⇒ same world bytes.
struct WorldSpec {
  uint64_t seed = 0;  // every random draw derives from it (RandomStream per part of the world)

  // area and ground
  double size_x = 60.0;            // m, extent along x (east), centred on the origin
  double size_y = 60.0;            // m, extent along y (north), centred on the origin
  double launch_pad_radius = 3.0;  // m, flat and empty around the origin
  double ground_cell = 0.1;        // m, heightfield sample spacing
  double ground_roughness = 0.01;  // m, amplitude of the fine ground noise
  double mound_density = 1.0;      // rubble mounds per 100 m^2 of ground
  double mound_height_max = 1.2;   // m, tallest mound
  double mound_radius_min = 1.0;   // m, mound footprint radius range
  double mound_radius_max = 4.0;   // m

  // collapsed buildings: broken standing walls around pancaked roof slabs
  int building_count = 6;
  double building_size_min = 6.0;   // m, footprint side range
  double building_size_max = 14.0;  // m
  int slab_count_max = 3;           // pancaked slabs per building (1..slab_count_max)
  double slab_thickness = 0.25;     // m
  double slab_tilt_min_deg = 0.0;   // deg, slab tilt range: flat slabs are the real landing sites
  double slab_tilt_max_deg = 35.0;  // deg
  double flat_slab_fraction = 0.4;  // share of top slabs that lie flat (tilt_min)
  double wall_height_max = 4.0;     // m, tallest standing wall remain
  double wall_thickness = 0.3;      // m

  // debris: random convex pieces settled onto what is below them
  double debris_density = 10.0;       // pieces per 100 m^2 of area
  double debris_size_min = 0.05;      // m, piece size range (longest side)
  double debris_size_max = 1.5;       // m
  double debris_clustering = 0.7;     // share of pieces heaped into piles (rest scattered)
  double debris_pile_density = 0.25;  // extra piles per 100 m^2 beside those at buildings
  double debris_pile_radius = 2.5;    // m, spread of a pile

  // other clutter
  int car_count = 6;  // cars, many overturned
  double car_overturned_fraction = 0.6;
  int tree_count = 8;         // uprooted trees: trunk, root plate, canopy
  int pole_count = 8;         // standing or leaning poles
  int broken_wall_count = 6;  // free-standing broken walls

  // surface texture: every surface carries a seeded noise pattern for stereo matching
  int texture_size = 512;       // px, side of each square texture
  double texture_period = 4.0;  // m, one texture repeat on the surface (texel = period / size)

  // "" when valid, else the first offending field and why, e.g. "size_x = -1: must be > 0"
  std::string Validate() const;
};

// named starting points. throws std::invalid_argument naming the unknown preset (did you mean)
WorldSpec Preset(const std::string& name);
std::vector<std::string> PresetNames();  // collapsed_block, rubble_field, flat_control

// applies "key=value" overrides (keys are the WorldSpec field names, e.g. "seed=3",
// "slab_tilt_max_deg=20"). throws std::invalid_argument naming the key: unknown keys get a
// did-you-mean, values that are not numbers of the field's type say so. the spec is validated
// once after all of them (a range may move in two steps), the error naming the offending field
void ApplyOverride(WorldSpec& spec, const std::string& key_value);
void ApplyOverrides(WorldSpec& spec, const std::vector<std::string>& key_values);
std::vector<std::string> OverrideKeys();  // every key ApplyOverride knows

}  // namespace lander::worlds
