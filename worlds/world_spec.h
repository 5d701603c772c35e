#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace lander::worlds {

// how many buildings, heaps and pieces of clutter a world holds: a count >= 0 is that many;
// kScaleWithArea (every preset's) takes the matching density, per hectare, times the area,
// rounded. the presets' densities are the counts they were drawn with for the spec's default
// 60 m x 60 m area (kPresetHectares), where all of them find room: a bigger world is more of the
// same place (the shipped 30 m scenarios pin the counts they were tuned with)
inline constexpr int kScaleWithArea = -1;
inline constexpr double kPresetHectares = 0.36;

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
  int building_count = kScaleWithArea;
  // per ha (16.7: 6 in 60 m x 60 m); a building that finds no free place is left out
  double building_density = 6 / kPresetHectares;
  double building_size_min = 6.0;   // m, footprint side range
  double building_size_max = 14.0;  // m
  int slab_count_max = 3;           // pancaked slabs per building (1..slab_count_max)
  double slab_thickness = 0.25;     // m
  double slab_tilt_min_deg = 0.0;   // deg, slab tilt range: flat slabs are the real landing sites
  double slab_tilt_max_deg = 35.0;  // deg
  double flat_slab_fraction = 0.4;  // share of top slabs that lie flat (tilt_min)
  double wall_height_max = 4.0;     // m, tallest standing wall remain
  double wall_thickness = 0.3;      // m
  // m, crushed storeys: column stumps keep each pancaked slab about this far above what lies
  // below it (0: the slabs lie on each other and on the ground)
  double storey_height = 0.0;
  // pieces per 100 m^2 of a collapsed building's top slab, fallen onto it after it came to rest
  // (the rubble round the walls is debris_*)
  double slab_debris_density = 0.0;
  // share of the buildings still standing: a body up to a flat roof with parapets round its edge
  // and debris on it (the rest collapsed as above)
  double building_standing_fraction = 0.0;
  double roof_height_min = 4.0;       // m above the ground, range of a standing building's roof
  double roof_height_max = 7.0;       // m
  double parapet_height_min = 0.6;    // m above the roof, range of each side's parapet
  double parapet_height_max = 1.2;    // m
  double roof_debris_density = 20.0;  // pieces per 100 m^2 of roof

  // debris: random convex pieces settled onto what is below them
  double debris_density = 10.0;       // pieces per 100 m^2 of area
  double debris_size_min = 0.05;      // m, piece size range (longest side)
  double debris_size_max = 1.5;       // m
  double debris_clustering = 0.7;     // share of pieces heaped into piles (rest scattered)
  double debris_pile_density = 0.25;  // extra piles per 100 m^2 beside those at buildings
  double debris_pile_radius = 2.5;    // m, spread of a pile

  // large heaps (the debris_pile preset): a core of rubble in the ground, irregular lumps on a
  // cone, under slabs, blocks and fine debris dropped onto it. level patches a footprint wide
  // are the tops of the slabs that came to rest nearly level and stayed clear of the debris
  // that fell after them: pile_level_fraction and the densities set how rare they are
  // heaps (each placed away from the launch pad and the others; one that finds no place is left
  // out)
  int pile_count = kScaleWithArea;
  double pile_density = 0.0;         // per ha
  double pile_size_min = 12.0;       // m, heap diameter range
  double pile_size_max = 20.0;       // m
  double pile_height_min = 2.5;      // m, height of the finished heap above the street
  double pile_height_max = 5.0;      // m
  double pile_slab_density = 10.0;   // slabs per 100 m^2 of heap
  double pile_slab_size_min = 1.5;   // m, longest side of a slab
  double pile_slab_size_max = 4.0;   // m
  double pile_level_fraction = 0.5;  // share of the slabs that come to rest within 2 deg of level
  double pile_slab_tilt_min_deg = 5.0;   // deg, tilt range of the other slabs
  double pile_slab_tilt_max_deg = 40.0;  // deg
  double pile_block_density = 30.0;      // chipped blocks per 100 m^2 of heap
  double pile_block_size_min = 0.3;      // m, longest side of a block
  double pile_block_size_max = 1.2;      // m
  double pile_fine_density = 60.0;       // fine debris pieces per 100 m^2 of heap
  double pile_fine_size_min = 0.05;      // m, longest side of a fine piece
  double pile_fine_size_max = 0.3;       // m

  // other clutter
  int car_count = kScaleWithArea;            // cars, many overturned
  double car_density = 6 / kPresetHectares;  // per ha
  double car_overturned_fraction = 0.6;
  int tree_count = kScaleWithArea;                   // uprooted trees: trunk, root plate, canopy
  double tree_density = 8 / kPresetHectares;         // per ha
  int pole_count = kScaleWithArea;                   // standing or leaning poles
  double pole_density = 8 / kPresetHectares;         // per ha
  int broken_wall_count = kScaleWithArea;            // free-standing broken walls
  double broken_wall_density = 6 / kPresetHectares;  // per ha

  // surface texture: every surface carries a seeded noise pattern for stereo matching
  int texture_size = 512;       // px, side of each square texture
  double texture_period = 4.0;  // m, one texture repeat on the surface (texel = period / size)

  // the counts the generators place: the count, or the density times the area
  int buildings() const { return Scaled(building_count, building_density); }
  int piles() const { return Scaled(pile_count, pile_density); }
  int cars() const { return Scaled(car_count, car_density); }
  int trees() const { return Scaled(tree_count, tree_density); }
  int poles() const { return Scaled(pole_count, pole_density); }
  int broken_walls() const { return Scaled(broken_wall_count, broken_wall_density); }

  // "" when valid, else the first offending field and why, e.g. "size_x = -1: must be > 0"
  std::string Validate() const;

 private:
  int Scaled(int count, double per_hectare) const;
};

// what holding a world costs a run at its peak: the heightfield in the generator, the model and
// the renderer, and the ground truth's maps at the grader's cell. a fit to `lander run`'s peak
// resident memory on collapsed_block worlds (world_spec.cc); the spec's own Validate() refuses a
// world whose estimate exceeds kMaxWorldBytes
struct WorldFootprint {
  double ground_samples = 0;  // heightfield samples
  double truth_cells = 0;     // ground-truth map cells at kTruthCell
  double peak_bytes = 0;      // estimated peak resident memory of a run
};
WorldFootprint EstimateFootprint(const WorldSpec& spec);
// m, the grader's ground-truth cell (GroundTruthOptions::cell)
inline constexpr double kTruthCell = 0.05;
// bytes one episode may hold for its world: two episodes side by side fit a CI runner of 8 GB
inline constexpr double kMaxWorldBytes = 3.0e9;

// sets each count that scales with the area to what it is at the spec's present size, so that a
// later change of size keeps the counts (as a world tuned with them wants)
void PinCounts(WorldSpec& spec);

// named starting points. throws std::invalid_argument naming the unknown preset (did you mean)
WorldSpec Preset(const std::string& name);
std::vector<std::string> PresetNames();  // collapsed_block, rubble_field, flat_control, debris_pile

// applies "key=value" overrides (keys are the WorldSpec field names, e.g. "seed=3",
// "slab_tilt_max_deg=20"). throws std::invalid_argument naming the key: unknown keys get a
// did-you-mean, values that are not numbers of the field's type say so. the spec is validated
// once after all of them (a range may move in two steps), the error naming the offending field
void ApplyOverride(WorldSpec& spec, const std::string& key_value);
void ApplyOverrides(WorldSpec& spec, const std::vector<std::string>& key_values);
std::vector<std::string> OverrideKeys();  // every key ApplyOverride knows

}  // namespace lander::worlds
