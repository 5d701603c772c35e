// the two Slurm batch scripts of `lander mc submit`: a job array with one shard of the batch per
// task, and the merge job that runs after it
#pragma once

#include <string>
#include <vector>

#include "app/montecarlo/batch_options.h"
#include "app/montecarlo/submit_record.h"

namespace lander::montecarlo {

// how a batch is spread over a Slurm cluster
struct SlurmOptions {
  int shards = 1;          // M: array tasks; task K runs `lander mc --shard K/M` (1..runs)
  std::string time_limit;  // per task, in Slurm's form (MM, MM:SS, HH:MM:SS, D-HH, D-HH:MM,
                           // D-HH:MM:SS); "" = the partition's default limit
  std::string partition;   // partition (or comma-separated list); "" = the cluster's default
  std::vector<std::string> sbatch_options;  // extra `#SBATCH` lines of both jobs, e.g. --mem=8G

  std::string Validate() const;  // "" or the offending option and why
};

// what the scripts name besides the options: absolute paths, fixed at submission
struct ScriptPaths {
  std::string lander;   // the lander binary the tasks run (the submitting one)
  std::string workdir;  // where the tasks start: relative scenario paths resolve here
  SubmitLayout layout;  // the batch directory
};

// true for Slurm's time forms above (not zero); "" is not a time
bool IsSlurmTime(const std::string& text);

// text as one shell word: bare when it is only safe characters, else single-quoted
std::string ShellQuote(const std::string& text);

// the words as one shell command line, each quoted as needed
std::string ShellCommand(const std::vector<std::string>& words);

// the `lander mc` arguments (after the program) of every shard but --shard and --out: the same
// batch as `lander mc` with these options, and --resume, so a requeued task continues its shard
std::vector<std::string> ShardArguments(const BatchOptions& batch);

// the job array: task K runs shard K/M into layout.Shard(K), its output appended to
// layout.Logs()/shardK.log
std::string ArrayScript(const BatchOptions& batch, const SlurmOptions& slurm,
                        const ScriptPaths& paths);

// the merge job: `lander mc merge` of every shard directory into layout.Merged()
std::string MergeScript(const BatchOptions& batch, const SlurmOptions& slurm,
                        const ScriptPaths& paths);

}  // namespace lander::montecarlo
