// the operator's designated structure (mission.trigger.target) and the on-structure criterion:
// resolved from the world's ground truth when the scenario is loaded, every bad designation one
// diagnostic at its key
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "app/scenario/structure_target.h"
#include "tests/scenario/scenario_test_util.h"
#include "worlds/generator.h"

namespace lander::scenario {
namespace {

using ::testing::HasSubstr;

// a small collapsed block: 3 buildings, nothing else but free piles
const std::string kWorld =
    "world:\n  preset: collapsed_block\n  seed: 4\n  size_x: 40\n  size_y: 40\n"
    "  ground_cell: 0.25\n  building_count: 3\n";

TEST(StructureTarget, TheNthBuildingFromTheLaunchPointIsResolvedIntoCentreAndRadius) {
  const LoadResult r = LoadScenarioText(
      kWorld +
          "mission:\n  trigger:\n    target:\n      kind: building\n      index: 1\n"
          "success:\n  on_target: true\n",
      "s.yaml");
  ASSERT_TRUE(r.ok()) << All(r);
  ASSERT_TRUE(r.scenario->planned && r.scenario->planned->target);
  const StructureTarget& t = *r.scenario->planned->target;
  // the second nearest building of the same world, by its centre's distance from the origin
  std::vector<worlds::Structure> buildings;
  for (const worlds::Structure& s : worlds::GenerateStructures(r.scenario->world.spec)) {
    if (s.kind == worlds::StructureKind::kBuilding) buildings.push_back(s);
  }
  ASSERT_EQ(buildings.size(), 3u);
  std::stable_sort(buildings.begin(), buildings.end(),
                   [](const auto& a, const auto& b) { return a.centre.norm() < b.centre.norm(); });
  EXPECT_EQ(t.structure_id, buildings[1].id);
  EXPECT_EQ(t.centre_W, buildings[1].centre);
  EXPECT_EQ(t.radius, buildings[1].radius);
  EXPECT_TRUE(r.scenario->success.on_target);
  EXPECT_EQ(r.scenario->success.min_height_above_ground_m, 0.5);
}

// a building by a point instead of its rank from the launch point: the one nearest the point
// (the least gap to its footprint), a building even where a car or a pile is nearer
TEST(StructureTarget, TheBuildingNearestAPoint) {
  for (const Eigen::Vector2d& point : {Eigen::Vector2d(15, -15), Eigen::Vector2d(-18, 12)}) {
    const LoadResult r =
        LoadScenarioText(kWorld + "mission:\n  trigger:\n    target: {kind: building, nearest: [" +
                             std::to_string(point.x()) + ", " + std::to_string(point.y()) + "]}\n",
                         "s.yaml");
    ASSERT_TRUE(r.ok()) << All(r);
    double best = HUGE_VAL;
    int id = -1;
    for (const worlds::Structure& s : worlds::GenerateStructures(r.scenario->world.spec)) {
      if (s.kind != worlds::StructureKind::kBuilding) continue;
      const double d = s.DistanceTo(point);
      if (d < best) best = d, id = s.id;
    }
    ASSERT_GE(id, 0);
    EXPECT_EQ(r.scenario->planned->target->structure_id, id) << point.transpose();
  }
}

TEST(StructureTarget, ThePileNearestAPoint) {
  const LoadResult r = LoadScenarioText(
      "world:\n  preset: debris_pile\n  seed: 2\n"
      "mission:\n  trigger:\n    target: {kind: pile, nearest: [30, 30]}\n",
      "s.yaml");
  ASSERT_TRUE(r.ok()) << All(r);
  const StructureTarget& t = *r.scenario->planned->target;
  double best = HUGE_VAL;
  int id = -1;
  for (const worlds::Structure& s : worlds::GenerateStructures(r.scenario->world.spec)) {
    if (s.kind != worlds::StructureKind::kPile) continue;
    const double d = s.DistanceTo({30, 30});
    if (d < best) best = d, id = s.id;
  }
  EXPECT_EQ(t.structure_id, id);
  EXPECT_GT(t.radius, 5.0);  // a heap of 12 m or more
}

TEST(StructureTarget, AnIndexPastTheLastBuildingIsAnErrorAtTheIndex) {
  const std::string text =
      kWorld + "mission:\n  trigger:\n    target:\n      kind: building\n      index: 3\n";
  const LoadResult r = LoadScenarioText(text, "s.yaml");
  ASSERT_EQ(r.diagnostics.size(), 1u) << All(r);
  const auto [line, column] = Find(text, "3\n", "index");
  EXPECT_EQ(r.diagnostics[0].line, line);
  EXPECT_EQ(r.diagnostics[0].column, column);
  EXPECT_THAT(
      r.diagnostics[0].message,
      HasSubstr("index = 3: past the last building (the world has 3 buildings: index 0..2)"));
  // and with the seed's own world: randomize.world_seed may change it, so it is checked per seed
  const LoadResult seeded =
      LoadScenarioText(text + "randomize:\n  world_seed: true\n", "s.yaml", {}, 7);
  ASSERT_EQ(seeded.diagnostics.size(), 1u) << All(seeded);
  EXPECT_THAT(seeded.diagnostics[0].message, HasSubstr("past the last building"));
}

TEST(StructureTarget, AnUnknownKindIsAnErrorWithADidYouMean) {
  const std::string text = "mission:\n  trigger:\n    target:\n      kind: piles\n";
  const LoadResult r = LoadScenarioText(text, "s.yaml");
  ASSERT_EQ(r.diagnostics.size(), 1u) << All(r);
  EXPECT_EQ(r.diagnostics[0].line, 4);
  EXPECT_EQ(r.diagnostics[0].column, 13);
  EXPECT_THAT(r.diagnostics[0].message, HasSubstr("mission.trigger.target.kind"));
  EXPECT_THAT(r.diagnostics[0].message, HasSubstr("did you mean pile?"));
  // with the keys that depend on the kind: still only the one message, at the kind
  const LoadResult full = LoadScenarioText(
      "mission:\n  trigger:\n    kind: planned\n    target:\n      kind: biulding\n"
      "      index: 0\nsuccess:\n  on_target: true\n",
      "s.yaml");
  ASSERT_EQ(full.diagnostics.size(), 1u) << All(full);
  EXPECT_THAT(full.diagnostics[0].message, HasSubstr("did you mean building?"));
}

TEST(StructureTarget, AWorldWithoutStructuresIsAnError) {
  const LoadResult mjcf =
      LoadScenarioText("world:\n  mjcf:\n    file: " LANDER_SOURCE_DIR
                       "/tests/scenario/fuzz_corpus/../CMakeLists.txt\n"
                       "mission:\n  trigger:\n    target: {kind: any_structure, nearest: [0, 0]}\n",
                       "s.yaml");
  ASSERT_FALSE(mjcf.ok());
  EXPECT_THAT(All(mjcf), HasSubstr("the world has no structures (an MJCF file, world.mjcf)"));
  // a generated world with none of the kind
  const LoadResult none = LoadScenarioText(
      "world:\n  preset: flat_control\n  debris_pile_density: 0\n"
      "mission:\n  trigger:\n    target: {kind: pile, nearest: [0, 0]}\n",
      "s.yaml");
  ASSERT_EQ(none.diagnostics.size(), 1u) << All(none);
  EXPECT_THAT(none.diagnostics[0].message, HasSubstr("the world has no pile"));
  EXPECT_EQ(none.diagnostics[0].line, 6);
}

TEST(StructureTarget, WhatGoesWithWhichKind) {
  const auto one = [](const std::string& text, const std::string& expected, int line) {
    const LoadResult r = LoadScenarioText(text, "s.yaml");
    ASSERT_EQ(r.diagnostics.size(), 1u) << text << All(r);
    EXPECT_THAT(r.diagnostics[0].message, HasSubstr(expected)) << text;
    EXPECT_EQ(r.diagnostics[0].line, line) << text;
  };
  one("mission:\n  trigger:\n    target: {kind: building}\n",
      "needs mission.trigger.target.index or mission.trigger.target.nearest", 3);
  one("mission:\n  trigger:\n    target: {kind: pile}\n", "needs mission.trigger.target.nearest",
      3);
  one("mission:\n  trigger:\n    target: {kind: building, index: 0, nearest: [1, 2]}\n",
      "takes mission.trigger.target.index or mission.trigger.target.nearest, not both", 3);
  one("mission:\n  trigger:\n    target:\n      index: 0\n", "needs mission.trigger.target.kind",
      4);
  one("mission:\n  trigger:\n    kind: low_battery\n    target: {kind: building, index: 0}\n",
      "needs mission.trigger.kind: planned", 4);
  one("mission:\n  trigger:\n    point: [1, 1, 0]\n    target: {kind: building, index: 0}\n",
      "excludes mission.trigger.site and mission.trigger.point", 4);
  one("success:\n  on_target: true\n", "success.on_target needs a designated structure", 2);
  one("success:\n  min_height_above_ground: -1\n", "min_height_above_ground", 2);
  one("mission:\n  trigger:\n    target: {kind: building, index: -1}\n",
      "mission.trigger.target.index = -1: must be >= 0", 3);
}

}  // namespace
}  // namespace lander::scenario
