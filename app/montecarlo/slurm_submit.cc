#include "app/montecarlo/slurm_submit.h"

#include <cstdio>
#include <filesystem>

#include "app/montecarlo/program_run.h"
#include "app/montecarlo/results_log.h"
#include "app/montecarlo/shard_status.h"

namespace lander::montecarlo {
namespace {

namespace fs = std::filesystem;

int BadOption(const std::string& message) {
  std::fprintf(stderr, "lander mc submit: %s\n", message.c_str());
  return 2;
}

int SchedulerFailure(const std::string& message) {
  std::fprintf(stderr, "lander mc submit: %s\n", message.c_str());
  return 1;
}

// #SBATCH lines split on blanks and --output expands %: such paths cannot be named there
std::string UnsafePathError(const std::string& what, const std::string& path) {
  if (path.find_first_of(" \t\n\r'\"\\%") == std::string::npos) return "";
  return what + " " + path +
         ": has a blank, quote, backslash or % that an #SBATCH line cannot hold";
}

// "123" or "123;cluster" (sbatch --parsable) -> "123"; "" when it is no job id
std::string ParseJobId(const std::string& out) {
  std::string id = out.substr(0, out.find_first_of(";\n"));
  const bool digits = !id.empty() && id.find_first_not_of("0123456789") == std::string::npos;
  return digits ? id : "";
}

// an sbatch refusal is the user's to fix (exit 2) when it names something they chose
int SbatchRefused(const SlurmOptions& slurm, int jobs, const std::string& what,
                  const ProgramResult& r) {
  const std::string line = r.LastErrorLine();
  const auto says = [&](const char* text) {
    return r.err.find(text) != std::string::npos || r.out.find(text) != std::string::npos;
  };
  if (says("Invalid partition name") || says("invalid partition")) {
    if (slurm.partition.empty())
      return BadOption("this cluster has no default partition: name one with --partition (" + line +
                       ")");
    return BadOption("--partition " + slurm.partition + ": no such partition on this cluster (" +
                     line + ")");
  }
  if (says("time limit"))
    return BadOption("--time " + slurm.time_limit + ": the partition refuses it (" + line + ")");
  if (says("Requested node configuration is not available") ||
      says("Requested partition configuration not available"))
    return BadOption("no node of the cluster can run a task as asked (--jobs " +
                     std::to_string(jobs) +
                     " CPUs per task, --partition, --sbatch-option): " + line);
  if (says("unrecognized option") || says("invalid option") || says("Invalid account") ||
      says("Invalid qos"))
    return BadOption("--sbatch-option: sbatch refuses it (" + line + ")");
  return SchedulerFailure("could not submit the " + what + " (exit " + std::to_string(r.exit_code) +
                          "): " + line);
}

// removes what a failed submission made, so the directory is as it was before
class Undo {
 public:
  void Created(const fs::path& path) { made_.push_back(path); }
  void Cancel(const std::string& job) { jobs_.push_back(job); }
  void Keep() {
    made_.clear();
    jobs_.clear();
  }
  ~Undo() {
    for (const std::string& job : jobs_) RunProgram({"scancel", job});
    std::error_code ignored;
    for (auto it = made_.rbegin(); it != made_.rend(); ++it) fs::remove_all(*it, ignored);
  }

