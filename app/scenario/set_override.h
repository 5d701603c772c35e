#pragma once

#include <string>
#include <vector>

#include "app/scenario/scenario.h"
#include "app/scenario/yaml_tree.h"

namespace lander::scenario {

// a scalar written where a section with a shorthand key is expected ("detector: px4") becomes
// the mapping it is short for ({kind: px4}), throughout the tree below `path`
void ExpandShorthands(Value& value, const std::string& path);

// "unknown key 'x' in section (did you mean y?)": the message for a key the schema lacks
std::string UnknownKeyMessage(const std::string& section, const std::string& key);

// applies the index-th (0-based) "path=value" override to the tree; a malformed argument, an
// unknown path or a value that is not YAML becomes a diagnostic located in the argument
void ApplySetOverride(Value& root, const std::string& argument, int index,
                      std::vector<Diagnostic>* diagnostics);

}  // namespace lander::scenario
