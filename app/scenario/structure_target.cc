#include "app/scenario/structure_target.h"

#include <algorithm>
#include <sstream>

namespace lander::scenario {
namespace {

void Resolve(const worlds::Structure& s, StructureTarget& target) {
  target.structure_id = s.id;
  target.centre_W = s.centre;
  target.radius = s.radius;
  target.ground_z = s.ground_height;
}

}  // namespace

std::optional<TargetProblem> ResolveTarget(const std::vector<worlds::Structure>& structures,
                                           StructureTarget& target) {
  using worlds::StructureKind;
  if (target.kind == TargetStructureKind::kNone) return std::nullopt;
  if (structures.empty()) {
    return TargetProblem{"mission.trigger.target.kind",
                         "bad target: mission.trigger.target: the world has no structures"};
  }
  if (target.kind == TargetStructureKind::kBuilding && !target.building_nearest) {
    std::vector<const worlds::Structure*> buildings;
    for (const worlds::Structure& s : structures) {
      if (s.kind == StructureKind::kBuilding) buildings.push_back(&s);
    }
    // by distance from the launch point, ties to the lower id (the order of placement)
    std::stable_sort(buildings.begin(), buildings.end(),
                     [](const worlds::Structure* a, const worlds::Structure* b) {
                       return a->centre.norm() < b->centre.norm();
                     });
    if (target.index < 0 || target.index >= static_cast<int>(buildings.size())) {
      std::ostringstream out;
      out << "bad target: mission.trigger.target.index = " << target.index << ": ";
      if (buildings.empty()) {
        out << "the world has no building";
      } else if (buildings.size() == 1) {
        out << "past the last building (the world has 1 building: index 0)";
      } else {
        out << "past the last building (the world has " << buildings.size()
            << " buildings: index 0.." << buildings.size() - 1 << ")";
      }
      return TargetProblem{"mission.trigger.target.index", out.str()};
    }
    Resolve(*buildings[target.index], target);
    return std::nullopt;
  }
  // the structure of the kind nearest the point: the least gap, then the nearest centre
  const std::optional<StructureKind> only =
      target.kind == TargetStructureKind::kPile       ? std::optional(StructureKind::kPile)
      : target.kind == TargetStructureKind::kBuilding ? std::optional(StructureKind::kBuilding)
                                                      : std::nullopt;
  const worlds::Structure* best = nullptr;
  double best_gap = 0.0, best_centre = 0.0;
  for (const worlds::Structure& s : structures) {
    if (only && s.kind != *only) continue;
    const double gap = s.DistanceTo(target.nearest);
    const double centre = (s.centre - target.nearest).norm();
    if (!best || gap < best_gap || (gap == best_gap && centre < best_centre)) {
      best = &s;
      best_gap = gap;
      best_centre = centre;
    }
  }
  if (!best) {
    const std::string kind = only == StructureKind::kPile ? "pile" : "building";
    return TargetProblem{
        "mission.trigger.target.kind",
        "bad target: mission.trigger.target.kind = " + kind + ": the world has no " + kind};
  }
  Resolve(*best, target);
  return std::nullopt;
}

}  // namespace lander::scenario
