#pragma once

#include <Eigen/Core>
#include <vector>

#include "worlds/layout.h"
#include "worlds/world_spec.h"

namespace lander::worlds {

// one large heap of the debris_pile preset as planned before anything is built: its core is part
// of the ground heightfield (MakeGround), its slabs, blocks and fine debris are dropped onto it
// (AddHeaps)
struct HeapPlan {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // m, W
  double radius = 0.0;                               // m, where the core meets the street
  // m, of the finished heap above the street: its core's cones stand kCoreShare of it, the
  // pieces dropped on them make up the rest, and a piece that would rest higher slides off
  double height = 0.0;
  struct Lump {
    Eigen::Vector2d offset;  // m, from the centre
    double radius, height;   // m
  };
  std::vector<Lump> lumps;  // secondary cones: ridges and hollows between them
  // coarse roughness of the core: values in [-1, 1] on a lattice of kLattice m over the heap's
  // square, weighted down to 0 at the rim
  std::vector<double> noise;
  int noise_side = 0;
  static constexpr double kLattice = 1.5;       // m
  static constexpr double kNoiseAmplitude = 0.25;  // m
  static constexpr double kCoreShare = 0.7;
  double CoreTop() const { return kCoreShare * height; }  // m, of the main cone

  // m, the core's height above the street at (x, y) in W; 0 off the heap
  double CoreHeight(double x, double y) const;
};

// the heaps of a spec, each clear of the launch pad, the area's edge and the other heaps (a
// heap that finds no room after 100 tries is left out). from RandomStream(seed, "worlds/piles")
std::vector<HeapPlan> PlanHeaps(const WorldSpec& spec);

// each heap a structure (kind pile): its area reserved for the large objects, then slabs, blocks
// and fine debris dropped onto its core
void AddHeaps(Layout& layout, const WorldSpec& spec, const std::vector<HeapPlan>& heaps);

}  // namespace lander::worlds
