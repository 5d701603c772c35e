#include "worlds/world_spec.h"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "core/did_you_mean.h"
#include "core/validation.h"

namespace lander::worlds {
namespace {

std::string Range(const char* min_name, double min, const char* max_name, double max,
                  double lowest) {
  if (!std::isfinite(min) || min < lowest) {
    return FieldError(min_name, min, "must be >= " + std::to_string(lowest));
  }
  if (!std::isfinite(max) || max < min) return FieldError(max_name, max, "must be >= the minimum");
  return "";
}

std::string Fraction(const char* name, double x) {
  if (!std::isfinite(x) || x < 0.0 || x > 1.0) return FieldError(name, x, "must be in [0, 1]");
  return "";
}

// a count field and its density: the count -1 (the density times the area) or in [0, max], the
// density in [0, max_density] per hectare, and what it scales to at most max
std::string ScaledCount(const WorldSpec& w, const char* name, int n, const char* density_name,
                        double density, int scaled, int max, double max_density) {
  if (n < kScaleWithArea || n > max) {
    return FieldError(name, n,
                      "must be -1 (" + std::string(density_name) + " times the area) or in [0, " +
                          std::to_string(max) + "]");
  }
  if (!IsNonNegative(density) || density > max_density) {
    std::ostringstream rule;
    rule << "must be in [0, " << max_density << "] per hectare";
    return FieldError(density_name, density, rule.str());
  }
  if (n == kScaleWithArea && scaled > max) {
    std::ostringstream why;
    why << "per hectare over " << w.size_x << " m x " << w.size_y << " m is " << scaled
        << ", more than " << max << ": lower it or set " << name;
    return FieldError(density_name, density, why.str());
  }
  return "";
}

// a range min..max, each in [lo, hi] of the unit, min <= max: "" or the message with the unit
std::string UnitRange(const char* min_name, double min, const char* max_name, double max, double lo,
                      double hi, const char* unit) {
  std::ostringstream rule;
  rule << "must be in [" << lo << ", " << hi << "] " << unit;
  if (!std::isfinite(min) || min < lo || min > hi) return FieldError(min_name, min, rule.str());
  if (!std::isfinite(max) || max < lo || max > hi) return FieldError(max_name, max, rule.str());
  if (max < min) return FieldError(max_name, max, std::string("must be >= ") + min_name);
  return "";
}

// the heaps' fields: each range in its unit, and the largest heap must fit the area beside the
// launch pad
std::string ValidatePiles(const WorldSpec& w) {
  if (std::string e = ScaledCount(w, "pile_count", w.pile_count, "pile_density", w.pile_density,
                                  w.piles(), 200, 100.0);
      !e.empty()) {
    return e;
  }
  if (std::string e = UnitRange("pile_size_min", w.pile_size_min, "pile_size_max", w.pile_size_max,
                                2.0, 100.0, "m");
      !e.empty()) {
    return e;
  }
  if (w.piles() > 0 &&
      w.pile_size_max + 2.0 * w.launch_pad_radius + 4.0 > std::min(w.size_x, w.size_y)) {
    return FieldError("pile_size_max", w.pile_size_max,
                      "m, must leave the launch pad and 2 m round a heap inside the area (<= the "
                      "area's side - 2 launch_pad_radius - 4 m)");
  }
  if (std::string e = UnitRange("pile_height_min", w.pile_height_min, "pile_height_max",
                                w.pile_height_max, 0.1, 20.0, "m");
      !e.empty()) {
    return e;
  }
  const std::pair<const char*, double> densities[] = {{"pile_slab_density", w.pile_slab_density},
                                                      {"pile_block_density", w.pile_block_density},
                                                      {"pile_fine_density", w.pile_fine_density}};
  for (const auto& [name, density] : densities) {
    if (!IsNonNegative(density) || density > 1000.0) {
      return FieldError(name, density, "must be in [0, 1000] per 100 m^2");
    }
  }
  if (std::string e = UnitRange("pile_slab_size_min", w.pile_slab_size_min, "pile_slab_size_max",
                                w.pile_slab_size_max, 0.2, 10.0, "m");
      !e.empty()) {
    return e;
  }
  if (std::string e = Fraction("pile_level_fraction", w.pile_level_fraction); !e.empty()) return e;
  if (std::string e =
          UnitRange("pile_slab_tilt_min_deg", w.pile_slab_tilt_min_deg, "pile_slab_tilt_max_deg",
                    w.pile_slab_tilt_max_deg, 0.0, 80.0, "deg");
      !e.empty()) {
    return e;
  }
  if (std::string e = UnitRange("pile_block_size_min", w.pile_block_size_min, "pile_block_size_max",
                                w.pile_block_size_max, 0.05, 5.0, "m");
      !e.empty()) {
    return e;
  }
  if (std::string e = UnitRange("pile_fine_size_min", w.pile_fine_size_min, "pile_fine_size_max",
                                w.pile_fine_size_max, 0.02, 2.0, "m");
      !e.empty()) {
    return e;
  }
  return "";
}

// the footprint, fitted to the peak resident memory of `lander run
// scenarios/collapsed_block_sim.yaml --set success.time_limit=3` on square worlds: 381 MB (30 m
// at 0.2 m), 506 MB (60 m at 0.1 m), 593 MB (100 m at 0.25 m), 763 MB (100 m at 0.1 m) and
// 1.92 GB (200 m at 0.1 m), each within 2 %. a sample costs most in the renderer (two
// flat-shaded triangles, six vertices with their normals), a ground-truth cell in its maps and
// their temporaries; the rest is the vehicle, the autonomy and the textures
constexpr double kBaseBytes = 360e6;
constexpr double kBytesPerSample = 200.0;
constexpr double kBytesPerTruthCell = 50.0;

}  // namespace

WorldFootprint EstimateFootprint(const WorldSpec& spec) {
  WorldFootprint f;
  f.ground_samples = (std::ceil(spec.size_x / spec.ground_cell) + 1) *
                     (std::ceil(spec.size_y / spec.ground_cell) + 1);
  f.truth_cells = std::ceil(spec.size_x / kTruthCell) * std::ceil(spec.size_y / kTruthCell);
  f.peak_bytes =
      kBaseBytes + kBytesPerSample * f.ground_samples + kBytesPerTruthCell * f.truth_cells;
  return f;
}

std::string WorldSpec::Validate() const {
  // absurd areas would exhaust memory in the heightfield and the ground-truth maps
  if (!IsPositive(size_x) || size_x > 1000.0)
    return FieldError("size_x", size_x, "must be in (0, 1000]");
  if (!IsPositive(size_y) || size_y > 1000.0)
    return FieldError("size_y", size_y, "must be in (0, 1000]");
  if (!IsNonNegative(launch_pad_radius) || 2.0 * launch_pad_radius > std::min(size_x, size_y)) {
    return FieldError("launch_pad_radius", launch_pad_radius, "must be >= 0 and fit the area");
  }
  if (!IsPositive(ground_cell) || ground_cell > 0.25 * std::min(size_x, size_y)) {
    return FieldError("ground_cell", ground_cell, "must be > 0 and at most a quarter of the area");
  }
  if (const WorldFootprint f = EstimateFootprint(*this); f.peak_bytes > kMaxWorldBytes) {
    std::ostringstream out;
    out << "size_x = " << size_x << ": with size_y = " << size_y
        << " and ground_cell = " << ground_cell << " the world needs about " << std::fixed
        << std::setprecision(1) << f.peak_bytes / 1e9 << " GB at its peak ("
        << static_cast<long long>(f.ground_samples) << " ground samples, "
        << static_cast<long long>(f.truth_cells) << " ground-truth cells), more than the "
        << std::defaultfloat << kMaxWorldBytes / 1e9
        << " GB a world may take: shrink size_x or size_y, or raise ground_cell";
    return out.str();
  }
  if (!IsNonNegative(ground_roughness) || ground_roughness > 1.0) {
    return FieldError("ground_roughness", ground_roughness, "must be in [0, 1]");
  }
  if (!IsNonNegative(mound_density) || mound_density > 100.0) {
    return FieldError("mound_density", mound_density, "must be in [0, 100]");
  }
  if (!IsNonNegative(mound_height_max) || mound_height_max > 20.0) {
    return FieldError("mound_height_max", mound_height_max, "must be in [0, 20]");
  }
  if (!IsPositive(mound_radius_min))
    return FieldError("mound_radius_min", mound_radius_min, "must be > 0");
  if (std::string e =
          Range("mound_radius_min", mound_radius_min, "mound_radius_max", mound_radius_max, 0.0);
      !e.empty()) {
    return e;
  }
  if (std::string e = ScaledCount(*this, "building_count", building_count, "building_density",
                                  building_density, buildings(), 5000, 400.0);
      !e.empty()) {
    return e;
  }
  if (!IsPositive(building_size_min)) {
    return FieldError("building_size_min", building_size_min, "must be > 0");
  }
  if (std::string e = Range("building_size_min", building_size_min, "building_size_max",
                            building_size_max, 1.0);
      !e.empty()) {
    return e;
  }
  if (buildings() > 0 && building_size_max > 0.5 * std::min(size_x, size_y)) {
    return FieldError("building_size_max", building_size_max, "must be <= half the area's side");
  }
  if (slab_count_max < 1 || slab_count_max > 8) {
    return FieldError("slab_count_max", slab_count_max, "must be in [1, 8]");
  }
  if (!IsPositive(slab_thickness) || slab_thickness > 2.0) {
    return FieldError("slab_thickness", slab_thickness, "must be in (0, 2]");
  }
  if (std::string e = Range("slab_tilt_min_deg", slab_tilt_min_deg, "slab_tilt_max_deg",
                            slab_tilt_max_deg, 0.0);
      !e.empty()) {
    return e;
  }
  if (slab_tilt_max_deg > 80.0)
    return FieldError("slab_tilt_max_deg", slab_tilt_max_deg, "must be <= 80 deg");
  if (std::string e = Fraction("flat_slab_fraction", flat_slab_fraction); !e.empty()) return e;
  if (!IsPositive(wall_height_max) || wall_height_max > 30.0) {
    return FieldError("wall_height_max", wall_height_max, "must be in (0, 30]");
  }
  if (!IsPositive(wall_thickness) || wall_thickness > 2.0) {
    return FieldError("wall_thickness", wall_thickness, "must be in (0, 2]");
  }
  if (!IsNonNegative(storey_height) || storey_height > 5.0) {
    return FieldError("storey_height", storey_height, "must be in [0, 5] m");
  }
  if (!IsNonNegative(slab_debris_density) || slab_debris_density > 500.0) {
    return FieldError("slab_debris_density", slab_debris_density,
                      "must be in [0, 500] per 100 m^2");
  }
  if (std::string e = Fraction("building_standing_fraction", building_standing_fraction);
      !e.empty()) {
    return e;
  }
  if (std::string e = UnitRange("roof_height_min", roof_height_min, "roof_height_max",
                                roof_height_max, 1.0, 50.0, "m");
      !e.empty()) {
    return e;
  }
  if (std::string e = UnitRange("parapet_height_min", parapet_height_min, "parapet_height_max",
                                parapet_height_max, 0.0, 5.0, "m");
      !e.empty()) {
    return e;
  }
  if (!IsNonNegative(roof_debris_density) || roof_debris_density > 500.0) {
    return FieldError("roof_debris_density", roof_debris_density,
                      "must be in [0, 500] per 100 m^2");
  }
  if (std::string e = ValidatePiles(*this); !e.empty()) return e;
  if (!IsNonNegative(debris_density) || debris_density > 500.0) {
    return FieldError("debris_density", debris_density, "must be in [0, 500]");
  }
  if (std::string e =
          Range("debris_size_min", debris_size_min, "debris_size_max", debris_size_max, 0.02);
      !e.empty()) {
    return e;
  }
  if (debris_size_max > 5.0) return FieldError("debris_size_max", debris_size_max, "must be <= 5");
  if (std::string e = Fraction("debris_clustering", debris_clustering); !e.empty()) return e;
  if (!IsNonNegative(debris_pile_density) || debris_pile_density > 10.0) {
    return FieldError("debris_pile_density", debris_pile_density, "must be in [0, 10]");
  }
  if (!IsPositive(debris_pile_radius) || debris_pile_radius > 50.0) {
    return FieldError("debris_pile_radius", debris_pile_radius, "must be in (0, 50]");
  }
  if (std::string e = ScaledCount(*this, "car_count", car_count, "car_density", car_density, cars(),
                                  20000, 1000.0);
      !e.empty()) {
    return e;
  }
  if (std::string e = Fraction("car_overturned_fraction", car_overturned_fraction); !e.empty()) {
    return e;
  }
  if (std::string e = ScaledCount(*this, "tree_count", tree_count, "tree_density", tree_density,
                                  trees(), 20000, 1000.0);
      !e.empty()) {
    return e;
  }
  if (std::string e = ScaledCount(*this, "pole_count", pole_count, "pole_density", pole_density,
                                  poles(), 20000, 1000.0);
      !e.empty()) {
    return e;
  }
  if (std::string e =
          ScaledCount(*this, "broken_wall_count", broken_wall_count, "broken_wall_density",
                      broken_wall_density, broken_walls(), 20000, 1000.0);
      !e.empty()) {
    return e;
  }
  if (texture_size < 16 || texture_size > 4096) {
    return FieldError("texture_size", texture_size, "must be in [16, 4096]");
  }
  if (!IsPositive(texture_period) || texture_period > 100.0) {
    return FieldError("texture_period", texture_period, "must be in (0, 100]");
  }
  return "";
}

int WorldSpec::Scaled(int count, double per_hectare) const {
  if (count != kScaleWithArea) return count;
  const double n = per_hectare * size_x * size_y / 1e4;
  // a count beyond any cap stays beyond it for Validate to name, without overflowing an int
  return std::isfinite(n) && n < 1e9 ? static_cast<int>(std::lround(n)) : 1000000000;
}

void PinCounts(WorldSpec& spec) {
  spec.building_count = spec.buildings();
  spec.pile_count = spec.piles();
  spec.car_count = spec.cars();
  spec.tree_count = spec.trees();
  spec.pole_count = spec.poles();
  spec.broken_wall_count = spec.broken_walls();
}

std::vector<std::string> PresetNames() {
  return {"collapsed_block", "rubble_field", "flat_control", "debris_pile"};
}

WorldSpec Preset(const std::string& name) {
  WorldSpec s;  // the defaults are the collapsed city block
  if (name == "collapsed_block") return s;
  if (name == "rubble_field") {
    // dense debris everywhere, steep slabs: few safe spots
    s.building_density = 3 / kPresetHectares;
    s.slab_tilt_min_deg = 5.0;
    s.slab_tilt_max_deg = 40.0;
    s.flat_slab_fraction = 0.15;
    s.mound_density = 3.0;
    s.mound_height_max = 1.8;
    s.debris_density = 60.0;
    s.debris_clustering = 0.5;
    s.debris_pile_density = 0.6;
    s.car_density = 4 / kPresetHectares;
    s.tree_density = 5 / kPresetHectares;
    s.pole_density = 6 / kPresetHectares;
    s.broken_wall_density = 10 / kPresetHectares;
    return s;
  }
  if (name == "flat_control") {
    // mostly flat open ground with a little clutter: a sanity world
    s.building_density = 0.0;
    s.mound_density = 0.0;
    s.ground_roughness = 0.005;
    s.debris_density = 0.5;
    s.debris_clustering = 0.0;
    s.debris_pile_density = 0.0;
    s.debris_size_max = 0.5;
    s.car_density = 2 / kPresetHectares;
    s.car_overturned_fraction = 0.0;
    s.tree_density = 2 / kPresetHectares;
    s.pole_density = 2 / kPresetHectares;
    s.broken_wall_density = 0.0;
    return s;
  }
  if (name == "debris_pile") {
    // two large heaps of slabs, blocks and fine debris on an open street with a little clutter:
    // level patches a footprint wide are rare on the heaps (2 % to 15 % of a heap's ground
    // truth 0.5 m or more above the street is safe for the vehicle's footprint; worlds test
    // DebrisPile.LevelPatchesOnTheHeapsAreRare)
    s.building_density = 0.0;
    s.mound_density = 0.3;
    s.mound_height_max = 0.6;
    s.pile_density = 2 / kPresetHectares;
    s.debris_density = 3.0;
    s.debris_clustering = 0.0;
    s.debris_pile_density = 0.0;
    s.debris_size_max = 0.8;
    s.car_density = 3 / kPresetHectares;
    s.tree_density = 3 / kPresetHectares;
    s.pole_density = 4 / kPresetHectares;
    s.broken_wall_density = 3 / kPresetHectares;
    return s;
  }
  const std::vector<std::string> names = PresetNames();
  const std::string guess = DidYouMean(name, names);
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown world preset '" + name + "'" +
                              (guess.empty() ? "" : " (did you mean " + guess + "?)") +
                              "; presets: " + list);
}

}  // namespace lander::worlds
