#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace lander::cli {

// one `lander` subcommand: its CLI11 app, and what runs it after a successful parse
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;  // returns the process exit status
};

}  // namespace lander::cli
