#include <cmath>

#include "worlds/generators.h"
#include "worlds/materials.h"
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
                 const Eigen::Vector2d& b, const std::string& name) {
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
    layout.Place(parts);
    s += seg;
  }
}

// one slab (box) centred over (x, y), tilted about a horizontal axis, dropped onto what is below
void DropSlab(Layout& layout, const std::string& name, const Eigen::Vector2d& xy, double yaw,
              const Eigen::Vector2d& half, double thickness, double tilt, double tilt_axis) {
  const Eigen::Quaterniond q =
      Eigen::AngleAxisd(tilt, Eigen::Vector3d(std::cos(tilt_axis), std::sin(tilt_axis), 0)) *
      Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  std::vector<Solid> slab{BoxSolid(name, Eigen::Vector3d(xy.x(), xy.y(), 50.0), q,
                                   Eigen::Vector3d(half.x(), half.y(), 0.5 * thickness),
                                   materials::kSlab)};
  layout.Drop(slab);
}

}  // namespace

std::vector<Footprint> AddBuildings(Layout& layout, const WorldSpec& spec) {
  RandomStream rng(spec.seed, "worlds/buildings");
  std::vector<Footprint> out;
  for (int b = 0; b < spec.building_count; ++b) {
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

    // the wall remains around the footprint
    const Eigen::Rotation2Dd R(f.yaw);
    const Eigen::Vector2d c[4] = {f.centre + R * Eigen::Vector2d(-f.half.x(), -f.half.y()),
                                  f.centre + R * Eigen::Vector2d(f.half.x(), -f.half.y()),
                                  f.centre + R * Eigen::Vector2d(f.half.x(), f.half.y()),
                                  f.centre + R * Eigen::Vector2d(-f.half.x(), f.half.y())};
    for (int side = 0; side < 4; ++side) {
      AddWallSide(layout, rng, spec, c[side], c[(side + 1) % 4],
                  name + "_wall" + std::to_string(side));
    }

    // pancaked slabs inside the walls, the lower ones tilted anywhere in the range, the top one
    // flat with probability flat_slab_fraction; sometimes broken in two along a fold
    const int slabs = IntBetween(rng, 1, spec.slab_count_max);
    const Eigen::Vector2d inner = f.half - Eigen::Vector2d::Constant(spec.wall_thickness + 0.1);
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
      if (!flat && Chance(rng, 0.3)) {
        // folded: two halves tilted about the fold line, each dropped on its own
        const Eigen::Vector2d fold = R * Eigen::Vector2d(1, 0);
        for (int side = 0; side < 2; ++side) {
          const double sign = side ? 1.0 : -1.0;
          const Eigen::Vector2d xy = f.centre + offset + fold * sign * 0.5 * half.x();
          const double axis = f.yaw + 0.5 * M_PI + Between(rng, -0.2, 0.2);
          DropSlab(layout, slab + (side ? "b" : "a"), xy, f.yaw,
                   Eigen::Vector2d(0.5 * half.x() - 0.05, half.y()), spec.slab_thickness,
                   sign * tilt, axis);
        }
        continue;
      }
      DropSlab(layout, slab, f.centre + offset, f.yaw, half, spec.slab_thickness, tilt,
               Between(rng, 0, 2 * M_PI));
    }
  }
  return out;
}

}  // namespace lander::worlds
