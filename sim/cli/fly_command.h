#pragma once

#include "sim/cli/command.h"

namespace lander::sim::cli {

// registers `lander fly` on app
Command AddFlyCommand(CLI::App& app);

}  // namespace lander::sim::cli
