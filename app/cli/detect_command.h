#pragma once

#include "app/cli/command.h"

namespace lander::cli {

// registers `lander detect`: the landing-site detector (paper or PX4 baseline) on one depth image
Command AddDetectCommand(CLI::App& app);

}  // namespace lander::cli
