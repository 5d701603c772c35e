// the structures of the ground truth: polygon geometry on analytic cases, and what the generator
// records of every building, heap, car, wall, tree and pole it places
#include "worlds/structure.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <regex>
#include <set>
#include <string>

#include "worlds/generator.h"
#include "worlds/world_spec.h"

namespace lander::worlds {
namespace {

TEST(Structure, ConvexHullOfASquareWithInnerPointsIsItsCornersCounterClockwise) {
  const std::vector<Eigen::Vector2d> hull =
      ConvexHull({{1, 1}, {0, 0}, {2, 0}, {0.5, 1.5}, {2, 2}, {1, 0}, {0, 2}, {1.9, 0.1}, {0, 1}});
  ASSERT_EQ(hull.size(), 4u);  // collinear edge points (1, 0), (0, 1) dropped
  EXPECT_EQ(hull[0], Eigen::Vector2d(0, 0));
  EXPECT_EQ(hull[1], Eigen::Vector2d(2, 0));
  EXPECT_EQ(hull[2], Eigen::Vector2d(2, 2));
  EXPECT_EQ(hull[3], Eigen::Vector2d(0, 2));
  // counter-clockwise: positive signed area, 4 m^2
  double area = 0;
  for (size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d& b = hull[(i + 1) % hull.size()];
    area += 0.5 * (a.x() * b.y() - a.y() * b.x());
  }
  EXPECT_DOUBLE_EQ(area, 4.0);
}

TEST(Structure, ContainsAndDistanceOnAKnownTriangle) {
  const std::vector<Eigen::Vector2d> tri = {{0, 0}, {4, 0}, {0, 3}};
  EXPECT_TRUE(ConvexPolygonContains(tri, {1, 1}));
  EXPECT_TRUE(ConvexPolygonContains(tri, {2, 0}));       // on an edge
  EXPECT_TRUE(ConvexPolygonContains(tri, {4, 0}));       // a corner
  EXPECT_FALSE(ConvexPolygonContains(tri, {2.1, 1.5}));  // beyond the hypotenuse 3x + 4y = 12
  EXPECT_FALSE(ConvexPolygonContains(tri, {-0.01, 1}));
  EXPECT_DOUBLE_EQ(DistanceToConvexPolygon(tri, {1, 1}), 0.0);
  EXPECT_DOUBLE_EQ(DistanceToConvexPolygon(tri, {2, -1.5}), 1.5);  // below the x edge
  EXPECT_DOUBLE_EQ(DistanceToConvexPolygon(tri, {-3, -4}), 5.0);   // to the corner (0, 0)
  // to the hypotenuse: |3 x + 4 y - 12| / 5 from (4, 3): 12 / 5
  EXPECT_NEAR(DistanceToConvexPolygon(tri, {4, 3}), 2.4, 1e-12);
}

TEST(Structure, SmallestEnclosingCircles) {
  Eigen::Vector2d c;
  double r;
  // a square: its circumcircle
  MinimumEnclosingCircle({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {0.2, 0.3}}, &c, &r);
  EXPECT_NEAR(c.norm(), 0.0, 1e-12);
  EXPECT_NEAR(r, std::sqrt(2.0), 1e-12);
  // an obtuse triangle: the circle on its longest side, not its circumcircle
  MinimumEnclosingCircle({{0, 0}, {10, 0}, {5, 1}}, &c, &r);
  EXPECT_NEAR((c - Eigen::Vector2d(5, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(r, 5.0, 1e-12);
  // an equilateral triangle of side s: its circumcircle, radius s / sqrt(3)
  MinimumEnclosingCircle({{0, 0}, {2, 0}, {1, std::sqrt(3.0)}}, &c, &r);
  EXPECT_NEAR(r, 2.0 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR((c - Eigen::Vector2d(1, 1 / std::sqrt(3.0))).norm(), 0.0, 1e-12);
  // collinear points: the two extremes
  MinimumEnclosingCircle({{0, 0}, {1, 1}, {3, 3}, {2, 2}}, &c, &r);
  EXPECT_NEAR(r, 1.5 * std::sqrt(2.0), 1e-12);
}

TEST(Structure, KindNamesRoundTrip) {
  for (const std::string& name : StructureKindNames()) {
    const std::optional<StructureKind> kind = ParseStructureKind(name);
    ASSERT_TRUE(kind) << name;
    EXPECT_EQ(ToString(*kind), name);
  }
  EXPECT_FALSE(ParseStructureKind("tower"));
}

// every structure the collapsed block places, with ids in order, each footprint enclosing its
// circle's centre and within that circle, tops above the street
TEST(GeneratedStructures, TheCollapsedBlockRecordsEveryKindItPlaces) {
  WorldSpec spec = Preset("collapsed_block");
  spec.seed = 3;
  const World world = Generate(spec);
  std::map<StructureKind, int> kinds;
  for (size_t i = 0; i < world.structures.size(); ++i) {
    const Structure& s = world.structures[i];
    EXPECT_EQ(s.id, static_cast<int>(i));
    ++kinds[s.kind];
    ASSERT_GE(s.footprint.size(), 3u) << s.name;
    for (const Eigen::Vector2d& p : s.footprint) {
      EXPECT_LE((p - s.centre).norm(), s.radius + 1e-9) << s.name;
    }
    EXPECT_TRUE(s.Contains(s.centre)) << s.name;
    EXPECT_GT(s.top_height, s.ground_height) << s.name;
  }
  // every building that stands in the scene is recorded, and no other: the generator places at
  // most the spec's count (fewer when the area is full; seed 3 fits 5 of 6)
  std::set<std::string> built;
  const std::regex building_geom(R"(name="(bldg[0-9]+)_)");
  for (auto it = std::sregex_iterator(world.mjcf.worldbody.begin(), world.mjcf.worldbody.end(),
                                      building_geom);
       it != std::sregex_iterator(); ++it) {
    built.insert((*it)[1].str());
  }
  std::set<std::string> recorded;
  for (const Structure& s : world.structures) {
    if (s.kind == StructureKind::kBuilding) recorded.insert(s.name);
  }
  EXPECT_EQ(recorded, built);
  EXPECT_GE(kinds[StructureKind::kBuilding], 1);
  EXPECT_LE(kinds[StructureKind::kBuilding], spec.buildings());
  // the clutter (free piles: 0.25 per 100 m^2 of 3600)
  EXPECT_EQ(kinds[StructureKind::kCar], spec.cars());
  EXPECT_EQ(kinds[StructureKind::kPole], spec.poles());
  EXPECT_GT(kinds[StructureKind::kTree], 0);
  EXPECT_GT(kinds[StructureKind::kWall], 0);
  EXPECT_GT(kinds[StructureKind::kPile], 0);
  // the same spec gives the same structures without building the mjcf
  const std::vector<Structure> again = GenerateStructures(spec);
  ASSERT_EQ(again.size(), world.structures.size());
  for (size_t i = 0; i < again.size(); ++i) {
    EXPECT_EQ(again[i].name, world.structures[i].name);
    EXPECT_EQ(again[i].footprint, world.structures[i].footprint);
    EXPECT_EQ(again[i].top_height, world.structures[i].top_height);
  }
}

// one standing building alone on flat ground: its footprint is its rectangle (sides within the
// size range), its top the roof plus the tallest parapet, its street the flat ground at 0
TEST(GeneratedStructures, AStandingBuildingIsItsBodyRoofAndParapets) {
  WorldSpec spec = Preset("flat_control");
  spec.seed = 5;
  spec.ground_roughness = 0.0;
  spec.building_count = 1;
  spec.building_size_min = 8.0;
  spec.building_size_max = 10.0;
  spec.building_standing_fraction = 1.0;
  spec.roof_height_min = spec.roof_height_max = 6.0;
  spec.parapet_height_min = spec.parapet_height_max = 1.0;
  spec.roof_debris_density = 0.0;
  spec.car_count = spec.tree_count = spec.pole_count = 0;
  spec.debris_density = 0.0;
  const std::vector<Structure> structures = GenerateStructures(spec);
  ASSERT_EQ(structures.size(), 1u);
  const Structure& b = structures[0];
  EXPECT_EQ(b.kind, StructureKind::kBuilding);
  ASSERT_EQ(b.footprint.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    const double side = (b.footprint[(i + 1) % 4] - b.footprint[i]).norm();
    EXPECT_GE(side, 8.0 - 1e-9);
    EXPECT_LE(side, 10.0 + 1e-9);
  }
  EXPECT_NEAR(b.ground_height, 0.0, 1e-6);
  EXPECT_NEAR(b.top_height, 7.0, 1e-6);  // roof at 6 m and a 1 m parapet on it
  // the enclosing circle of a rectangle: half its diagonal, about its centre
  const double diagonal = (b.footprint[2] - b.footprint[0]).norm();
  EXPECT_NEAR(b.radius, 0.5 * diagonal, 1e-9);
}

// crushed storeys lift the top slab: with stumps of 0.75 to 1 storey under each slab, the top of
// a building of k slabs lies above k * 0.75 storeys plus the slabs
TEST(GeneratedStructures, CrushedStoreysRaiseTheSlabs) {
  WorldSpec spec = Preset("collapsed_block");
  spec.seed = 2;
  spec.ground_roughness = 0.0;
  spec.mound_density = 0.0;
  spec.slab_count_max = 3;
  spec.wall_height_max = 0.5;  // walls lower than any slab
  spec.debris_density = 0.0;
  spec.debris_pile_density = 0.0;
  const std::vector<Structure> flat = GenerateStructures(spec);
  spec.storey_height = 1.2;
  const std::vector<Structure> storeys = GenerateStructures(spec);
  int buildings = 0;
  for (size_t i = 0; i < storeys.size(); ++i) {
    if (storeys[i].kind != StructureKind::kBuilding) continue;
    ++buildings;
    // at least one slab on stumps of 0.9 m or more
    EXPECT_GE(storeys[i].top_height - storeys[i].ground_height, 0.75 * 1.2 + spec.slab_thickness)
        << storeys[i].name;
  }
  EXPECT_EQ(buildings, spec.buildings());
  EXPECT_EQ(flat.size(), storeys.size());
}

// debris on the top slabs comes from its own stream: the rest of the world keeps its places, and
// every piece rests on its building's top slab (on stumps a storey above the street), inside
// the building's footprint
TEST(GeneratedStructures, SlabDebrisRestsOnTheTopSlabAndMovesNothingElse) {
  WorldSpec spec = Preset("collapsed_block");
  spec.seed = 3;
  spec.storey_height = 1.0;
  const Scene bare = BuildScene(spec);
  spec.slab_debris_density = 40.0;
  std::vector<Structure> structures;
  const Scene strewn = BuildScene(spec, &structures);
  const std::regex slab_debris(R"((bldg\d+)_slabdebris\d+)");
  std::map<std::string, int> pieces;  // per building
  std::vector<const Geom*> rest;
  for (const Geom& g : strewn.geoms) {
    std::smatch m;
    if (!std::regex_match(g.name, m, slab_debris)) {
      rest.push_back(&g);
      continue;
    }
    ++pieces[m[1]];
    const auto building = std::find_if(structures.begin(), structures.end(),
                                       [&](const Structure& s) { return s.name == m[1]; });
    ASSERT_NE(building, structures.end()) << g.name;
    EXPECT_TRUE(ConvexPolygonContains(building->footprint, g.pos.head<2>())) << g.name;
    EXPECT_GT(g.pos.z(), building->ground_height + 0.75 * spec.storey_height) << g.name;
  }
  ASSERT_EQ(rest.size(), bare.geoms.size());
  for (size_t i = 0; i < rest.size(); ++i) {
    EXPECT_EQ(rest[i]->name, bare.geoms[i].name);
    // the later debris may fall onto the slab debris: the same place, never lower
    EXPECT_EQ(rest[i]->pos.head<2>(), bare.geoms[i].pos.head<2>()) << rest[i]->name;
    EXPECT_GE(rest[i]->pos.z(), bare.geoms[i].pos.z()) << rest[i]->name;
  }
  // 40 per 100 m^2 of slabs at least 4.16 m wide: 6 m buildings, less walls, at 0.8 of the inside
  EXPECT_EQ(pieces.size(), static_cast<size_t>(std::count_if(
                               structures.begin(), structures.end(), [](const Structure& s) {
                                 return s.kind == StructureKind::kBuilding;
                               })));
  for (const auto& [name, n] : pieces) EXPECT_GE(n, 7) << name;
}

}  // namespace
}  // namespace lander::worlds
