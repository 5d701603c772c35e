// lander mc submit and lander mc status without a cluster: the scripts run by bash with the
// variables Slurm would set, a stand-in sbatch/scontrol/scancel/squeue on PATH that logs its calls
// (and fails when told to), and shard directories made by batches of fake_episode.
// tests/slurm runs the same against a real one-node cluster
#include "app/montecarlo/slurm_submit.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <fstream>

#include "app/montecarlo/batch.h"
#include "app/montecarlo/program_run.h"
#include "app/montecarlo/results_log.h"
#include "app/montecarlo/shard_status.h"
#include "tests/support/mc_files.h"

namespace lander::montecarlo {
namespace {

namespace fs = std::filesystem;
using test_support::ReadText;

fs::path FreshDir(const std::string& name) {
  return test_support::FreshDir("lander_mc_slurm_test", name);
}

void WriteExecutable(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
  fs::permissions(path, fs::perms::owner_all);
}

// sbatch, scontrol, scancel and squeue in dir/bin, on PATH while it lives. each appends its
// arguments as one line to dir/calls; sbatch --parsable prints job ids 101, 102, ...; an sbatch
// call whose arguments contain dir/sbatch_fail_when fails with dir/sbatch_error; squeue prints
// dir/squeue_out
class FakeSlurm {
 public:
  explicit FakeSlurm(const fs::path& dir, bool with_sbatch = true) : dir_(dir) {
    fs::create_directories(dir / "bin");
    const std::string log =
        "echo \"$(basename \"$0\") $*\" >> '" + (dir / "calls").string() + "'\n";
    if (with_sbatch) {
      WriteExecutable(
          dir / "bin/sbatch",
          "#!/bin/bash\n" + log + "d='" + dir.string() +
              "'\nif [[ -f $d/sbatch_fail_when && \"$*\" == *\"$(cat \"$d/sbatch_fail_when\")\"* "
              "]]; "
              "then\n  cat \"$d/sbatch_error\" >&2; exit 1\nfi\n"
              "if [[ $1 == --test-only ]]; then echo 'sbatch: Job 1 to start now' >&2; exit 0; fi\n"
              "echo $((100 + $(grep -c '^sbatch --parsable' \"$d/calls\")))\n");
    }
    WriteExecutable(dir / "bin/scontrol", "#!/bin/bash\n" + log);
    WriteExecutable(dir / "bin/scancel", "#!/bin/bash\n" + log);
    WriteExecutable(dir / "bin/squeue", "#!/bin/bash\n" + log + "cat '" +
                                            (dir / "squeue_out").string() + "' 2>/dev/null\n");
    old_path_ = std::getenv("PATH");
    // the fakes first; without sbatch, nothing but them (a real sbatch may be in /usr/bin)
    const std::string bin = (dir / "bin").string();
    ::setenv("PATH", (with_sbatch ? bin + ":/usr/bin:/bin" : bin).c_str(), 1);
  }
  ~FakeSlurm() { ::setenv("PATH", old_path_.c_str(), 1); }

  void FailSbatchWhen(const std::string& arguments, const std::string& error) {
    std::ofstream(dir_ / "sbatch_fail_when") << arguments;
    std::ofstream(dir_ / "sbatch_error") << error << "\n";
  }
  void SqueueOutput(const std::string& text) { std::ofstream(dir_ / "squeue_out") << text; }

  // every call, or those but the sbatch --test-only checks
  std::vector<std::string> Calls(bool with_tests = false) const {
    std::vector<std::string> lines;
    std::ifstream in(dir_ / "calls");
    for (std::string line; std::getline(in, line);) {
      if (with_tests || line.rfind("sbatch --test-only", 0) != 0) lines.push_back(line);
    }
    return lines;
  }

