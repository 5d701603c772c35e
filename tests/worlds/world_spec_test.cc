#include "worlds/world_spec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "worlds/ground_truth.h"
#include "worlds/imported_mesh.h"
#include "worlds/mesh_import.h"

namespace lander::worlds {
namespace {

// the message of the invalid_argument the call throws ("" if it does not throw)
template <typename F>
std::string ErrorOf(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(WorldSpec, DefaultsAndPresetsAreValid) {
  EXPECT_EQ(WorldSpec{}.Validate(), "");
  for (const std::string& name : PresetNames()) EXPECT_EQ(Preset(name).Validate(), "") << name;
  EXPECT_EQ(GroundTruthOptions{}.Validate(), "");
  EXPECT_EQ(MeshLoadOptions{}.Validate(), "");
  EXPECT_EQ(MeshPlacement{}.Validate(), "");
}

TEST(WorldSpec, InvalidFieldsAreNamed) {
  WorldSpec s;
  s.size_x = -5;
  EXPECT_EQ(s.Validate().rfind("size_x", 0), 0u) << s.Validate();
  s = WorldSpec{};
  s.slab_tilt_max_deg = s.slab_tilt_min_deg - 1;
  EXPECT_EQ(s.Validate().rfind("slab_tilt_max_deg", 0), 0u) << s.Validate();
  s = WorldSpec{};
  s.debris_size_min = std::nan("");
  EXPECT_EQ(s.Validate().rfind("debris_size_min", 0), 0u) << s.Validate();
  s = WorldSpec{};
  s.car_count = -2;
  EXPECT_EQ(
      s.Validate().rfind("car_count = -2: must be -1 (car_density times the area) or in [0, ", 0),
      0u)
      << s.Validate();
  s = WorldSpec{};
  s.tree_density = -1;
  EXPECT_EQ(s.Validate().rfind("tree_density", 0), 0u) << s.Validate();
  s = WorldSpec{};
  s.size_x = s.size_y = 355;  // 210 buildings at 16.7 per hectare; 5041 at 400 are too many
  s.ground_cell = 1.0;
  EXPECT_EQ(s.Validate(), "");
  s.building_density = 400;
  EXPECT_EQ(s.Validate().rfind("building_density = 400: per hectare over 355 m x 355 m is 5041, "
                               "more than 5000: lower it or set building_count",
                               0),
            0u)
      << s.Validate();
  s = WorldSpec{};
  s.ground_cell = 1e-4;  // a heightfield of 3.6e11 samples: refused with what it would take
  EXPECT_EQ(s.Validate().rfind("size_x = 60: with size_y = 60 and ground_cell = 0.0001 the world "
                               "needs about ",
                               0),
            0u)
      << s.Validate();
  GroundTruthOptions g;
  g.safety.max_slope_deg = 95;
  EXPECT_EQ(g.Validate().rfind("safety.max_slope_deg", 0), 0u) << g.Validate();
}

TEST(WorldSpec, PresetsDiffer) {
  EXPECT_GT(Preset("rubble_field").debris_density, Preset("collapsed_block").debris_density);
  EXPECT_EQ(Preset("flat_control").buildings(), 0);
  const std::string error = ErrorOf([] { Preset("rubble_feild"); });
  EXPECT_NE(error.find("rubble_feild"), std::string::npos) << error;
  EXPECT_NE(error.find("did you mean rubble_field"), std::string::npos) << error;
}

// the presets give counts per hectare: their counts in the default 60 m x 60 m area, more of the
// same in a bigger one, and a count set outright is that count whatever the area
TEST(WorldSpec, PresetCountsScaleWithTheAreaUnlessSetOutright) {
  WorldSpec s = Preset("collapsed_block");
  EXPECT_EQ(s.buildings(), 6);
  EXPECT_EQ(s.cars(), 6);
  EXPECT_EQ(s.trees(), 8);
  EXPECT_EQ(s.poles(), 8);
  EXPECT_EQ(s.broken_walls(), 6);
  EXPECT_EQ(Preset("debris_pile").piles(), 2);
  s.size_x = s.size_y = 200;  // 11.1 times the area
  EXPECT_EQ(s.buildings(), 67);
  EXPECT_EQ(s.cars(), 67);
  EXPECT_EQ(s.trees(), 89);
  s.size_x = 30;  // 200 m x 30 m: 1.67 times
  EXPECT_EQ(s.poles(), 13);
  s.car_count = 4;
  EXPECT_EQ(s.cars(), 4);
  s.size_x = 300;
  EXPECT_EQ(s.cars(), 4);
  // pinned at 60 m x 60 m, the preset's counts stay put in a 30 m world
  WorldSpec pinned = Preset("collapsed_block");
  PinCounts(pinned);
  pinned.size_x = pinned.size_y = 30;
  EXPECT_EQ(pinned.buildings(), 6);
  EXPECT_EQ(pinned.trees(), 8);
  EXPECT_EQ(pinned.piles(), 0);
}

TEST(WorldSpec, OverridesSetFieldsByName) {
  WorldSpec s = Preset("collapsed_block");
  ApplyOverrides(s, {"seed=42", "building_count=3", "slab_tilt_max_deg=20.5", "size_x=40"});
  EXPECT_EQ(s.seed, 42u);
  EXPECT_EQ(s.building_count, 3);
  EXPECT_DOUBLE_EQ(s.slab_tilt_max_deg, 20.5);
  EXPECT_DOUBLE_EQ(s.size_x, 40.0);
  // a range may be moved in two steps that are only valid together
  ApplyOverrides(s, {"slab_tilt_min_deg=30", "slab_tilt_max_deg=40"});
  EXPECT_DOUBLE_EQ(s.slab_tilt_min_deg, 30.0);
  for (const std::string& key : OverrideKeys()) EXPECT_FALSE(key.empty());
}

TEST(WorldSpec, BadOverridesNameTheKey) {
  WorldSpec s;
  std::string error = ErrorOf([&] { ApplyOverride(s, "sise_x=10"); });
  EXPECT_NE(error.find("unknown world key 'sise_x'"), std::string::npos) << error;
  EXPECT_NE(error.find("did you mean size_x"), std::string::npos) << error;
  error = ErrorOf([&] { ApplyOverride(s, "car_count=two"); });
  EXPECT_NE(error.find("car_count"), std::string::npos) << error;
  EXPECT_NE(error.find("not an integer"), std::string::npos) << error;
  error = ErrorOf([&] { ApplyOverride(s, "building_count=2.5"); });
  EXPECT_NE(error.find("building_count"), std::string::npos) << error;
  error = ErrorOf([&] { ApplyOverride(s, "debris_density=-3"); });
  EXPECT_NE(error.find("debris_density"), std::string::npos) << error;
  error = ErrorOf([&] { ApplyOverride(s, "no_equals_sign"); });
  EXPECT_NE(error.find("key=value"), std::string::npos) << error;
  error = ErrorOf([&] { ApplyOverride(s, "zzzzzzzz=1"); });
  EXPECT_EQ(error.find("did you mean"), std::string::npos) << error;
}

}  // namespace
}  // namespace lander::worlds
