#include <algorithm>
#include <cmath>

#include "worlds/generators.h"
#include "worlds/materials.h"
#include "worlds/random_draws.h"

namespace lander::worlds {
namespace {

constexpr double kDeg = M_PI / 180.0;

// a free spot for an object of the given radius, or false when none was found
bool FreeSpot(Layout& layout, RandomStream& rng, const WorldSpec& spec, double radius,
              Eigen::Vector2d* xy) {
  for (int attempt = 0; attempt < 60; ++attempt) {
    *xy = Eigen::Vector2d(Between(rng, -0.5, 0.5) * spec.size_x,
                          Between(rng, -0.5, 0.5) * spec.size_y);
    if (layout.IsFree(*xy, radius)) return true;
  }
  return false;
}

void Reserve(Layout& layout, const Eigen::Vector2d& xy, double radius) {
  layout.Reserve(Eigen::AlignedBox2d(xy - Eigen::Vector2d(radius, radius),
                                     xy + Eigen::Vector2d(radius, radius)),
                 false);
}

// a part given in the object's frame (origin, rotation) moved into W
Solid Moved(Solid s, const Eigen::Vector3d& origin, const Eigen::Quaterniond& q) {
  s.geom.pos = origin + q * s.geom.pos;
  s.geom.quat = (q * s.geom.quat).normalized();
  return s;
}

void AddCar(Layout& layout, RandomStream& rng, const WorldSpec& spec, int index) {
  Eigen::Vector2d xy;
  if (!FreeSpot(layout, rng, spec, 3.0, &xy)) return;
  Reserve(layout, xy, 2.8);
  const std::string name = "car" + std::to_string(index);
  const char* paint = materials::kCarPaints[IntBetween(rng, 0, 4)];
  const double length = Between(rng, 3.8, 4.8), width = Between(rng, 1.65, 1.9);
  const Eigen::Quaterniond I = Eigen::Quaterniond::Identity();
  // car frame: x forward, z up, origin at the middle of the body
  std::vector<Solid> local{BoxSolid(name + "_body", Eigen::Vector3d(0, 0, 0), I,
                                    Eigen::Vector3d(0.5 * length, 0.5 * width, 0.38), paint),
                           BoxSolid(name + "_cabin", Eigen::Vector3d(-0.1 * length, 0, 0.62), I,
                                    Eigen::Vector3d(0.27 * length, 0.45 * width, 0.26), paint)};
  const Eigen::Quaterniond wheel_axis(Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitX()));
  for (int w = 0; w < 4; ++w) {
    const double x = (w < 2 ? 0.32 : -0.32) * length, y = (w % 2 ? 0.5 : -0.5) * (width - 0.22);
    local.push_back(RoundSolid(GeomType::kCylinder, name + "_wheel" + std::to_string(w),
                               Eigen::Vector3d(x, y, -0.38), wheel_axis,
                               Eigen::Vector3d(0.33, 0.11, 0), materials::kRubber));
  }
  // upright, on its roof or on its side; always a little askew
  Eigen::Quaterniond pose = Eigen::Quaterniond::Identity();
  if (Chance(rng, spec.car_overturned_fraction)) {
    pose = Chance(rng, 0.65)
               ? Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
               : Eigen::Quaterniond(Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitX()));
  }
  const Eigen::Quaterniond q =
      Eigen::AngleAxisd(Between(rng, 0, 2 * M_PI), Eigen::Vector3d::UnitZ()) *
      Eigen::AngleAxisd(Between(rng, -4, 4) * kDeg, Eigen::Vector3d::UnitX()) * pose;
  std::vector<Solid> car;
  for (const Solid& s : local) car.push_back(Moved(s, Eigen::Vector3d(xy.x(), xy.y(), 20.0), q));
  layout.Drop(car, layout.AddStructure(StructureKind::kCar, name));
}

void AddTree(Layout& layout, RandomStream& rng, const WorldSpec& spec, int index) {
  const double length = Between(rng, 4.0, 9.0);
  Eigen::Vector2d xy;
  if (!FreeSpot(layout, rng, spec, 0.5 * length + 2.0, &xy)) return;
  Reserve(layout, xy, 0.5 * length + 1.5);
  const std::string name = "tree" + std::to_string(index);
  const double radius = Between(rng, 0.12, 0.3);
  // lying with the root end raised a little, or still leaning against the sky
  const double rise = (Chance(rng, 0.75) ? Between(rng, 3, 12) : Between(rng, 20, 45)) * kDeg;
  const double heading = Between(rng, 0, 2 * M_PI);
  const Eigen::Vector3d axis(std::cos(heading) * std::cos(rise), std::sin(heading) * std::cos(rise),
                             std::sin(rise));
  const Eigen::Vector3d centre(xy.x(), xy.y(), 20.0);
  const Eigen::Vector3d root = centre + 0.5 * length * axis, crown = centre - 0.5 * length * axis;
  std::vector<Solid> tree{
      RoundSolid(GeomType::kCapsule, name + "_trunk", centre, ZTo(axis),
                 Eigen::Vector3d(radius, 0.5 * length, 0), materials::kBark),
      // the root plate: a disc of soil and roots across the trunk
      RoundSolid(GeomType::kCylinder, name + "_roots", root + 0.1 * axis, ZTo(axis),
                 Eigen::Vector3d(Between(rng, 0.8, 1.5), Between(rng, 0.15, 0.25), 0),
                 materials::kGround)};
  const int blobs = IntBetween(rng, 2, 4);
  for (int k = 0; k < blobs; ++k) {
    const double along = Between(rng, 0.0, 0.35) * length;
    const Eigen::Vector3d c =
        crown + along * axis +
        Eigen::Vector3d(Between(rng, -0.6, 0.6), Between(rng, -0.6, 0.6), Between(rng, -0.2, 0.5));
    const double r = Between(rng, 1.0, 2.2);
    tree.push_back(RoundSolid(
        GeomType::kEllipsoid, name + "_canopy" + std::to_string(k), c,
        Eigen::Quaterniond(Eigen::AngleAxisd(Between(rng, 0, M_PI), Eigen::Vector3d::UnitZ())),
        Eigen::Vector3d(r, r * Between(rng, 0.6, 1.0), r * Between(rng, 0.45, 0.7)),
        materials::kFoliage));
  }
  layout.Drop(tree, layout.AddStructure(StructureKind::kTree, name));
}

