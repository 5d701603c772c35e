#include <cmath>

#include "worlds/generators.h"
#include "worlds/materials.h"
#include "worlds/pieces.h"
#include "worlds/random_draws.h"

namespace lander::worlds {
namespace {

// a point of a pile: near a building's outline (rubble spills mostly outwards, some lies on the
// slabs) or around a free pile centre
Eigen::Vector2d PilePoint(RandomStream& rng, const Footprint& f, double spread) {
  const double perimeter = 4 * (f.half.x() + f.half.y());
  double s = rng.Uniform() * perimeter;
  Eigen::Vector2d p, n;
  const double a = 2 * f.half.x(), b = 2 * f.half.y();
  if (s < a) {
    p = {-f.half.x() + s, -f.half.y()}, n = {0, -1};
  } else if ((s -= a) < b) {
    p = {f.half.x(), -f.half.y() + s}, n = {1, 0};
  } else if ((s -= b) < a) {
    p = {f.half.x() - s, f.half.y()}, n = {0, 1};
  } else {
    s -= a;
    p = {-f.half.x(), f.half.y() - s}, n = {-1, 0};
  }
  const double out =
      Chance(rng, 0.8) ? std::abs(rng.Gaussian()) * spread : -Between(rng, 0, 0.3) * spread;
  const Eigen::Rotation2Dd R(f.yaw);
  return f.centre + R * (p + n * out);
}

}  // namespace

void AddDebris(Layout& layout, const WorldSpec& spec, const std::vector<Footprint>& buildings) {
  RandomStream rng(spec.seed, "worlds/debris");
  const double area = spec.size_x * spec.size_y;
  std::vector<Eigen::Vector2d> piles;
  std::vector<int> pile_ids;  // each free pile is a structure: the pieces within its radius
  const int free_piles = static_cast<int>(std::lround(spec.debris_pile_density * area / 100.0));
  for (int k = 0; k < free_piles; ++k) {
    piles.emplace_back(Between(rng, -0.5, 0.5) * spec.size_x,
                       Between(rng, -0.5, 0.5) * spec.size_y);
    pile_ids.push_back(layout.AddStructure(StructureKind::kPile, "pile" + std::to_string(k)));
  }
  const int pieces = static_cast<int>(std::lround(spec.debris_density * area / 100.0));
  const char* kinds[] = {materials::kRubble, materials::kConcrete, materials::kBrick,
                         materials::kRubble};
  for (int i = 0; i < pieces; ++i) {
    const double size = LogBetween(rng, spec.debris_size_min, spec.debris_size_max);
    const bool box = Chance(rng, 0.45);
    const Eigen::Vector3d half =
        0.5 * size *
        (box ? Eigen::Vector3d(1, Between(rng, 0.35, 1), Between(rng, 0.15, 0.6))
             : Eigen::Vector3d(1, Between(rng, 0.5, 1), Between(rng, 0.3, 0.8)));
    Eigen::Vector2d xy(Between(rng, -0.5, 0.5) * spec.size_x,
                       Between(rng, -0.5, 0.5) * spec.size_y);
    int structure = -1;
    if (Chance(rng, spec.debris_clustering) && (!buildings.empty() || !piles.empty())) {
      const int which = IntBetween(rng, 0, static_cast<int>(buildings.size() + piles.size()) - 1);
      if (which < static_cast<int>(buildings.size())) {
        xy = PilePoint(rng, buildings[which], spec.debris_pile_radius);
      } else {
        const Eigen::Vector2d& centre = piles[which - buildings.size()];
        xy = centre +
             spec.debris_pile_radius * Eigen::Vector2d(rng.Gaussian(), rng.Gaussian()) * 0.6;
        // the outliers are scattered debris, not the pile an operator sees
        if ((xy - centre).norm() <= spec.debris_pile_radius) {
          structure = pile_ids[which - buildings.size()];
        }
      }
    }
    const Eigen::Quaterniond q = PieceAttitude(rng);
    const std::string material = kinds[IntBetween(rng, 0, 3)];
    Planes chipped = ChippedBox(rng, half);
    if (!layout.IsFree(xy, half.norm(), true)) continue;
    const std::string name = "debris" + std::to_string(i);
    const Eigen::Vector3d start(xy.x(), xy.y(), 30.0);
    std::vector<Solid> piece{
        box ? BoxSolid(name, start, q, half, material)
            : PolytopeSolid(layout.scene(), name, start, q, chipped, material)};
    layout.Drop(piece, structure);
  }
}

}  // namespace lander::worlds
