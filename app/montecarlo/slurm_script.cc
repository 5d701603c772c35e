#include "app/montecarlo/slurm_script.h"

#include <algorithm>
#include <regex>

#include "core/number_text.h"
#include "core/validation.h"

namespace lander::montecarlo {
namespace {

// sbatch options the scripts set themselves; the ones with an option of their own name it
struct Reserved {
  const char* long_name;
  char short_name;
  const char* instead;
};
constexpr Reserved kReserved[] = {
    {"--array", 'a', "--shards"},
    {"--cpus-per-task", 'c', "--jobs"},
    {"--time", 't', "--time"},
    {"--partition", 'p', "--partition"},
    {"--output", 'o', ""},
    {"--error", 'e', ""},
    {"--chdir", 'D', ""},
    {"--dependency", 'd', ""},
    {"--ntasks", 'n', ""},
    {"--hold", 'H', ""},
    {"--open-mode", 0, ""},
    {"--parsable", 0, ""},
    {"--wrap", 0, ""},
    {"--test-only", 0, ""},
    {"--kill-on-invalid-dep", 0, ""},
};

// the reserved option an sbatch argument sets, or nullptr. sbatch takes unique prefixes of long
// names, so "--part=x" is --partition too
const Reserved* ReservedOption(const std::string& option) {
  if (option.size() >= 2 && option[0] == '-' && option[1] != '-') {
    for (const Reserved& r : kReserved) {
      if (r.short_name != 0 && option[1] == r.short_name) return &r;
    }
    return nullptr;
  }
  const std::string name = option.substr(0, option.find_first_of("= "));
  for (const Reserved& r : kReserved) {
    const std::string full = r.long_name;
    if (name == full || (name.size() >= 4 && full.rfind(name, 0) == 0)) return &r;
  }
  return nullptr;
}

std::string ScenarioStem(const std::string& scenario) {
  std::string stem = std::filesystem::path(scenario).stem().string();
  for (char& ch : stem) {
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-' && ch != '_') ch = '_';
  }
  return stem.empty() ? "batch" : stem;
}

std::string AxisText(const VariantAxis& axis) {
  std::string text = axis.path + "=";
  for (size_t i = 0; i < axis.values.size(); ++i) {
    if (i > 0) text += ',';
    text += axis.values[i];
  }
  return text;
}

// the #SBATCH lines both jobs share
std::string CommonLines(const SlurmOptions& slurm, const ScriptPaths& paths) {
  std::string lines;
  if (!slurm.time_limit.empty()) lines += "#SBATCH --time=" + slurm.time_limit + "\n";
  if (!slurm.partition.empty()) lines += "#SBATCH --partition=" + slurm.partition + "\n";
  lines += "#SBATCH --chdir=" + paths.workdir + "\n";
  lines += "#SBATCH --open-mode=append\n";
  for (const std::string& option : slurm.sbatch_options) lines += "#SBATCH " + option + "\n";
  return lines;
}

// the first line of a task's log: which attempt of what, where and when
std::string Banner(const std::string& what) {
  return "echo \"lander mc submit: " + what +
         ", job ${SLURM_JOB_ID} on $(hostname) at $(date -u +%Y-%m-%dT%H:%M:%SZ)\"\n";
}

}  // namespace

bool IsSlurmTime(const std::string& text) {
  static const std::regex kForms(
      R"((\d+)|(\d+):(\d+)|(\d+):(\d+):(\d+)|(\d+)-(\d+)|(\d+)-(\d+):(\d+)|(\d+)-(\d+):(\d+):(\d+))");
  if (text.size() > 20 || !std::regex_match(text, kForms)) return false;
  // zero would mean "no limit" to some sites and "none at all" to others: refuse it
  return std::any_of(text.begin(), text.end(), [](char ch) { return ch >= '1' && ch <= '9'; });
}

std::string ShellQuote(const std::string& text) {
  const bool safe = !text.empty() && std::all_of(text.begin(), text.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) ||
           std::string("_-./=:,+@%").find(ch) != std::string::npos;
  });
  if (safe) return text;
  std::string quoted = "'";
  for (char ch : text) quoted += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return quoted + "'";
}

std::string ShellCommand(const std::vector<std::string>& words) {
  std::string line;
  for (const std::string& w : words) {
    if (!line.empty()) line += ' ';
    line += ShellQuote(w);
  }
  return line;
}

std::string SlurmOptions::Validate() const {
  if (shards < 1) return FieldError("shards (--shards)", shards, "must be >= 1");
  if (!time_limit.empty() && !IsSlurmTime(time_limit))
    return "time_limit (--time) = " + time_limit +
           ": expected MM, MM:SS, HH:MM:SS, D-HH, D-HH:MM or D-HH:MM:SS (not zero)";
  static const std::regex kPartition(R"([A-Za-z0-9_.-]+(,[A-Za-z0-9_.-]+)*)");
  if (!partition.empty() && !std::regex_match(partition, kPartition))
    return "partition (--partition) = " + partition +
           ": expected a partition name (letters, digits, _ . -)";
  for (const std::string& option : sbatch_options) {
    if (option.empty() || option[0] != '-')
      return "sbatch_options (--sbatch-option): '" + option +
             "' is not an sbatch option (e.g. --mem=8G)";
    if (option.find_first_of("\n\r") != std::string::npos)
      return "sbatch_options (--sbatch-option): '" + option + "' spans lines";
    if (const Reserved* r = ReservedOption(option)) {
      return "sbatch_options (--sbatch-option): '" + option + "' sets " + r->long_name +
             (*r->instead ? std::string(": give it as ") + r->instead
                          : std::string(", which lander mc submit sets itself"));
    }
  }
  return "";
}