 private:
  fs::path dir_;
  std::string old_path_;
};

std::string WriteFakeScenario(const fs::path& dir) {
  const fs::path path = dir / "fake_scenario.json";
  std::ofstream(path) << R"({"fail": [3]})";
  return path.string();
}

SubmitOptions Options(const fs::path& dir, int runs, int shards) {
  SubmitOptions o;
  o.batch.scenario = WriteFakeScenario(dir);
  o.batch.out = (dir / "batch").string();
  o.batch.runs = runs;
  o.batch.jobs = 2;
  o.batch.seed0 = 1;
  o.batch.timeout_s = 30.0;
  o.batch.episode_command = FAKE_EPISODE;
  o.slurm.shards = shards;
  o.slurm.time_limit = "00:20:00";
  o.slurm.partition = "lander";
  return o;
}

// runs what the call to f prints to stdout into *out, and returns f's result
template <typename F>
int Capture(F f, std::string* out) {
  ::testing::internal::CaptureStdout();
  int code = -1;
  std::string thrown;
  try {
    code = f();
  } catch (const std::exception& e) {
    thrown = e.what();
  }
  *out = ::testing::internal::GetCapturedStdout();
  if (!thrown.empty()) ADD_FAILURE() << "threw " << thrown;
  return code;
}

int Submit(const SubmitOptions& o, std::string* out = nullptr) {
  std::string ignored;
  return Capture([&] { return SubmitToSlurm(o); }, out ? out : &ignored);
}

TEST(SlurmOptions, DefaultsAreValidAndBadValuesNameTheirOption) {
  EXPECT_EQ(SlurmOptions{}.Validate(), "");
  const auto error = [](auto change) {
    SlurmOptions o;
    change(o);
    return o.Validate();
  };
  EXPECT_NE(error([](SlurmOptions& o) { o.shards = 0; }).find("shards"), std::string::npos);
  EXPECT_NE(error([](SlurmOptions& o) { o.time_limit = "1h"; }).find("--time"), std::string::npos);
  EXPECT_NE(error([](SlurmOptions& o) { o.partition = "a b"; }).find("--partition"),
            std::string::npos);
  EXPECT_NE(error([](SlurmOptions& o) { o.sbatch_options = {"mem=8G"}; }).find("--sbatch-option"),
            std::string::npos);
  EXPECT_NE(
      error([](SlurmOptions& o) { o.sbatch_options = {"--mem=8G\n#SBATCH -p x"}; }).find("lines"),
      std::string::npos);
  // the options the scripts set themselves, also abbreviated as sbatch allows
  EXPECT_NE(
      error([](SlurmOptions& o) { o.sbatch_options = {"--time=5"}; }).find("give it as --time"),
      std::string::npos);
  EXPECT_NE(error([](SlurmOptions& o) { o.sbatch_options = {"--part=gpu"}; }).find("--partition"),
            std::string::npos);
  EXPECT_NE(error([](SlurmOptions& o) { o.sbatch_options = {"-c 4"}; }).find("give it as --jobs"),
            std::string::npos);
  EXPECT_NE(error([](SlurmOptions& o) { o.sbatch_options = {"--array=1-3"}; }).find("--shards"),
            std::string::npos);
  SlurmOptions fine;
  fine.sbatch_options = {"--mem=8G", "--account=lab", "--qos=short", "--ntasks-per-core=1"};
  EXPECT_EQ(fine.Validate(), "");
}

TEST(SlurmOptions, TimeLimitsInSlurmsForms) {
  for (const char* t : {"30", "30:00", "04:00:00", "2-0", "2-12:30", "1-00:00:01"})
    EXPECT_TRUE(IsSlurmTime(t)) << t;
  for (const char* t :
       {"", "0", "00:00:00", "1h", "4:00:00:00", "-5", "1-", "1:2:3:4", "UNLIMITED"})
    EXPECT_FALSE(IsSlurmTime(t)) << t;
}

TEST(SlurmScript, ShellQuotingReadsBackAsTheSameWord) {
  for (const std::string word :
       {"plain", "with space", "it's", "$HOME", "a\"b", "back\\slash", "semi;colon", "*", ""}) {
    const ProgramResult r = RunProgram({"bash", "-c", "printf %s " + ShellQuote(word)});
    EXPECT_EQ(r.out, word);
  }
}

TEST(SlurmScript, ArrayTaskRunsItsShardWithResumeAndMergeTakesEveryShard) {
  const fs::path dir = FreshDir("scripts");
  // a stand-in lander that prints its arguments, one a line
  const fs::path stub = dir / "stub_lander";
  WriteExecutable(stub, "#!/bin/bash\nprintf '%s\\n' \"$@\"\n");
  SubmitOptions o = Options(dir, 8, 4);
  o.batch.sets = {"wind.speed=2", "name=it's a test"};
  o.slurm.sbatch_options = {"--mem=4G"};
  ScriptPaths paths{stub.string(), dir.string(), SubmitLayout{dir / "batch"}};

  const std::string array = ArrayScript(o.batch, o.slurm, paths);
  for (const char* line :
       {"\n#SBATCH --array=1-4\n", "\n#SBATCH --cpus-per-task=2\n", "\n#SBATCH --time=00:20:00\n",
        "\n#SBATCH --partition=lander\n", "\n#SBATCH --mem=4G\n", "\n#SBATCH --requeue\n",
        "\n#SBATCH --open-mode=append\n"})
    EXPECT_NE(array.find(line), std::string::npos) << line << " missing in\n" << array;
  // sbatch reads #SBATCH lines only before the first command
  EXPECT_LT(array.rfind("#SBATCH"), array.find("\nset -euo pipefail"));
  std::ofstream(dir / "array.sh") << array;
  const ProgramResult task = RunProgram(
      {"env", "SLURM_ARRAY_TASK_ID=3", "SLURM_JOB_ID=42", "bash", (dir / "array.sh").string()});
  ASSERT_TRUE(task.ok()) << task.err;
  std::vector<std::string> expected = {"lander mc submit: shard 3/4, job 42"};
  for (const std::string& a : ShardArguments(o.batch)) expected.push_back(a);
  for (const std::string a : {"--shard", "3/4", "--out"}) expected.push_back(a);
  expected.push_back((dir / "batch/shard3").string());
  std::vector<std::string> printed;
  std::istringstream lines(task.out);
  for (std::string line; std::getline(lines, line);) printed.push_back(line);
  ASSERT_EQ(printed.size(), expected.size()) << task.out;
  EXPECT_EQ(printed.front().rfind(expected.front(), 0), 0u) << printed.front();
  EXPECT_EQ(std::vector<std::string>(printed.begin() + 1, printed.end()),
            std::vector<std::string>(expected.begin() + 1, expected.end()));
  // the shard is this very batch, continued where it stopped
  const std::vector<std::string> args(printed.begin() + 1, printed.end());
  EXPECT_NE(std::find(args.begin(), args.end(), "--resume"), args.end());
  EXPECT_NE(std::find(args.begin(), args.end(), "name=it's a test"), args.end());

  std::ofstream(dir / "merge.sh") << MergeScript(o.batch, o.slurm, paths);
  const ProgramResult merge =
      RunProgram({"env", "SLURM_JOB_ID=43", "bash", (dir / "merge.sh").string()});
  ASSERT_TRUE(merge.ok()) << merge.err;
  std::string want = "mc\nmerge\n";
  for (int k = 1; k <= 4; ++k) want += (dir / ("batch/shard" + std::to_string(k))).string() + "\n";
  want += "--out\n" + (dir / "batch/merged").string() + "\n";
  EXPECT_NE(merge.out.find(want), std::string::npos) << merge.out;
}

TEST(SlurmSubmit, DryRunPrintsBothScriptsAndWritesNothing) {
  const fs::path dir = FreshDir("dry_run");
  FakeSlurm slurm(dir);
  SubmitOptions o = Options(dir, 8, 4);
  o.dry_run = true;
  std::string out;
  ASSERT_EQ(Submit(o, &out), 0);
  EXPECT_NE(out.find("#SBATCH --array=1-4"), std::string::npos) << out;
  EXPECT_NE(out.find("mc merge " + (dir / "batch/shard1").string()), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "batch"));
  EXPECT_TRUE(slurm.Calls().empty());
}

TEST(SlurmSubmit, SubmitsTheArrayHeldThenTheMergeAfterItThenReleasesAndRecordsBoth) {
  const fs::path dir = FreshDir("submit");
  FakeSlurm slurm(dir);
  std::string out;
  ASSERT_EQ(Submit(Options(dir, 8, 4), &out), 0);
  const SubmitLayout layout{dir / "batch"};
  // first asked whether both could run at all, then made
  const std::vector<std::string> all = slurm.Calls(/*with_tests=*/true);
  ASSERT_EQ(all.size(), 5u);
  EXPECT_EQ(all[0], "sbatch --test-only " + layout.ArrayScript().string());
  EXPECT_EQ(all[1], "sbatch --test-only " + layout.MergeScript().string());
  const std::vector<std::string> calls = slurm.Calls();
  ASSERT_EQ(calls.size(), 3u);
  EXPECT_EQ(calls[0], "sbatch --parsable --hold " + layout.ArrayScript().string());
  EXPECT_EQ(calls[1],
            "sbatch --parsable --dependency=afterok:101 " + layout.MergeScript().string());
  EXPECT_EQ(calls[2], "scontrol release 101");
  EXPECT_NE(out.find("array job 101"), std::string::npos) << out;
  EXPECT_NE(out.find("merge job 102"), std::string::npos) << out;
  EXPECT_NE(out.find("merged result: " + layout.Merged().string()), std::string::npos) << out;

  std::string error;
  const std::optional<SubmitRecord> record = ReadSubmitRecord(layout, &error);
  ASSERT_TRUE(record) << error;
  EXPECT_EQ(record->shards, 4);
  ASSERT_EQ(record->submissions.size(), 1u);
  EXPECT_EQ(record->submissions[0].array_job, "101");
  EXPECT_EQ(record->submissions[0].merge_job, "102");
  EXPECT_EQ(record->submissions[0].shards, (std::vector<int>{1, 2, 3, 4}));
  EXPECT_TRUE(fs::is_directory(layout.Logs()));
  EXPECT_NE(ReadText(layout.ArrayScript()).find("#SBATCH --array=1-4"), std::string::npos);

  // a second submission into the same directory is refused
  ASSERT_EQ(Submit(Options(dir, 8, 4)), 2);
  EXPECT_EQ(slurm.Calls().size(), 3u);
}

TEST(SlurmSubmit, BadInputIsRefusedBeforeAnythingIsWrittenOrSubmitted) {
  const fs::path dir = FreshDir("bad_input");
  FakeSlurm slurm(dir);
  SubmitOptions more_shards_than_runs = Options(dir, 3, 4);
  EXPECT_EQ(Submit(more_shards_than_runs), 2);
  SubmitOptions shard_given = Options(dir, 8, 4);
  shard_given.batch.shard = Shard{1, 2};
  EXPECT_EQ(Submit(shard_given), 2);
  SubmitOptions bad_time = Options(dir, 8, 4);
  bad_time.slurm.time_limit = "2 hours";
  EXPECT_EQ(Submit(bad_time), 2);
  SubmitOptions no_scenario = Options(dir, 8, 4);
  no_scenario.batch.scenario = (dir / "missing.yaml").string();
  EXPECT_EQ(Submit(no_scenario), 2);
  SubmitOptions blank_out = Options(dir, 8, 4);
  blank_out.batch.out = (dir / "with space").string();
  EXPECT_EQ(Submit(blank_out), 2);
  EXPECT_FALSE(fs::exists(dir / "batch"));
  EXPECT_FALSE(fs::exists(dir / "with space"));
  EXPECT_TRUE(slurm.Calls().empty());
}

TEST(SlurmSubmit, MissingSbatchIsASchedulerFailure) {
  const fs::path dir = FreshDir("no_sbatch");
  FakeSlurm slurm(dir, /*with_sbatch=*/false);
  EXPECT_EQ(Submit(Options(dir, 8, 4)), 1);
  EXPECT_FALSE(fs::exists(dir / "batch"));
}

TEST(SlurmSubmit, AnUnknownPartitionIsBadInputAndLeavesNoDirectory) {
  const fs::path dir = FreshDir("partition");
  FakeSlurm slurm(dir);
  // as sbatch --test-only answers it
  slurm.FailSbatchWhen("--test-only", "allocation failure: Invalid partition name specified");
  EXPECT_EQ(Submit(Options(dir, 8, 4)), 2);
  EXPECT_FALSE(fs::exists(dir / "batch"));
}

TEST(SlurmSubmit, FailingSbatchIsASchedulerFailureAndLeavesNoDirectory) {
  const fs::path dir = FreshDir("sbatch_fails");
  FakeSlurm slurm(dir);
  slurm.FailSbatchWhen("sbatch",
                       "sbatch: error: Batch job submission failed: Unable to contact "
                       "slurm controller (connect failure)");
  EXPECT_EQ(Submit(Options(dir, 8, 4)), 1);
  EXPECT_FALSE(fs::exists(dir / "batch"));
}

TEST(SlurmSubmit, ARequestNoNodeCanRunIsBadInput) {
  const fs::path dir = FreshDir("no_node");
  FakeSlurm slurm(dir);
  slurm.FailSbatchWhen("--test-only",
                       "allocation failure: Requested node configuration is not "
                       "available");
  EXPECT_EQ(Submit(Options(dir, 8, 4)), 2);
  EXPECT_FALSE(fs::exists(dir / "batch"));
  EXPECT_TRUE(slurm.Calls().empty());  // nothing was made
}

TEST(SlurmSubmit, AFailedMergeSubmissionCancelsTheHeldArray) {
  const fs::path dir = FreshDir("merge_fails");
  FakeSlurm slurm(dir);
  slurm.FailSbatchWhen("--parsable --dependency",
                       "sbatch: error: Slurm temporarily unable to accept job");
  EXPECT_EQ(Submit(Options(dir, 8, 4)), 1);
  const std::vector<std::string> calls = slurm.Calls();
  ASSERT_EQ(calls.size(), 3u);
  EXPECT_EQ(calls[2], "scancel 101");  // the array never ran: it was held
  EXPECT_FALSE(fs::exists(dir / "batch"));
}

// shard k of the batch of o, run by fake episodes into its directory below the batch
void RunShard(const SubmitOptions& o, int k) {
  BatchOptions shard = o.batch;
  shard.shard = Shard{k, o.slurm.shards};
  shard.out = SubmitLayout{o.batch.out}.Shard(k).string();
  shard.resume = true;  // what the array script passes
  ASSERT_EQ(RunBatch(shard, nullptr), 0);
}

// keeps the first n lines of a shard's results.jsonl: as if the task died after n episodes
void CutResults(const fs::path& shard_dir, size_t n) {
  std::vector<nlohmann::json> records = test_support::Records(shard_dir);
  records.resize(n);
  WriteFileAtomically(shard_dir / "results.jsonl", ResultsText(records));
}

TEST(SlurmSubmit, ResumeResubmitsOnlyUnfinishedShardsAfterThePreviousArray) {
  const fs::path dir = FreshDir("resume");
  FakeSlurm slurm(dir);
  SubmitOptions o = Options(dir, 8, 4);
  ASSERT_EQ(Submit(o), 0);  // array 101, merge 102
  // shard 1 finished, shard 2 cut after one of its two episodes, shards 3 and 4 never started
  RunShard(o, 1);
  RunShard(o, 2);
  CutResults(SubmitLayout{o.batch.out}.Shard(2), 1);
  slurm.SqueueOutput("101_3\n101_4\n");  // the old array still has tasks in the queue

  SubmitOptions again = o;
  again.batch.resume = true;
  again.slurm.time_limit = "01:00:00";  // how it runs may change; what it computes may not
  std::string out;
  ASSERT_EQ(Submit(again, &out), 0);
  const SubmitLayout layout{o.batch.out};
  const std::vector<std::string> calls = slurm.Calls();
  ASSERT_EQ(calls.size(), 8u);
  EXPECT_EQ(calls[3], "squeue -h -j 101 -o %i");
  EXPECT_EQ(calls[4], "sbatch --parsable --hold --array=2-4 --dependency=afterany:101 " +
                          layout.ArrayScript().string() + ".new");
  EXPECT_EQ(calls[5],
            "sbatch --parsable --dependency=afterok:103 " + layout.MergeScript().string() + ".new");
  EXPECT_EQ(calls[6], "scontrol release 103");
  EXPECT_EQ(calls[7], "scancel --state=PENDING 102");  // the old merge would never run
  EXPECT_NE(out.find("after array job 101"), std::string::npos) << out;
  EXPECT_NE(ReadText(layout.ArrayScript()).find("--time=01:00:00"), std::string::npos);
  EXPECT_FALSE(fs::exists(layout.ArrayScript().string() + ".new"));

  std::string error;
  const std::optional<SubmitRecord> record = ReadSubmitRecord(layout, &error);
  ASSERT_TRUE(record) << error;
  ASSERT_EQ(record->submissions.size(), 2u);
  EXPECT_EQ(record->submissions[1].shards, (std::vector<int>{2, 3, 4}));

  // another batch in the same directory is refused, and nothing is submitted for it
  SubmitOptions other = again;
  other.batch.seed0 = 5;
  EXPECT_EQ(Submit(other), 2);
  SubmitOptions other_shards = again;
  other_shards.slurm.shards = 2;
  EXPECT_EQ(Submit(other_shards), 2);
  EXPECT_EQ(slurm.Calls().size(), 8u);
}

TEST(SlurmSubmit, ResumeOfAFailedSubmissionIsRefused) {
  const fs::path dir = FreshDir("resume_nothing");
  FakeSlurm slurm(dir);
  slurm.FailSbatchWhen("--hold",
                       "sbatch: error: Batch job submission failed: Unable to contact "
                       "slurm controller (connect failure)");
  SubmitOptions o = Options(dir, 8, 4);
  ASSERT_EQ(Submit(o), 1);
  // no submit.json was left behind for --resume to misread
  o.batch.resume = true;
  EXPECT_EQ(Submit(o), 2);
  EXPECT_FALSE(fs::exists(dir / "batch"));
}

TEST(ShardStatus, CountsEachShardFromItsDirectoryAlone) {
  const fs::path dir = FreshDir("status");
  FakeSlurm slurm(dir);
  SubmitOptions o = Options(dir, 8, 4);
  ASSERT_EQ(Submit(o), 0);
  RunShard(o, 1);
  RunShard(o, 2);
  CutResults(SubmitLayout{o.batch.out}.Shard(2), 1);
  fs::create_directories(SubmitLayout{o.batch.out}.Shard(3));  // a task that has just begun

  std::string error;
  const std::optional<BatchProgress> p = ReadProgress(o.batch.out, &error);
  ASSERT_TRUE(p) << error;
  ASSERT_EQ(p->shards.size(), 4u);
  EXPECT_EQ(p->shards[0].state, ShardState::kComplete);
  EXPECT_EQ(p->shards[0].recorded, 2);
  EXPECT_EQ(p->shards[1].state, ShardState::kPartial);
  EXPECT_EQ(p->shards[1].recorded, 1);
  EXPECT_EQ(p->shards[2].state, ShardState::kStarted);
  EXPECT_EQ(p->shards[3].state, ShardState::kWaiting);
  for (const ShardProgress& s : p->shards) EXPECT_EQ(s.planned, 2);
  EXPECT_EQ(p->Planned(), 8);
  EXPECT_EQ(p->Recorded(), 3);
  EXPECT_FALSE(p->ShardsComplete());
  EXPECT_EQ(p->merged, -1);
  EXPECT_EQ(UnfinishedShards(*p), (std::vector<int>{2, 3, 4}));
  const std::string text = ProgressText(*p);
  EXPECT_NE(text.find("2/4     1/2"), std::string::npos) << text;
  EXPECT_NE(text.find("merged: not yet"), std::string::npos) << text;
  EXPECT_NE(text.find("array job 101"), std::string::npos) << text;

  // the same shards without submit.json (as the GNU parallel recipe leaves them), and merged
  fs::remove(SubmitLayout{o.batch.out}.Record());
  RunShard(o, 2);
  RunShard(o, 3);
  RunShard(o, 4);
  std::vector<std::string> shards;
  for (int k = 1; k <= 4; ++k) shards.push_back(SubmitLayout{o.batch.out}.Shard(k).string());
  ::testing::internal::CaptureStdout();
  ASSERT_EQ(MergeBatches(shards, SubmitLayout{o.batch.out}.Merged().string(), nullptr), 0);
  ::testing::internal::GetCapturedStdout();
  const std::optional<BatchProgress> done = ReadProgress(o.batch.out, &error);
  ASSERT_TRUE(done) << error;
  EXPECT_TRUE(done->ShardsComplete());
  EXPECT_EQ(done->Recorded(), 8);
  EXPECT_EQ(done->merged, 8);
  EXPECT_EQ(done->merged_dir, SubmitLayout{o.batch.out}.Merged());

  EXPECT_FALSE(ReadProgress(dir / "bin", &error));  // no batch in it
  EXPECT_NE(error.find("not a batch directory"), std::string::npos) << error;
}

}  // namespace
}  // namespace lander::montecarlo
