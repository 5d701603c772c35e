// "key=value" overrides of WorldSpec fields, for `lander world --set`.
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <variant>

#include "core/did_you_mean.h"
#include "worlds/world_spec.h"

namespace lander::worlds {
namespace {

using Field = std::variant<double WorldSpec::*, int WorldSpec::*, uint64_t WorldSpec::*>;

struct Key {
  const char* name;
  Field field;
};

// every field of WorldSpec, by its own name
const std::vector<Key>& Keys() {
  static const std::vector<Key> keys = {
      {"seed", &WorldSpec::seed},
      {"size_x", &WorldSpec::size_x},
      {"size_y", &WorldSpec::size_y},
      {"launch_pad_radius", &WorldSpec::launch_pad_radius},
      {"ground_cell", &WorldSpec::ground_cell},
      {"ground_roughness", &WorldSpec::ground_roughness},
      {"mound_density", &WorldSpec::mound_density},
      {"mound_height_max", &WorldSpec::mound_height_max},
      {"mound_radius_min", &WorldSpec::mound_radius_min},
      {"mound_radius_max", &WorldSpec::mound_radius_max},
      {"building_count", &WorldSpec::building_count},
      {"building_density", &WorldSpec::building_density},
      {"building_size_min", &WorldSpec::building_size_min},
      {"building_size_max", &WorldSpec::building_size_max},
      {"slab_count_max", &WorldSpec::slab_count_max},
      {"slab_thickness", &WorldSpec::slab_thickness},
      {"slab_tilt_min_deg", &WorldSpec::slab_tilt_min_deg},
      {"slab_tilt_max_deg", &WorldSpec::slab_tilt_max_deg},
      {"flat_slab_fraction", &WorldSpec::flat_slab_fraction},
      {"wall_height_max", &WorldSpec::wall_height_max},
      {"wall_thickness", &WorldSpec::wall_thickness},
      {"storey_height", &WorldSpec::storey_height},
      {"slab_debris_density", &WorldSpec::slab_debris_density},
      {"building_standing_fraction", &WorldSpec::building_standing_fraction},
      {"roof_height_min", &WorldSpec::roof_height_min},
      {"roof_height_max", &WorldSpec::roof_height_max},
      {"parapet_height_min", &WorldSpec::parapet_height_min},
      {"parapet_height_max", &WorldSpec::parapet_height_max},
      {"roof_debris_density", &WorldSpec::roof_debris_density},
      {"pile_count", &WorldSpec::pile_count},
      {"pile_density", &WorldSpec::pile_density},
      {"pile_size_min", &WorldSpec::pile_size_min},
      {"pile_size_max", &WorldSpec::pile_size_max},
      {"pile_height_min", &WorldSpec::pile_height_min},
      {"pile_height_max", &WorldSpec::pile_height_max},
      {"pile_slab_density", &WorldSpec::pile_slab_density},
      {"pile_slab_size_min", &WorldSpec::pile_slab_size_min},
      {"pile_slab_size_max", &WorldSpec::pile_slab_size_max},
      {"pile_level_fraction", &WorldSpec::pile_level_fraction},
      {"pile_slab_tilt_min_deg", &WorldSpec::pile_slab_tilt_min_deg},
      {"pile_slab_tilt_max_deg", &WorldSpec::pile_slab_tilt_max_deg},
      {"pile_block_density", &WorldSpec::pile_block_density},
      {"pile_block_size_min", &WorldSpec::pile_block_size_min},
      {"pile_block_size_max", &WorldSpec::pile_block_size_max},
      {"pile_fine_density", &WorldSpec::pile_fine_density},
      {"pile_fine_size_min", &WorldSpec::pile_fine_size_min},
      {"pile_fine_size_max", &WorldSpec::pile_fine_size_max},
      {"debris_density", &WorldSpec::debris_density},
      {"debris_size_min", &WorldSpec::debris_size_min},
      {"debris_size_max", &WorldSpec::debris_size_max},
      {"debris_clustering", &WorldSpec::debris_clustering},
      {"debris_pile_density", &WorldSpec::debris_pile_density},
      {"debris_pile_radius", &WorldSpec::debris_pile_radius},
      {"car_count", &WorldSpec::car_count},
      {"car_density", &WorldSpec::car_density},
      {"car_overturned_fraction", &WorldSpec::car_overturned_fraction},
      {"tree_count", &WorldSpec::tree_count},
      {"tree_density", &WorldSpec::tree_density},
      {"pole_count", &WorldSpec::pole_count},
      {"pole_density", &WorldSpec::pole_density},
      {"broken_wall_count", &WorldSpec::broken_wall_count},
      {"broken_wall_density", &WorldSpec::broken_wall_density},
      {"texture_size", &WorldSpec::texture_size},
      {"texture_period", &WorldSpec::texture_period},
  };
  return keys;
}

// the whole text must be one number of the field's type
template <typename T>
T Parse(const std::string& key, const std::string& text) {
  T value{};
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || text.empty()) {
    throw std::invalid_argument("--set " + key + "=" + text + ": '" + text + "' is not " +
                                (std::is_floating_point_v<T> ? "a number" : "an integer"));
  }
  return value;
}

// sets one field without validating the whole spec (a later override may fix a range)
void SetField(WorldSpec& spec, const std::string& key_value) {
  const size_t eq = key_value.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw std::invalid_argument("--set '" + key_value + "': expected key=value");
  }
  const std::string key = key_value.substr(0, eq);
  const std::string value = key_value.substr(eq + 1);
  for (const Key& k : Keys()) {
    if (key != k.name) continue;
    std::visit(
        [&](auto member) {
          using T = std::remove_reference_t<decltype(spec.*member)>;
          spec.*member = Parse<T>(key, value);
        },
        k.field);
    return;
  }
  std::vector<std::string> names;
  for (const Key& k : Keys()) names.push_back(k.name);
  const std::string guess = DidYouMean(key, names);
  throw std::invalid_argument("--set " + key_value + ": unknown world key '" + key + "'" +
                              (guess.empty() ? "" : " (did you mean " + guess + "?)"));
}

void ThrowIfInvalid(const WorldSpec& spec) {
  if (const std::string error = spec.Validate(); !error.empty()) {
    throw std::invalid_argument("--set: " + error);
  }
}

}  // namespace

std::vector<std::string> OverrideKeys() {
  std::vector<std::string> names;
  for (const Key& k : Keys()) names.push_back(k.name);
  return names;
}

void ApplyOverride(WorldSpec& spec, const std::string& key_value) {
  SetField(spec, key_value);
  ThrowIfInvalid(spec);
}

void ApplyOverrides(WorldSpec& spec, const std::vector<std::string>& key_values) {
  for (const std::string& kv : key_values) SetField(spec, kv);
  ThrowIfInvalid(spec);
}

}  // namespace lander::worlds