std::vector<std::string> ShardArguments(const BatchOptions& batch) {
  std::vector<std::string> args = {"mc",      batch.scenario,
                                   "--runs",  std::to_string(batch.runs),
                                   "--jobs",  std::to_string(batch.jobs),
                                   "--seed0", std::to_string(batch.seed0)};
  for (const std::string& set : batch.sets) args.insert(args.end(), {"--set", set});
  if (batch.compare) args.insert(args.end(), {"--compare", AxisText(*batch.compare)});
  if (batch.sweep) args.insert(args.end(), {"--sweep", AxisText(*batch.sweep)});
  args.insert(args.end(), {"--timeout", NumberText(batch.timeout_s), "--memory-limit-mb",
                           NumberText(batch.memory_limit_mb), "--keep", KeepName(batch.keep),
                           "--progress", "lines"});
  if (batch.episode_command != BatchOptions{}.episode_command)
    args.insert(args.end(), {"--episode-command", batch.episode_command});
  args.push_back("--resume");
  return args;
}

std::string ArrayScript(const BatchOptions& batch, const SlurmOptions& slurm,
                        const ScriptPaths& paths) {
  const std::string m = std::to_string(slurm.shards);
  std::string script = "#!/bin/bash\n";
  script += "# lander mc submit: " + batch.scenario + " (" + std::to_string(batch.runs) +
            " runs from seed " + std::to_string(batch.seed0) + ") as " + m +
            " shards, one per array task:\n# task K runs `lander mc --shard K/" + m +
            "` into shardK/ of the batch directory\n";
  script += "#SBATCH --job-name=lander-mc-" + ScenarioStem(batch.scenario) + "\n";
  script += "#SBATCH --array=" + ArrayList([&] {
              std::vector<int> all(slurm.shards);
              for (int k = 0; k < slurm.shards; ++k) all[k] = k + 1;
              return all;
            }()) +
            "\n";
  script += "#SBATCH --ntasks=1\n";
  script += "#SBATCH --cpus-per-task=" + std::to_string(batch.jobs) + "\n";
  script += "#SBATCH --output=" + (paths.layout.Logs() / "shard%a.log").string() + "\n";
  script += "#SBATCH --requeue\n";
  script += CommonLines(slurm, paths);
  script += "set -euo pipefail\n";
  script += Banner("shard ${SLURM_ARRAY_TASK_ID}/" + m);
  script +=
      "# M is fixed here, not SLURM_ARRAY_TASK_COUNT: a resubmission runs only some of the tasks\n"
      "# --resume: a requeued or resubmitted task continues its shard (a fresh one just starts)\n";
  std::vector<std::string> words = {paths.lander};
  const std::vector<std::string> args = ShardArguments(batch);
  words.insert(words.end(), args.begin(), args.end());
  script += "exec " + ShellCommand(words) + " \\\n  --shard \"${SLURM_ARRAY_TASK_ID}/" + m +
            "\" --out " + ShellQuote((paths.layout.dir / "shard").string()) +
            "\"${SLURM_ARRAY_TASK_ID}\"\n";
  return script;
}

std::string MergeScript(const BatchOptions& batch, const SlurmOptions& slurm,
                        const ScriptPaths& paths) {
  std::string script = "#!/bin/bash\n";
  script += "# lander mc submit: merges the " + std::to_string(slurm.shards) +
            " shard directories into merged/ once every array task has succeeded\n";
  script += "#SBATCH --job-name=lander-mc-" + ScenarioStem(batch.scenario) + "-merge\n";
  script += "#SBATCH --ntasks=1\n";
  script += "#SBATCH --cpus-per-task=1\n";
  script += "#SBATCH --output=" + (paths.layout.Logs() / "merge.log").string() + "\n";
  // a failed or cancelled shard makes the dependency unsatisfiable: leave the queue at once
  // rather than wait there forever; a resubmission brings a new merge job
  script += "#SBATCH --kill-on-invalid-dep=yes\n";
  script += CommonLines(slurm, paths);
  script += "set -euo pipefail\n";
  script += Banner("merge");
  std::vector<std::string> words = {paths.lander, "mc", "merge"};
  for (int k = 1; k <= slurm.shards; ++k) words.push_back(paths.layout.Shard(k).string());
  words.insert(words.end(), {"--out", paths.layout.Merged().string()});
  script += "exec " + ShellCommand(words) + "\n";
  return script;
}

}  // namespace lander::montecarlo
