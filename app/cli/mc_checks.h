#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "app/cli/command.h"
#include "app/montecarlo/check_options.h"

namespace lander::cli {

// --gate (repeatable), --baseline DIR and --junit FILE on a `lander mc` command, filling checks
// (with the failure reasons a failures.<reason> gate may name)
void AddCheckOptions(CLI::App* command, montecarlo::CheckOptions* checks);

// registers `lander mc compare DIR_A DIR_B` below `lander mc`: the paired comparison of two
// finished batches (A the baseline), with gates and JUnit, without running anything
Command AddMcCompareCommand(CLI::App* mc);

}  // namespace lander::cli
