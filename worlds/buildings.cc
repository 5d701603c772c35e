#include <cmath>

#include "worlds/generators.h"
#include "worlds/materials.h"
#include "worlds/pieces.h"
#include "worlds/random_draws.h"

namespace lander::worlds {
namespace {

constexpr double kDeg = M_PI / 180.0;

// a wall box: local x along the wall, y up, z through the wall (so its faces carry the texture)
Eigen::Quaterniond WallFrame(const Eigen::Vector2d& along) {
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d(along.x(), along.y(), 0).normalized();
  R.col(1) = Eigen::Vector3d::UnitZ();
  R.col(2) = R.col(0).cross(R.col(1));
  return Eigen::Quaterniond(R);
}

// broken wall remains along one side from a to b: segments of random height with gaps
void AddWallSide(Layout& layout, RandomStream& rng, const WorldSpec& spec, const Eigen::Vector2d& a,
                 const Eigen::Vector2d& b, const std::string& name, int structure) {
  const double length = (b - a).norm();
  const Eigen::Vector2d dir = (b - a) / length;
  const Eigen::Quaterniond q = WallFrame(dir);
  double s = 0;
  int k = 0;
  while (s < length - 0.3) {
    const double seg = std::min(length - s, Between(rng, 1.0, 4.0));
    if (Chance(rng, 0.3)) {  // a gap where the wall fell
      s += seg;
      continue;
    }
    const double height =
        Chance(rng, 0.4) ? Between(rng, 0.3, 1.0) : Between(rng, 0.8, spec.wall_height_max);
    const Eigen::Vector2d mid = a + dir * (s + 0.5 * seg);
    const double base = layout.ground().Height(mid.x(), mid.y()) - 0.3;  // footing in the ground
    const double top = layout.ground().Height(mid.x(), mid.y()) + height;
    std::vector<Solid> parts{BoxSolid(
        name + "_" + std::to_string(k++), Eigen::Vector3d(mid.x(), mid.y(), 0.5 * (base + top)), q,
        Eigen::Vector3d(0.5 * seg, 0.5 * (top - base), 0.5 * spec.wall_thickness),
        materials::kBrick)};
    // a jagged top: a shorter piece of wall still standing on part of the segment
    if (height > 1.0 && Chance(rng, 0.5)) {
      const double frac = Between(rng, 0.3, 0.7), extra = Between(rng, 0.3, 1.0);
      const double offset = (Chance(rng, 0.5) ? 1 : -1) * 0.5 * seg * (1 - frac);
      const Eigen::Vector2d m2 = mid + dir * offset;
      parts.push_back(BoxSolid(
          name + "_" + std::to_string(k++), Eigen::Vector3d(m2.x(), m2.y(), top + 0.5 * extra), q,
          Eigen::Vector3d(0.5 * seg * frac, 0.5 * extra, 0.5 * spec.wall_thickness),
          materials::kBrick));
    }
    layout.Place(parts, structure);
    s += seg;
  }
}

// one slab (box) centred over (x, y), tilted about a horizontal axis, dropped onto what is below
void DropSlab(Layout& layout, const std::string& name, const Eigen::Vector2d& xy, double yaw,
              const Eigen::Vector2d& half, double thickness, double tilt, double tilt_axis,
              int structure) {
  const Eigen::Quaterniond q =
      Eigen::AngleAxisd(tilt, Eigen::Vector3d(std::cos(tilt_axis), std::sin(tilt_axis), 0)) *
      Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  std::vector<Solid> slab{BoxSolid(name, Eigen::Vector3d(xy.x(), xy.y(), 50.0), q,
                                   Eigen::Vector3d(half.x(), half.y(), 0.5 * thickness),
                                   materials::kSlab)};
  layout.Drop(slab, structure);
}

// a crushed storey under a slab: 4 to 7 column stumps, each a little shorter than the storey,
// dropped onto what is below within the slab's area (centre xy, half sides along yaw). the slab
// dropped next rests on the tallest
void AddStoreyStumps(Layout& layout, RandomStream& rng, const WorldSpec& spec,
                     const std::string& name, const Eigen::Vector2d& xy, double yaw,
                     const Eigen::Vector2d& half, int structure) {
  const Eigen::Rotation2Dd R(yaw);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  const int stumps = IntBetween(rng, 4, 7);
  for (int k = 0; k < stumps; ++k) {
    const Eigen::Vector2d at = xy + R * Eigen::Vector2d(Between(rng, -0.8, 0.8) * half.x(),
                                                        Between(rng, -0.8, 0.8) * half.y());
    const double side = Between(rng, 0.3, 0.5);
    const double height = spec.storey_height * Between(rng, 0.75, 1.0);
    std::vector<Solid> stump{
        BoxSolid(name + "_stump" + std::to_string(k), Eigen::Vector3d(at.x(), at.y(), 50.0), q,
                 Eigen::Vector3d(0.5 * side, 0.5 * side, 0.5 * height), materials::kConcrete)};
    layout.Drop(stump, structure);
  }
}

// pieces per 100 m^2 of a rectangle of these half-sides
int PieceCount(double density, const Eigen::Vector2d& half) {
  return static_cast<int>(std::lround(density * 4.0 * half.x() * half.y() / 100.0));
}

// debris fallen onto a flat top (a roof, a top slab): pieces up to 1 m anywhere in the rectangle
// of half-sides inner round centre, dropped from drop_z onto what is below them
void DropDebrisOn(Layout& layout, RandomStream& rng, const WorldSpec& spec, int pieces,
                  const Eigen::Vector2d& centre, double yaw, const Eigen::Vector2d& inner,
                  double drop_z, const std::string& name, int structure) {
  const Eigen::Rotation2Dd R(yaw);
  const double size_max = std::min(spec.debris_size_max, 1.0);
  const double size_min = std::min(spec.debris_size_min, size_max);
  for (int i = 0; i < pieces; ++i) {
    const double size = LogBetween(rng, size_min, size_max);
    const Eigen::Vector3d half =
        0.5 * size * Eigen::Vector3d(1, Between(rng, 0.4, 1), Between(rng, 0.2, 0.6));
    const Eigen::Vector2d xy =
        centre +
        R * Eigen::Vector2d(Between(rng, -1, 1) * (inner.x() - half.x()),
                            Between(rng, -1, 1) * (inner.y() - half.x()));  // any way round
    const Eigen::Quaterniond q = PieceAttitude(rng);
    const std::string piece = name + std::to_string(i);
    const Eigen::Vector3d start(xy.x(), xy.y(), drop_z);
    std::vector<Solid> solid{Chance(rng, 0.5)
                                 ? BoxSolid(piece, start, q, half, materials::kRubble)
                                 : PolytopeSolid(layout.scene(), piece, start, q,
                                                 ChippedBox(rng, half), materials::kConcrete)};
    layout.Drop(solid, structure);
  }
}

// a building still standing: its body up to a flat roof, parapets along the roof's edges (one
// side may have fallen), debris on the roof
void AddStandingBuilding(Layout& layout, RandomStream& rng, const WorldSpec& spec,
                         const Footprint& f, const std::string& name, int structure) {
  const Eigen::Rotation2Dd R(f.yaw);
  const Eigen::Quaterniond q_yaw(Eigen::AngleAxisd(f.yaw, Eigen::Vector3d::UnitZ()));
  const Eigen::Vector2d c[4] = {f.centre + R * Eigen::Vector2d(-f.half.x(), -f.half.y()),
                                f.centre + R * Eigen::Vector2d(f.half.x(), -f.half.y()),
                                f.centre + R * Eigen::Vector2d(f.half.x(), f.half.y()),
                                f.centre + R * Eigen::Vector2d(-f.half.x(), f.half.y())};
  double low = HUGE_VAL, high = -HUGE_VAL;
  for (const Eigen::Vector2d& p : c) {
    low = std::min(low, layout.ground().Height(p.x(), p.y()));
    high = std::max(high, layout.ground().Height(p.x(), p.y()));
  }
  const double base = low - 0.3;  // footing in the ground
  const double roof = high + Between(rng, spec.roof_height_min, spec.roof_height_max);
  layout.Place(
      {BoxSolid(name + "_body", Eigen::Vector3d(f.centre.x(), f.centre.y(), 0.5 * (base + roof)),
                q_yaw, Eigen::Vector3d(f.half.x(), f.half.y(), 0.5 * (roof - base)),
                materials::kConcrete)},
      structure);
  const double t = spec.wall_thickness;
  const int fallen = Chance(rng, 0.3) ? IntBetween(rng, 0, 3) : -1;
  for (int side = 0; side < 4; ++side) {
    const double height = Between(rng, spec.parapet_height_min, spec.parapet_height_max);
    if (side == fallen || height <= 0.0) continue;
    const Eigen::Vector2d a = c[side], b = c[(side + 1) % 4];
    const Eigen::Vector2d dir = (b - a).normalized();
    const Eigen::Vector2d inward(-dir.y(), dir.x());  // the corners run counter-clockwise
    // a centimetre inside the roof's edge and short of its corners: the body alone is the outline
    const Eigen::Vector2d mid = 0.5 * (a + b) + inward * (0.5 * t + 0.01);
    layout.Place({BoxSolid(name + "_parapet" + std::to_string(side),
                           Eigen::Vector3d(mid.x(), mid.y(), roof + 0.5 * height), WallFrame(dir),
                           Eigen::Vector3d(0.5 * (b - a).norm() - 0.01, 0.5 * height, 0.5 * t),
                           materials::kBrick)},
                 structure);
  }
  // debris fallen on the roof, within the parapets
  DropDebrisOn(layout, rng, spec, PieceCount(spec.roof_debris_density, f.half), f.centre, f.yaw,
               f.half - Eigen::Vector2d::Constant(t + 0.2), roof + 10.0, name + "_roof", structure);
}

}  // namespace

std::vector<Footprint> AddBuildings(Layout& layout, const WorldSpec& spec) {
  RandomStream rng(spec.seed, "worlds/buildings");
  // the stumps of crushed storeys draw from their own stream: storey_height changes the heights
  // of the slabs, never where the buildings stand or how many of them fit
  RandomStream storey_rng(spec.seed, "worlds/buildings/storeys");
  // and so does the debris on the top slabs
  RandomStream slab_debris_rng(spec.seed, "worlds/buildings/slab_debris");
  std::vector<Footprint> out;
  for (int b = 0; b < spec.buildings(); ++b) {
    Footprint f;
    bool found = false;
    for (int attempt = 0; attempt < 60 && !found; ++attempt) {
      f.half = 0.5 * Eigen::Vector2d(Between(rng, spec.building_size_min, spec.building_size_max),
                                     Between(rng, spec.building_size_min, spec.building_size_max));
      f.yaw = Between(rng, 0, M_PI);
      f.centre = Eigen::Vector2d(Between(rng, -0.5, 0.5) * spec.size_x,
                                 Between(rng, -0.5, 0.5) * spec.size_y);
      found = layout.IsFree(f.centre, f.half.norm() + 1.0);
    }
    if (!found) continue;  // the area is full
    const double r = f.half.norm() + 1.0;
    layout.Reserve(
        Eigen::AlignedBox2d(f.centre - Eigen::Vector2d(r, r), f.centre + Eigen::Vector2d(r, r)),
        false);
    out.push_back(f);
    const std::string name = "bldg" + std::to_string(b);
    const int structure = layout.AddStructure(StructureKind::kBuilding, name);
    // (no draw when nothing stands: the worlds without standing buildings keep their bytes)
    if (spec.building_standing_fraction > 0.0 && Chance(rng, spec.building_standing_fraction)) {
      AddStandingBuilding(layout, rng, spec, f, name, structure);
      continue;
    }

    // the wall remains around the footprint
    const Eigen::Rotation2Dd R(f.yaw);
    const Eigen::Vector2d c[4] = {f.centre + R * Eigen::Vector2d(-f.half.x(), -f.half.y()),
                                  f.centre + R * Eigen::Vector2d(f.half.x(), -f.half.y()),
                                  f.centre + R * Eigen::Vector2d(f.half.x(), f.half.y()),
                                  f.centre + R * Eigen::Vector2d(-f.half.x(), f.half.y())};
    for (int side = 0; side < 4; ++side) {
      AddWallSide(layout, rng, spec, c[side], c[(side + 1) % 4],
                  name + "_wall" + std::to_string(side), structure);
    }

    // pancaked slabs inside the walls, the lower ones tilted anywhere in the range, the top one
    // flat with probability flat_slab_fraction; sometimes broken in two along a fold
    const int slabs = IntBetween(rng, 1, spec.slab_count_max);
    const Eigen::Vector2d inner = f.half - Eigen::Vector2d::Constant(spec.wall_thickness + 0.1);
    Eigen::Vector2d top_centre, top_half;
    for (int k = 0; k < slabs; ++k) {
      const bool is_top = (k == slabs - 1);
      const bool flat = is_top && Chance(rng, spec.flat_slab_fraction);
      const double tilt = (flat ? spec.slab_tilt_min_deg
                                : Between(rng, spec.slab_tilt_min_deg, spec.slab_tilt_max_deg)) *
                          kDeg;
      const Eigen::Vector2d half =
          inner.cwiseProduct(Eigen::Vector2d(Between(rng, 0.8, 1.0), Between(rng, 0.8, 1.0)));
      const Eigen::Vector2d offset =
          R * Eigen::Vector2d(Between(rng, -1, 1) * (inner.x() - half.x()),
                              Between(rng, -1, 1) * (inner.y() - half.y()));
      const std::string slab = name + "_slab" + std::to_string(k);
      top_centre = f.centre + offset, top_half = half;
      if (spec.storey_height > 0.0) {
        AddStoreyStumps(layout, storey_rng, spec, slab, f.centre + offset, f.yaw, half, structure);
      }
      if (!flat && Chance(rng, 0.3)) {
        // folded: two halves tilted about the fold line, each dropped on its own
        const Eigen::Vector2d fold = R * Eigen::Vector2d(1, 0);
        for (int side = 0; side < 2; ++side) {
          const double sign = side ? 1.0 : -1.0;
          const Eigen::Vector2d xy = f.centre + offset + fold * sign * 0.5 * half.x();
          const double axis = f.yaw + 0.5 * M_PI + Between(rng, -0.2, 0.2);
          DropSlab(layout, slab + (side ? "b" : "a"), xy, f.yaw,
                   Eigen::Vector2d(0.5 * half.x() - 0.05, half.y()), spec.slab_thickness,
                   sign * tilt, axis, structure);
        }
        continue;
      }
      DropSlab(layout, slab, f.centre + offset, f.yaw, half, spec.slab_thickness, tilt,
               Between(rng, 0, 2 * M_PI), structure);
    }
    DropDebrisOn(layout, slab_debris_rng, spec, PieceCount(spec.slab_debris_density, top_half),
                 top_centre, f.yaw, top_half, 30.0, name + "_slabdebris", structure);
  }
  return out;
}

}  // namespace lander::worlds
