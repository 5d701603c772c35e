#pragma once

#include "app/cli/command.h"

namespace lander::cli {

// registers `lander run`: fly one scenario headless with the whole on-board stack, score the
// landing on ground truth, write DIR/result.json and the artifacts
Command AddRunCommand(CLI::App& app);

}  // namespace lander::cli
