#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lander::worlds {

// what the generator placed as one thing an operator could point at
enum class StructureKind {
  kBuilding,  // a collapsed (or still standing) building: its walls, slabs, roof
  kPile,      // a debris pile or a large heap
  kCar,
  kWall,  // a free-standing broken wall
  kTree,
  kPole,
};
const char* ToString(StructureKind kind);
std::optional<StructureKind> ParseStructureKind(std::string_view name);
std::vector<std::string> StructureKindNames();  // building, pile, car, wall, tree, pole

// one structure of a generated world, in ground truth (never on board)
struct Structure {
  int id = 0;  // its index in the world's list: placement order, from 0
  StructureKind kind = StructureKind::kBuilding;
  std::string name;                        // the prefix of its geoms' names, e.g. "bldg2"
  std::vector<Eigen::Vector2d> footprint;  // m, W (x, y): convex, counter-clockwise
  double top_height = 0.0;                 // m, W z of its highest point
  double ground_height = 0.0;  // m, W z of the street around it (median of the bare ground)
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // m, of the footprint's enclosing circle
  double radius = 0.0;  // m, of the smallest circle enclosing the footprint

  // (x, y) inside the footprint polygon, or on its boundary
  bool Contains(const Eigen::Vector2d& p) const;
  // m, horizontal distance from p to the footprint; 0 inside
  double DistanceTo(const Eigen::Vector2d& p) const;
};

// the convex hull of points, counter-clockwise from the lowest-leftmost point, without collinear
// points (Andrew's monotone chain). fewer than three distinct points give those points
std::vector<Eigen::Vector2d> ConvexHull(std::vector<Eigen::Vector2d> points);

// true when p lies inside the convex counter-clockwise polygon or on its boundary
bool ConvexPolygonContains(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p);

// m, distance from p to the polygon's boundary when outside, 0 inside
double DistanceToConvexPolygon(const std::vector<Eigen::Vector2d>& polygon,
                               const Eigen::Vector2d& p);

// the smallest circle enclosing the points (Welzl's incremental construction, in the points'
// order, so deterministic): centre and radius. none: centre 0, radius 0
void MinimumEnclosingCircle(const std::vector<Eigen::Vector2d>& points, Eigen::Vector2d* centre,
                            double* radius);

}  // namespace lander::worlds
