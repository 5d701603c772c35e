#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace lander::sim::cli {

// registers `lander fly` on app; the returned callable runs it after a successful parse and
// gives the process exit status
std::function<int()> AddFlyCommand(CLI::App& app);

}  // namespace lander::sim::cli
