#pragma once

#include "app/cli/command.h"

namespace lander::cli {

// registers `lander world`: generate (or import) a world, write it with its ground truth, a
// preview and one stereo frame
Command AddWorldCommand(CLI::App& app);

}  // namespace lander::cli
