#pragma once

#include "sim/cli/command.h"

namespace lander::sim::cli {

// registers `lander detect`: the landing-site detector (paper or PX4 baseline) on one depth image
Command AddDetectCommand(CLI::App& app);

}  // namespace lander::sim::cli