// a pole with its foot 0.6 m in the ground, standing or leaning
void AddPole(Layout& layout, RandomStream& rng, const WorldSpec& spec, int index) {
  Eigen::Vector2d xy;
  if (!FreeSpot(layout, rng, spec, 1.0, &xy)) return;
  Reserve(layout, xy, 0.6);
  const double height = Between(rng, 4.0, 9.0), radius = Between(rng, 0.08, 0.15);
  const double lean = Chance(rng, 0.5) ? 0.0 : Between(rng, 5, 35) * kDeg;
  double heading = Between(rng, 0, 2 * M_PI);
  // the operator launches from a clear pad: a pole leaning over it leans the other way (its foot
  // is outside the pad, so then all of it is)
  const Eigen::Vector2d over(std::cos(heading), std::sin(heading));
  const double reach = std::clamp(-xy.dot(over), 0.0, height * std::sin(lean));
  if ((xy + reach * over).norm() < spec.launch_pad_radius + 1.0) heading += M_PI;
  const Eigen::Vector3d axis(std::sin(lean) * std::cos(heading), std::sin(lean) * std::sin(heading),
                             std::cos(lean));
  const double buried = 0.6, total = height + buried;
  const Eigen::Vector3d foot(xy.x(), xy.y(), layout.ground().Height(xy.x(), xy.y()) - buried);
  const std::string name = "pole" + std::to_string(index);
  layout.Place({RoundSolid(GeomType::kCylinder, name, foot + 0.5 * total * axis, ZTo(axis),
                           Eigen::Vector3d(radius, 0.5 * total, 0), materials::kPole)},
               layout.AddStructure(StructureKind::kPole, name));
}

// a free-standing broken wall: stepped segments, footing in the ground, maybe leaning
void AddBrokenWall(Layout& layout, RandomStream& rng, const WorldSpec& spec, int index) {
  const double length = Between(rng, 2.0, 7.0);
  Eigen::Vector2d xy;
  if (!FreeSpot(layout, rng, spec, 0.5 * length + 0.5, &xy)) return;
  Reserve(layout, xy, 0.5 * length + 0.3);
  const double heading = Between(rng, 0, M_PI), lean = Between(rng, -12, 12) * kDeg;
  const Eigen::Vector3d dir(std::cos(heading), std::sin(heading), 0);
  Eigen::Matrix3d R;  // x along the wall, y up (leaning), z through the wall
  R.col(0) = dir;
  R.col(1) = Eigen::AngleAxisd(lean, dir) * Eigen::Vector3d::UnitZ();
  R.col(2) = R.col(0).cross(R.col(1));
  const Eigen::Quaterniond q(R);
  const int segments = IntBetween(rng, 2, 4);
  const double seg = length / segments, buried = 0.3;
  std::vector<Solid> wall;
  for (int k = 0; k < segments; ++k) {
    const double height = Between(rng, 0.6, std::min(3.0, spec.wall_height_max)) + buried;
    const Eigen::Vector3d base =
        Eigen::Vector3d(xy.x(), xy.y(), 0) + dir * ((k + 0.5) * seg - 0.5 * length);
    const double ground = layout.ground().Height(base.x(), base.y()) - buried;
    wall.push_back(BoxSolid("bwall" + std::to_string(index) + "_" + std::to_string(k),
                            Eigen::Vector3d(base.x(), base.y(), ground) + R.col(1) * 0.5 * height,
                            q, Eigen::Vector3d(0.5 * seg, 0.5 * height, 0.5 * spec.wall_thickness),
                            Chance(rng, 0.5) ? materials::kBrick : materials::kConcrete));
  }
  layout.Place(wall, layout.AddStructure(StructureKind::kWall, "bwall" + std::to_string(index)));
}

}  // namespace

void AddClutter(Layout& layout, const WorldSpec& spec) {
  RandomStream cars(spec.seed, "worlds/cars");
  for (int i = 0; i < spec.cars(); ++i) AddCar(layout, cars, spec, i);
  RandomStream trees(spec.seed, "worlds/trees");
  for (int i = 0; i < spec.trees(); ++i) AddTree(layout, trees, spec, i);
  RandomStream poles(spec.seed, "worlds/poles");
  for (int i = 0; i < spec.poles(); ++i) AddPole(layout, poles, spec, i);
  RandomStream walls(spec.seed, "worlds/broken_walls");
  for (int i = 0; i < spec.broken_walls(); ++i) AddBrokenWall(layout, walls, spec, i);
}

}  // namespace lander::worlds
