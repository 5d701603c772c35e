#include "app/cli/mc_slurm_command.h"

#include <cstdio>

#include "app/montecarlo/shard_status.h"
#include "app/montecarlo/slurm_submit.h"

namespace lander::cli {

namespace mc = lander::montecarlo;

McSlurmCommands AddMcSlurmCommands(CLI::App* mc_app) {
  McSlurmCommands commands;
  commands.args = std::make_shared<McSlurmArguments>();
  McSlurmArguments& a = *commands.args;

  CLI::App* submit = mc_app->add_subcommand(
      "submit",
      "submit the batch to Slurm: a job array with one shard per task (each `lander mc --shard "
      "K/M --resume` into DIR/shardK) and a merge job into DIR/merged after it. takes every "
      "option of `lander mc` (SCENARIO, --runs, --jobs per task, --seed0, --set, --compare, "
      "--sweep, --timeout, ...); --out DIR is the batch directory, and --resume resubmits its "
      "unfinished shards");
  // the batch's own options (SCENARIO, --runs, ...) are those of `lander mc`
  submit->fallthrough();
  submit->add_option("--shards", a.slurm.shards, "M: array tasks, one shard of the batch each")
      ->capture_default_str();
  submit->add_option("--time", a.slurm.time_limit,
                     "time limit per task (MM, HH:MM:SS, D-HH:MM, ...; default: the partition's)");
  submit->add_option("--partition", a.slurm.partition,
                     "partition (default: the cluster's default partition)");
  submit->add_option("--sbatch-option", a.slurm.sbatch_options,
                     "an extra #SBATCH line for both jobs, e.g. --sbatch-option=--mem=8G; repeat "
                     "for more");
  submit->add_flag("--dry-run", a.dry_run,
                   "print both scripts and the sbatch commands; write and submit nothing");

  CLI::App* status = mc_app->add_subcommand(
      "status",
      "per-shard progress of a batch from its directories (not from Slurm): a `lander mc "
      "submit` directory, a folder of shard directories, or one batch directory");
  status->add_option("DIR", a.status_dir, "the batch directory")->required();

  commands.submit = submit;
  commands.status = status;
  return commands;
}

int RunMcSubmit(const McSlurmCommands& commands, const mc::BatchOptions& batch) {
  mc::SubmitOptions options;
  options.batch = batch;
  options.slurm = commands.args->slurm;
  options.dry_run = commands.args->dry_run;
  return mc::SubmitToSlurm(options);
}

int RunMcStatus(const McSlurmCommands& commands) {
  std::string error;
  const std::optional<mc::BatchProgress> progress =
      mc::ReadProgress(commands.args->status_dir, &error);
  if (!progress) {
    std::fprintf(stderr, "lander mc status: %s\n", error.c_str());
    return 2;
  }
  std::printf("%s", mc::ProgressText(*progress).c_str());
  return 0;
}

}  // namespace lander::cli
