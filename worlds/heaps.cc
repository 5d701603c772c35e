#include "worlds/heaps.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "worlds/materials.h"
#include "worlds/pieces.h"
#include "worlds/random_draws.h"

namespace lander::worlds {
namespace {

constexpr double kDeg = M_PI / 180.0;

// 1 at the centre, 0 at u = 1 and beyond, with zero slope at both ends
double RaisedCosine(double u) { return u >= 1.0 ? 0.0 : 0.5 * (1.0 + std::cos(M_PI * u)); }

// a uniform point of the disc of radius r about c
Eigen::Vector2d InDisc(RandomStream& rng, const Eigen::Vector2d& c, double r) {
  const double rho = r * std::sqrt(rng.Uniform()), phi = Between(rng, 0, 2 * M_PI);
  return c + rho * Eigen::Vector2d(std::cos(phi), std::sin(phi));
}

// drops the group onto the heap unless it would come to rest with its top above the finished
// heap's height (street_z + heap.height): on a real heap such a piece slides off the peak
void DropOntoHeap(Layout& layout, const HeapPlan& heap, double street_z, std::vector<Solid> group,
                  int structure) {
  const double shift = layout.RestShift(group);
  double top = -HUGE_VAL;
  for (const Solid& solid : group) top = std::max(top, solid.Bounds().max().z() + shift);
  if (top > street_z + heap.height) return;
  for (Solid& solid : group) solid.Shift(shift);
  layout.Place(group, structure);
}

// a slab of the heap: nearly level (the rare landing patches) or tilted within the range, about a
// random horizontal axis
void DropHeapSlab(Layout& layout, RandomStream& rng, const WorldSpec& spec, const HeapPlan& heap,
                  double street_z, const std::string& name, int structure) {
  const double length = LogBetween(rng, spec.pile_slab_size_min, spec.pile_slab_size_max);
  const Eigen::Vector3d half(0.5 * length, 0.5 * length * Between(rng, 0.5, 1.0),
                             0.5 * Between(rng, 0.15, 0.3));
  const Eigen::Vector2d xy = InDisc(rng, heap.centre, 0.85 * heap.radius);
  const bool level = Chance(rng, spec.pile_level_fraction);
  const double tilt =
      (level ? Between(rng, 0.0, 2.0)
             : Between(rng, spec.pile_slab_tilt_min_deg, spec.pile_slab_tilt_max_deg)) *
      kDeg;
  const double axis = Between(rng, 0, 2 * M_PI), yaw = Between(rng, 0, 2 * M_PI);
  const Eigen::Quaterniond q =
      Eigen::AngleAxisd(tilt, Eigen::Vector3d(std::cos(axis), std::sin(axis), 0)) *
      Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  DropOntoHeap(layout, heap, street_z,
               {BoxSolid(name, Eigen::Vector3d(xy.x(), xy.y(), 60.0), q, half, materials::kSlab)},
               structure);
}

// a chipped block or a fine piece, lying as loose pieces do
void DropHeapPiece(Layout& layout, RandomStream& rng, const HeapPlan& heap, double street_z,
                   double size_min, double size_max, double spread, const std::string& name,
                   int structure) {
  static const char* kMaterials[] = {materials::kRubble, materials::kConcrete, materials::kBrick,
                                     materials::kRubble};
  const double size = LogBetween(rng, size_min, size_max);
  const bool box = Chance(rng, 0.35);
  const Eigen::Vector3d half =
      0.5 * size * Eigen::Vector3d(1, Between(rng, 0.45, 1), Between(rng, 0.3, 0.8));
  const Eigen::Vector2d xy = InDisc(rng, heap.centre, spread * heap.radius);
  const Eigen::Quaterniond q = PieceAttitude(rng);
  const std::string material = kMaterials[IntBetween(rng, 0, 3)];
  const Planes chipped = ChippedBox(rng, half);
  if (!layout.IsFree(xy, half.norm(), true)) return;
  const Eigen::Vector3d start(xy.x(), xy.y(), 60.0);
  DropOntoHeap(layout, heap, street_z,
               {box ? BoxSolid(name, start, q, half, material)
                    : PolytopeSolid(layout.scene(), name, start, q, chipped, material)},
               structure);
}

}  // namespace

double HeapPlan::CoreHeight(double x, double y) const {
  const Eigen::Vector2d p(x, y);
  const double d = (p - centre).norm();
  if (d >= radius) return 0.0;
  // the main cone and the lumps, the highest wins: ridges where lumps meet, hollows between
  double z = CoreTop() * RaisedCosine(d / radius);
  for (const Lump& lump : lumps) {
    z = std::max(z, lump.height * RaisedCosine((p - centre - lump.offset).norm() / lump.radius));
  }
  // bilinear lattice noise, faded out towards the rim so the heap meets the street
  const double u = (x - centre.x() + radius) / kLattice, v = (y - centre.y() + radius) / kLattice;
  const int i = std::clamp(static_cast<int>(u), 0, noise_side - 2);
  const int j = std::clamp(static_cast<int>(v), 0, noise_side - 2);
  const double fu = std::clamp(u - i, 0.0, 1.0), fv = std::clamp(v - j, 0.0, 1.0);
  auto at = [&](int a, int b) { return noise[static_cast<size_t>(b) * noise_side + a]; };
  const double n = (1 - fu) * (1 - fv) * at(i, j) + fu * (1 - fv) * at(i + 1, j) +
                   (1 - fu) * fv * at(i, j + 1) + fu * fv * at(i + 1, j + 1);
  return std::max(0.0, z + kNoiseAmplitude * n * (1.0 - std::pow(d / radius, 4.0)));
}

std::vector<HeapPlan> PlanHeaps(const WorldSpec& spec) {
  std::vector<HeapPlan> heaps;
  if (spec.piles() <= 0) return heaps;
  RandomStream rng(spec.seed, "worlds/piles");
  for (int k = 0; k < spec.piles(); ++k) {
    HeapPlan heap;
    heap.radius = 0.5 * Between(rng, spec.pile_size_min, spec.pile_size_max);
    heap.height = Between(rng, spec.pile_height_min, spec.pile_height_max);
    bool found = false;
    for (int attempt = 0; attempt < 100 && !found; ++attempt) {
      // inside the area with a metre to spare, 2 m off the launch pad and the other heaps
      const double mx = 0.5 * spec.size_x - heap.radius - 1.0;
      const double my = 0.5 * spec.size_y - heap.radius - 1.0;
      if (mx <= 0.0 || my <= 0.0) break;
      heap.centre = Eigen::Vector2d(Between(rng, -mx, mx), Between(rng, -my, my));
      found = heap.centre.norm() >= spec.launch_pad_radius + heap.radius + 2.0;
      for (const HeapPlan& other : heaps) {
        found &= (heap.centre - other.centre).norm() >= heap.radius + other.radius + 2.0;
      }
    }
    if (!found) continue;
    const int lumps = IntBetween(rng, 3, 6);
    for (int l = 0; l < lumps; ++l) {
      HeapPlan::Lump lump;
      const double at = Between(rng, 0.15, 0.55) * heap.radius, phi = Between(rng, 0, 2 * M_PI);
      lump.offset = at * Eigen::Vector2d(std::cos(phi), std::sin(phi));
      lump.radius = Between(rng, 0.25, 0.45) * heap.radius;
      // a little above the main cone where it stands
      lump.height = heap.CoreTop() * RaisedCosine(at / heap.radius) * Between(rng, 1.0, 1.25);
      heap.lumps.push_back(lump);
    }
    heap.noise_side = static_cast<int>(std::ceil(2.0 * heap.radius / HeapPlan::kLattice)) + 2;
    heap.noise.resize(static_cast<size_t>(heap.noise_side) * heap.noise_side);
    for (double& n : heap.noise) n = Between(rng, -1.0, 1.0);
    heaps.push_back(std::move(heap));
  }
  return heaps;
}

void AddHeaps(Layout& layout, const WorldSpec& spec, const std::vector<HeapPlan>& heaps) {
  RandomStream rng(spec.seed, "worlds/piles/pieces");
  for (size_t k = 0; k < heaps.size(); ++k) {
    const HeapPlan& heap = heaps[k];
    const std::string name = "heap" + std::to_string(k);
    const int structure = layout.AddStructure(StructureKind::kPile, name);
    const Eigen::Vector2d r = Eigen::Vector2d::Constant(heap.radius + 1.0);
    layout.Reserve(Eigen::AlignedBox2d(heap.centre - r, heap.centre + r), false);
    // the core is part of the ground: its rim and its top belong to the heap too
    std::vector<Eigen::Vector3d> core;
    for (int i = 0; i < 32; ++i) {
      const double phi = i * M_PI / 16.0;
      const Eigen::Vector2d p =
          heap.centre + heap.radius * Eigen::Vector2d(std::cos(phi), std::sin(phi));
      core.emplace_back(p.x(), p.y(), layout.ground().Height(p.x(), p.y()));
    }
    core.emplace_back(heap.centre.x(), heap.centre.y(),
                      layout.ground().Height(heap.centre.x(), heap.centre.y()));
    layout.AddStructurePoints(structure, core);
    // the street the heap's height is measured from: its rim
    double street_z = 0.0;
    for (int i = 0; i < 32; ++i) street_z += core[i].z() / 32.0;

    const double area = M_PI * heap.radius * heap.radius / 100.0;  // in 100 m^2
    const int slabs = static_cast<int>(std::lround(spec.pile_slab_density * area));
    const int blocks = static_cast<int>(std::lround(spec.pile_block_density * area));
    const int fine = static_cast<int>(std::lround(spec.pile_fine_density * area));
    // slabs first: the blocks and the fine debris then fall on them too
    for (int i = 0; i < slabs; ++i) {
      DropHeapSlab(layout, rng, spec, heap, street_z, name + "_slab" + std::to_string(i),
                   structure);
    }
    for (int i = 0; i < blocks; ++i) {
      DropHeapPiece(layout, rng, heap, street_z, spec.pile_block_size_min, spec.pile_block_size_max,
                    0.9, name + "_block" + std::to_string(i), structure);
    }
    for (int i = 0; i < fine; ++i) {
      DropHeapPiece(layout, rng, heap, street_z, spec.pile_fine_size_min, spec.pile_fine_size_max,
                    1.0, name + "_fine" + std::to_string(i), structure);
    }
  }
}

}  // namespace lander::worlds
