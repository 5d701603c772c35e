#pragma once

#include <string>
#include <vector>

namespace lander::scenario {

// the key reference of scenarios/README.md: one markdown table per section with every key's
// type, unit, default, range and meaning, generated from the schema (`lander validate --schema`)
std::string SchemaMarkdown();

// every key path of the schema ("sensors.gps.sigma_horizontal", ...)
std::vector<std::string> SchemaKeys();

}  // namespace lander::scenario
