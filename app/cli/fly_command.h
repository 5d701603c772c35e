#pragma once

#include "app/cli/command.h"

namespace lander::cli {

// registers `lander fly` on app
Command AddFlyCommand(CLI::App& app);

}  // namespace lander::cli
