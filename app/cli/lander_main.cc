// lander: the one command-line program of the testbed.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "app/cli/detect_command.h"
#include "app/cli/fly_command.h"
#include "app/cli/mc_command.h"
#include "app/cli/run_command.h"
#include "app/cli/validate_command.h"
#include "app/cli/world_command.h"
#include "sim/mujoco_model.h"

int main(int argc, char** argv) {
  lander::sim::InstallMujocoHandlers();
  CLI::App app("lander: simulation-in-the-loop testbed for vision-based UAV landing on rubble");
  app.require_subcommand(1);
  namespace cli = lander::cli;
  const cli::Command commands[] = {
      cli::AddFlyCommand(app), cli::AddDetectCommand(app), cli::AddWorldCommand(app),
      cli::AddRunCommand(app), cli::AddMcCommand(app),     cli::AddValidateCommand(app),
  };

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // one clear line naming the option, exit status 2, before anything is written
    std::fprintf(stderr, "lander: %s\n", e.what());
    std::fprintf(stderr, "run 'lander --help' or 'lander SUBCOMMAND --help' for the options\n");
    return 2;
  }

  try {
    for (const cli::Command& command : commands) {
      if (command.app->parsed()) return command.run();
    }
    return 2;  // unreachable: require_subcommand(1) has thrown already
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lander: %s\n", e.what());
    return 1;
  }
}
