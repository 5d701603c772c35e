#pragma once

#include <string>
#include <utility>
#include <vector>

#include "app/scenario/scenario.h"

namespace lander::scenario {

// the file keys and values (YAML text) that ApplyRandomize drew for a scenario loaded with a
// seed: seed, world.seed, vehicle.start.*, wind.*, sensors.battery.initial_charge, faults.*,
// mission.trigger.time, each only when its randomize: key is on
std::vector<std::pair<std::string, std::string>> RandomizedKeys(const Scenario& randomized);

// the scenario as it ran: the file's YAML with the --set overrides and the randomize: draws
// written into it (each marked by a comment), so that loading this text without --seed gives
// the same options. `ran` is what LoadScenario(path, sets, seed) returned. "" when the file
// cannot be read again
std::string ScenarioAsRunYaml(const std::string& path, const std::vector<std::string>& sets,
                              const Scenario& ran, bool seeded);

}  // namespace lander::scenario
