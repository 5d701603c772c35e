#pragma once

#include <Eigen/Geometry>
#include <unordered_map>
#include <vector>

#include "worlds/ground.h"
#include "worlds/scene.h"
#include "worlds/solid.h"
#include "worlds/structure.h"

namespace lander::worlds {

// the world while it is being built: the ground and every solid placed so far, with a spatial
// index so that a new piece can be dropped onto exactly what is below it
class Layout {
 public:
  Layout(Scene& scene, const Ground& ground, double x_min, double x_max, double y_min,
         double y_max);

  // highest surface (ground or placed solid) on the vertical through (x, y), m
  double SupportTop(double x, double y) const;

  // lowest vertical shift that puts the group on top of what is below it (touching, not inside):
  // sampled over the group's footprint and at every corner of the group and of the solids below
  double RestShift(const std::vector<Solid>& group) const;

  // adds the group to the scene and to the index as it is (shift it first); with a structure id
  // (AddStructure) its solids belong to that structure
  void Place(const std::vector<Solid>& group, int structure = -1);

  // drops the group straight down onto what is below: RestShift, then Place. returns the shift
  double Drop(std::vector<Solid>& group, int structure = -1);

  // a new structure of the world; the solids placed with its id make it. returns the id
  int AddStructure(StructureKind kind, const std::string& name);
  // points in W that belong to a structure besides its solids (a heap's core in the ground)
  void AddStructurePoints(int structure, const std::vector<Eigen::Vector3d>& points_W);
  // the structures with at least one solid or point, renumbered from 0 in the order they were
  // added: footprint (convex hull of their solids seen from above), top, the street around them
  std::vector<Structure> Structures() const;

  // true when the disc is inside the area and clear of the reserved rectangles: all of them for
  // large objects, only the hard ones (the launch pad) for debris, which may heap on buildings
  bool IsFree(const Eigen::Vector2d& centre, double radius, bool debris = false) const;
  void Reserve(const Eigen::AlignedBox2d& box, bool hard) { reserved_.push_back({box, hard}); }

  bool Inside(double x, double y, double margin = 0.0) const;
  Scene& scene() { return scene_; }
  const Ground& ground() const { return ground_; }

 private:
  std::vector<int> Near(const Eigen::AlignedBox2d& box) const;  // solid indices, deduplicated
  double StreetHeight(const std::vector<Eigen::Vector2d>& footprint) const;
  int64_t Bin(int i, int j) const {
    return (static_cast<int64_t>(i) << 32) ^ static_cast<uint32_t>(j);
  }

  Scene& scene_;
  const Ground& ground_;
  double x_min_, x_max_, y_min_, y_max_;
  std::vector<Solid> solids_;
  std::unordered_map<int64_t, std::vector<int>> bins_;
  struct Reserved {
    Eigen::AlignedBox2d box;
    bool hard;
  };
  std::vector<Reserved> reserved_;
  double bin_ = 1.0;  // m
  struct Tagged {
    StructureKind kind;
    std::string name;
    std::vector<int> solids;             // indices into solids_
    std::vector<Eigen::Vector3d> extra;  // m, W
  };
  std::vector<Tagged> structures_;
};

}  // namespace lander::worlds
