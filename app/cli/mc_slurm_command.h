#pragma once

#include <memory>
#include <string>

#include "app/cli/command.h"
#include "app/montecarlo/batch_options.h"
#include "app/montecarlo/slurm_script.h"

namespace lander::cli {

// what `lander mc submit` and `lander mc status` read besides the options of `lander mc`
struct McSlurmArguments {
  montecarlo::SlurmOptions slurm;
  bool dry_run = false;
  std::string status_dir;
};

// the two subcommands, registered under `lander mc`
struct McSlurmCommands {
  CLI::App* submit = nullptr;  // takes every option of `lander mc` too (it falls through)
  CLI::App* status = nullptr;
  std::shared_ptr<McSlurmArguments> args;
};
McSlurmCommands AddMcSlurmCommands(CLI::App* mc);

// `lander mc submit`: the batch the `lander mc` options describe, as a Slurm job array
int RunMcSubmit(const McSlurmCommands& commands, const montecarlo::BatchOptions& batch);

// `lander mc status DIR`: per-shard progress from the directories alone
int RunMcStatus(const McSlurmCommands& commands);

}  // namespace lander::cli
