#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/scenario/scenario.h"
#include "worlds/structure.h"

namespace lander::scenario {

// what is wrong with a designated structure: the key it concerns and the message naming it
struct TargetProblem {
  std::string key;  // e.g. "mission.trigger.target.index"
  std::string message;
};

// resolves the operator's designation against the structures of the world's ground truth:
// building: the index-th building by the distance of its centre from the launch point (the W
// origin), 0 the nearest; pile / any_structure: the one whose footprint is nearest the point
// (0 inside it), ties to the nearer centre, then the lower id. fills structure_id, centre_W,
// radius and ground_z; nullopt when it resolves, else the problem
std::optional<TargetProblem> ResolveTarget(const std::vector<worlds::Structure>& structures,
                                           StructureTarget& target);

}  // namespace lander::scenario