 private:
  std::vector<fs::path> made_;
  std::vector<std::string> jobs_;
};

// writes text to path (0755: the scripts can also be run by hand) and notes it for undoing
void WriteScript(const fs::path& path, const std::string& text, Undo& undo) {
  undo.Created(path);
  WriteFileAtomically(path, text);
  fs::permissions(path, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                            fs::perms::others_read | fs::perms::others_exec);
}

// what one `lander mc submit` works on, gathered before anything is written
struct Context {
  ScriptPaths paths;
  Manifest manifest;                   // the whole batch
  std::vector<int> tasks;              // the array's task ids = the shards to run; may be empty
  std::optional<SubmitRecord> record;  // the earlier submissions (--resume)
  fs::path array_path, merge_path;     // where the scripts go before they are submitted
};

// absolute paths for the scripts; an exit status when one cannot be named in them
std::optional<int> ResolvePaths(const SubmitOptions& options, ScriptPaths* paths) {
  paths->layout.dir = fs::absolute(options.batch.out).lexically_normal();
  if (!paths->layout.dir.has_filename()) paths->layout.dir = paths->layout.dir.parent_path();
  paths->workdir = fs::current_path().string();
  paths->lander = options.lander.empty() ? fs::read_symlink("/proc/self/exe").string()
                                         : fs::absolute(options.lander).string();
  for (const auto& [what, path] :
       {std::pair<std::string, std::string>{"--out", paths->layout.dir.string()},
        {"the working directory", paths->workdir},
        {"the lander binary", paths->lander}}) {
    if (const std::string e = UnsafePathError(what, path); !e.empty()) return BadOption(e);
  }
  return std::nullopt;
}

// which shards go: all of a new batch; the unfinished ones of a resubmitted one (then it must be
// the same batch). an exit status when there is nothing to submit or the directory is wrong
std::optional<int> ChooseTasks(const SubmitOptions& options, Context* c) {
  const SubmitLayout& layout = c->paths.layout;
  std::error_code ec;
  if (!options.batch.resume) {
    if (fs::exists(layout.dir, ec) && !fs::is_empty(layout.dir, ec))
      return BadOption("--out " + layout.dir.string() +
                       " already holds files: choose another --out, or add --resume to "
                       "resubmit the unfinished shards of the batch in it");
    for (int k = 1; k <= options.slurm.shards; ++k) c->tasks.push_back(k);
    return std::nullopt;
  }
  std::string error;
  c->record = ReadSubmitRecord(layout, &error);
  if (!c->record) return BadOption("--resume: " + error);
  if (!c->record->batch.SameBatch(c->manifest) || c->record->batch.runs != c->manifest.runs ||
      c->record->shards != options.slurm.shards)
    return BadOption("--resume: " + layout.Record().string() +
                     " describes another batch (scenario, --runs, --seed0, --set, "
                     "--compare/--sweep or --shards differ)");
  const std::optional<BatchProgress> progress = ReadProgress(layout.dir, &error);
  if (!progress) return BadOption("--resume: " + error);
  for (const ShardProgress& s : progress->shards) {
    if (s.state == ShardState::kUnreadable)
      return BadOption("--resume: shard " + std::to_string(s.shard.index) + ": " + s.problem);
  }
  c->tasks = UnfinishedShards(*progress);
  if (c->tasks.empty() && progress->merged == progress->Planned()) {
    std::printf("lander mc submit: every shard is complete and merged in %s: nothing to submit\n",
                layout.Merged().c_str());
    return 0;
  }
  return std::nullopt;
}

std::vector<std::string> ArrayCommand(const SubmitOptions& options, const Context& c) {
  std::vector<std::string> command = {"sbatch", "--parsable", "--hold"};
  if (options.batch.resume) command.push_back("--array=" + ArrayList(c.tasks));
  return command;
}

void PrintDryRun(const SubmitOptions& options, const Context& c, const std::string& array_text,
                 const std::string& merge_text) {
  const SubmitLayout& layout = c.paths.layout;
  std::printf("# %s\n%s\n# %s\n%s\n", layout.ArrayScript().c_str(), array_text.c_str(),
              layout.MergeScript().c_str(), merge_text.c_str());
  std::printf(
      "# lander mc submit --dry-run: nothing written or submitted. without --dry-run the two\n"
      "# scripts above are written and submitted with\n");
  if (!c.tasks.empty()) {
    std::printf("#   %s %s\n", ShellCommand(ArrayCommand(options, c)).c_str(),
                layout.ArrayScript().c_str());
    std::printf("#   sbatch --parsable --dependency=afterok:<array job> %s\n",
                layout.MergeScript().c_str());
    std::printf("#   scontrol release <array job>\n");
  } else {
    std::printf("#   sbatch --parsable %s\n", layout.MergeScript().c_str());
  }
  std::printf("# merged result: %s\n", layout.Merged().c_str());
}

// the previous array may still run some shards: the new tasks wait until it has ended, so no
// shard ever runs twice at once. sets *array_job to the one to wait for ("" for none)
std::optional<int> StillQueuedArray(const std::optional<Submission>& previous, const Context& c,
                                    std::string* array_job) {
  if (!previous || previous->array_job.empty() || c.tasks.empty()) return std::nullopt;
  const ProgramResult queued = RunProgram({"squeue", "-h", "-j", previous->array_job, "-o", "%i"});
  const bool gone = !queued.ok() && queued.err.find("Invalid job id") != std::string::npos;
  if (!queued.ok() && !gone)
    return SchedulerFailure("squeue cannot tell whether array job " + previous->array_job +
                            " still runs (exit " + std::to_string(queued.exit_code) +
                            "): " + queued.LastErrorLine());
  if (queued.ok() && queued.out.find_first_not_of(" \n") != std::string::npos)
    *array_job = previous->array_job;
  return std::nullopt;
}

// sbatch --test-only asks the controller whether the jobs could run (partition, CPUs, memory,
// time, account) without making them: a held job is not checked until it is released
std::optional<int> TestOnly(const SubmitOptions& options, const Context& c) {
  std::vector<std::string> array = {"sbatch", "--test-only"};
  if (options.batch.resume) array.push_back("--array=" + ArrayList(c.tasks));
  array.push_back(c.array_path.string());
  for (const auto& [what, command] :
       {std::pair<std::string, std::vector<std::string>>{"job array", array},
        {"merge job", {"sbatch", "--test-only", c.merge_path.string()}}}) {
    if (what == "job array" && c.tasks.empty()) continue;
    const ProgramResult r = RunProgram(command);
    if (!r.ok()) return SbatchRefused(options.slurm, options.batch.jobs, what, r);
  }
  return std::nullopt;
}

// the array held, the merge job after it, then the array released: either both are in the queue
// or neither (undo cancels what was made). an exit status on failure
std::optional<int> SubmitJobs(const SubmitOptions& options, const Context& c,
                              const std::string& wait_for, Undo& undo, Submission* submission) {
  const SlurmOptions& slurm = options.slurm;
  const int jobs = options.batch.jobs;
  submission->shards = c.tasks;
  std::vector<std::string> merge_command = {"sbatch", "--parsable"};
  if (!c.tasks.empty()) {
    std::vector<std::string> command = ArrayCommand(options, c);
    if (!wait_for.empty()) command.push_back("--dependency=afterany:" + wait_for);
    command.push_back(c.array_path.string());
    const ProgramResult r = RunProgram(command);
    if (!r.ok()) return SbatchRefused(slurm, jobs, "job array", r);
    submission->array_job = ParseJobId(r.out);
    if (submission->array_job.empty())
      return SchedulerFailure("sbatch printed no job id for the array: '" + r.LastErrorLine() +
                              "'");
    undo.Cancel(submission->array_job);
    merge_command.push_back("--dependency=afterok:" + submission->array_job);
  }
  merge_command.push_back(c.merge_path.string());
  const ProgramResult merge = RunProgram(merge_command);
  if (!merge.ok()) return SbatchRefused(slurm, jobs, "merge job", merge);
  submission->merge_job = ParseJobId(merge.out);
  if (submission->merge_job.empty())
    return SchedulerFailure("sbatch printed no job id for the merge job: '" +
                            merge.LastErrorLine() + "'");
  undo.Cancel(submission->merge_job);
  if (!c.tasks.empty()) {
    const ProgramResult release = RunProgram({"scontrol", "release", submission->array_job});
    if (!release.ok()) return SbatchRefused(slurm, jobs, "job array (scontrol release)", release);
  }
  return std::nullopt;
}

void PrintSubmitted(const SubmitOptions& options, const Context& c, const Submission& submission,
                    const std::string& waited_for) {
  const SubmitLayout& layout = c.paths.layout;
  if (!c.tasks.empty()) {
    const std::string after =
        waited_for.empty() ? "" : ", after array job " + waited_for + " has ended";
    std::printf(
        "lander mc submit: array job %s: shards %s of %d (%zu episodes in all, --jobs %d per "
        "task)%s%s\n",
        submission.array_job.c_str(), ArrayList(c.tasks).c_str(), options.slurm.shards,
        PlanEpisodes(c.manifest).size(), options.batch.jobs,
        options.batch.resume ? ", resuming them" : "", after.c_str());
  }
  std::printf(
      "lander mc submit: merge job %s: runs %s\n", submission.merge_job.c_str(),
      c.tasks.empty() ? "now (every shard is complete)" : "once every array task has succeeded");
  std::printf("lander mc submit: merged result: %s (results.jsonl, summary, report.html)\n",
              layout.Merged().c_str());
  std::printf("lander mc submit: progress: lander mc status %s (logs in %s)\n", layout.dir.c_str(),
              layout.Logs().c_str());
}

}  // namespace

std::string SubmitOptions::Validate() const {
  if (const std::string e = batch.Validate(); !e.empty()) return e;
  if (const std::string e = slurm.Validate(); !e.empty()) return e;
  if (batch.out.empty()) return "out: must name the batch directory (--out)";
  if (batch.shard.count != 1)
    return "shard (--shard): lander mc submit makes the shards itself: give --shards M instead";
  if (slurm.shards > batch.runs)
    return "shards (--shards) = " + std::to_string(slurm.shards) +
           ": more than runs (--runs) = " + std::to_string(batch.runs) +
           ": a shard would hold no episode";
  return "";
}

int SubmitToSlurm(const SubmitOptions& options) {
  if (const std::string error = options.Validate(); !error.empty()) return BadOption(error);
  if (!fs::is_regular_file(options.batch.scenario))
    return BadOption("scenario " + options.batch.scenario + ": no such file");
  Context c;
  if (const std::optional<int> stop = ResolvePaths(options, &c.paths)) return *stop;
  c.manifest = MakeManifest(options.batch);
  if (const std::optional<int> stop = ChooseTasks(options, &c)) return *stop;
  const SubmitLayout& layout = c.paths.layout;
  const std::string array_text = ArrayScript(options.batch, options.slurm, c.paths);
  const std::string merge_text = MergeScript(options.batch, options.slurm, c.paths);
  if (options.dry_run) {
    PrintDryRun(options, c, array_text, merge_text);
    return 0;
  }

  if (!FindOnPath("sbatch"))
    return SchedulerFailure(
        "sbatch not found on PATH: submit from a machine with the Slurm client (package "
        "slurm-client), or see the scripts with --dry-run");
  // a copy: the record grows below
  const std::optional<Submission> previous = c.record && !c.record->submissions.empty()
                                                 ? std::optional(c.record->submissions.back())
                                                 : std::nullopt;
  std::string wait_for;
  if (const std::optional<int> stop = StillQueuedArray(previous, c, &wait_for)) return *stop;

  // a resubmission keeps the previous scripts until the new ones are in the queue
  const std::string suffix = options.batch.resume ? ".new" : "";
  c.array_path = layout.ArrayScript().string() + suffix;
  c.merge_path = layout.MergeScript().string() + suffix;
  Undo undo;
  std::error_code ec;
  if (!fs::exists(layout.dir, ec)) undo.Created(layout.dir);
  if (!fs::exists(layout.Logs(), ec)) undo.Created(layout.Logs());
  fs::create_directories(layout.Logs());
  WriteScript(c.array_path, array_text, undo);
  WriteScript(c.merge_path, merge_text, undo);
  if (const std::optional<int> stop = TestOnly(options, c)) return *stop;
  Submission submission;
  if (const std::optional<int> stop = SubmitJobs(options, c, wait_for, undo, &submission))
    return *stop;

  SubmitRecord record = c.record.value_or(SubmitRecord{c.manifest, options.slurm.shards, {}});
  record.submissions.push_back(submission);
  WriteFileAtomically(layout.Record(), record.ToJson().dump(2) + "\n");
  if (options.batch.resume) {
    fs::rename(c.array_path, layout.ArrayScript());
    fs::rename(c.merge_path, layout.MergeScript());
  }
  undo.Keep();
  // the previous merge job waits for an array that can no longer succeed: the new one replaces it
  if (previous && !previous->merge_job.empty())
    RunProgram({"scancel", "--state=PENDING", previous->merge_job});
  PrintSubmitted(options, c, submission, wait_for);
  return 0;
}

}  // namespace lander::montecarlo
