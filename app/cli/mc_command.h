#pragma once

#include "app/cli/command.h"

namespace lander::cli {

// registers `lander mc`: Monte Carlo batches of `lander run` episodes (one process each) with
// statistics, plots and an HTML report, and `lander mc merge` for sharded batches
Command AddMcCommand(CLI::App& app);

}  // namespace lander::cli
