#pragma once

#include "app/cli/command.h"

namespace lander::cli {

// registers `lander validate FILE [--set path=value]... [--seed N]`: loads the scenario and
// prints every problem as FILE:LINE:COLUMN: message (exit 2), or one OK line (exit 0).
// `lander validate --schema` prints the key reference of scenarios/README.md
Command AddValidateCommand(CLI::App& app);

}  // namespace lander::cli
