#pragma once

#include "sim/cli/command.h"

namespace lander::sim::cli {

// registers `lander run`: fly one scenario headless with the whole on-board stack, score the
// landing on ground truth, write DIR/result.json and the artifacts
Command AddRunCommand(CLI::App& app);

}  // namespace lander::sim::cli
