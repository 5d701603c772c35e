// lander mc submit on a real Slurm cluster: tests/slurm/one_node_cluster.sh starts munged,
// slurmctld and slurmd on this machine around this binary (SLURM_CONF and LANDER_SLURM_PARTITION
// name the cluster). a batch of tests/montecarlo/tiny.yaml goes through sbatch as 4 shards and a
// merge job, and must equal the same batch run by one `lander mc` process, episode for episode;
// then a shard is cancelled with scancel mid-run, the batch resubmitted with --resume, and the
// merged result must still be complete and the same
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/montecarlo/program_run.h"
#include "app/montecarlo/results_log.h"
#include "tests/support/mc_files.h"

namespace lander::montecarlo {
namespace {

namespace fs = std::filesystem;
using test_support::ReadText;
using test_support::Records;
using test_support::SummaryWithoutTiming;
using test_support::Tail;
using test_support::WithoutTimings;

const std::string kLander = LANDER_BIN;
const std::string kScenario = TINY_SCENARIO;
constexpr int kRuns = 8;  // two episodes per shard: a shard can be cut between them
constexpr int kShards = 4;
// a bound on waiting for a job, far above what the batch needs: a stuck cluster fails the test
// instead of hanging it (ctest's TIMEOUT is the outer bound)
constexpr auto kJobDeadline = std::chrono::minutes(12);

std::string Partition() {
  const char* p = std::getenv("LANDER_SLURM_PARTITION");
  return p ? p : "";
}

fs::path FreshDir(const std::string& name) {
  return test_support::FreshDir("lander_slurm_cluster", name);
}

// the batch's own options, the same for one process and for the cluster
std::vector<std::string> BatchArgs(const fs::path& out) {
  return {kScenario, "--runs",     std::to_string(kRuns), "--seed0",     "1",
          "--out",   out.string(), "--timeout",           TINY_TIMEOUT_S};
}

ProgramResult Lander(std::vector<std::string> args) {
  args.insert(args.begin(), kLander);
  return RunProgram(args);
}

// one episode at a time per task: the node's two CPUs run two shards at once
ProgramResult Submit(const fs::path& out, std::vector<std::string> extra = {},
                     const std::string& jobs = "1") {
  std::vector<std::string> args = {"mc", "submit"};
  for (const std::string& a : BatchArgs(out)) args.push_back(a);
  for (const std::string a : {"--shards", "4", "--time", "00:15:00"}) args.push_back(a);
  args.insert(args.end(), {"--jobs", jobs});
  args.insert(args.end(), extra.begin(), extra.end());
  return Lander(args);
}

// "123" from "... <what> 123 ..." in lander mc submit's output
std::string JobId(const std::string& out, const std::string& what) {
  std::smatch m;
  return std::regex_search(out, m, std::regex(what + " ([0-9]+)")) ? m[1].str() : "";
}

// task id ("" for a plain job) -> state, as scontrol reports it
std::map<std::string, std::string> JobStates(const std::string& job) {
  std::map<std::string, std::string> states;
  const ProgramResult r = RunProgram({"scontrol", "show", "job", "-o", job});
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) {
    std::smatch state, task;
    if (!std::regex_search(line, state, std::regex("JobState=(\\S+)"))) continue;
    std::regex_search(line, task, std::regex("ArrayTaskId=(\\S+)"));
    states[task.empty() ? "" : task[1].str()] = state[1].str();
  }
  return states;
}

bool Finished(const std::string& state) {
  static const std::set<std::string> kActive = {"PENDING",      "RUNNING",   "CONFIGURING",
                                                "COMPLETING",   "SUSPENDED", "REQUEUED",
                                                "REQUEUE_HOLD", "RESIZING",  "SIGNALING"};
  return !kActive.count(state);
}

// waits until every task of the job has left the queue; returns their final states
std::map<std::string, std::string> WaitForJob(const std::string& job) {
  const auto deadline = std::chrono::steady_clock::now() + kJobDeadline;
  while (true) {
    const std::map<std::string, std::string> states = JobStates(job);
    bool done = !states.empty();
    for (const auto& [task, state] : states) done &= Finished(state);
    if (done) return states;
    if (std::chrono::steady_clock::now() > deadline) {
      ADD_FAILURE() << "job " << job << " still in the queue:\n"
                    << RunProgram({"squeue", "-a"}).out;
      return states;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
}

int RecordedIn(const fs::path& shard) {
  return static_cast<int>(LoadResults(shard / "results.jsonl").records.size());
}

class SlurmCluster : public ::testing::Test {
 protected:
  // the reference: the same batch in one `lander mc` process on this machine
  static void SetUpTestSuite() {
    ASSERT_NE(std::getenv("SLURM_CONF"), nullptr)
        << "run through tests/slurm/one_node_cluster.sh, which starts the cluster";
    whole_ = FreshDir("whole") / "out";
    std::vector<std::string> args = {"mc"};
    for (const std::string& a : BatchArgs(whole_)) args.push_back(a);
    for (const std::string a : {"--jobs", "2", "--progress", "lines"}) args.push_back(a);
    const ProgramResult r = Lander(args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::printf("one process: %zu episodes in %s\n", Records(whole_).size(), whole_.c_str());
  }

  // the merged result of a submitted batch is the one-process batch, timing aside
  static void ExpectSameAsOneProcess(const fs::path& merged) {
    const std::vector<nlohmann::json> got = Records(merged), want = Records(whole_);
    ASSERT_EQ(got.size(), static_cast<size_t>(kRuns));
    EXPECT_EQ(WithoutTimings(got), WithoutTimings(want));
    EXPECT_EQ(SummaryWithoutTiming(merged), SummaryWithoutTiming(whole_));
    std::printf("merged %s: %zu episodes, equal to the one-process batch but for timing\n",
                merged.c_str(), got.size());
  }

  static fs::path whole_;
};
fs::path SlurmCluster::whole_;

TEST_F(SlurmCluster, WhatTheClusterRefusesLeavesNoBatchDirectory) {
  const fs::path dir = FreshDir("refused");
  // a partition this cluster does not have: the user's to fix
  const ProgramResult partition = Submit(dir / "a", {"--partition", "nosuch"});
  EXPECT_EQ(partition.exit_code, 2) << partition.err;
  EXPECT_NE(partition.err.find("--partition nosuch: no such partition"), std::string::npos)
      << partition.err;
  // more CPUs per task than the node has
  const ProgramResult cpus = Submit(dir / "b", {"--partition", Partition()}, "512");
  EXPECT_EQ(cpus.exit_code, 2) << cpus.err;
  EXPECT_NE(cpus.err.find("--jobs 512"), std::string::npos) << cpus.err;
  // a controller that does not answer is the scheduler's failure
  const fs::path conf = dir / "unreachable.conf";
  const std::string text = std::regex_replace(
      ReadText(std::getenv("SLURM_CONF")), std::regex("SlurmctldPort=[0-9]+"), "SlurmctldPort=1");
  std::ofstream(conf) << text;
  std::vector<std::string> args = {"env", "SLURM_CONF=" + conf.string(), kLander, "mc", "submit"};
  for (const std::string& a : BatchArgs(dir / "c")) args.push_back(a);
  for (const std::string a : {"--shards", "4"}) args.push_back(a);
  const ProgramResult down = RunProgram(args);
  EXPECT_EQ(down.exit_code, 1) << down.err;
  EXPECT_NE(down.err.find("could not submit the job array"), std::string::npos) << down.err;
  for (const char* sub : {"a", "b", "c"}) EXPECT_FALSE(fs::exists(dir / sub)) << sub;
  // and none of them left a job behind
  EXPECT_EQ(RunProgram({"squeue", "-h", "-t", "all"}).out.find("lander-mc"), std::string::npos);
}

TEST_F(SlurmCluster, FourShardsAndAMergeJobEqualOneProcess) {
  const fs::path dir = FreshDir("sharded") / "batch";
  const ProgramResult submit = Submit(dir, {"--partition", Partition()});
  ASSERT_EQ(submit.exit_code, 0) << submit.err;
  std::printf("%s", submit.out.c_str());
  const std::string array = JobId(submit.out, "array job"), merge = JobId(submit.out, "merge job");
  ASSERT_FALSE(array.empty()) << submit.out;
  ASSERT_FALSE(merge.empty()) << submit.out;
  EXPECT_NE(submit.out.find("merged result: " + (dir / "merged").string()), std::string::npos);

  const std::map<std::string, std::string> tasks = WaitForJob(array);
  ASSERT_EQ(tasks.size(), static_cast<size_t>(kShards));
  for (const auto& [task, state] : tasks) EXPECT_EQ(state, "COMPLETED") << "task " << task;
  EXPECT_EQ(WaitForJob(merge)[""], "COMPLETED") << ReadText(dir / "logs/merge.log");
  ExpectSameAsOneProcess(dir / "merged");

  const ProgramResult status = Lander({"mc", "status", dir.string()});
  ASSERT_EQ(status.exit_code, 0) << status.err;
  std::printf("%s", status.out.c_str());
  EXPECT_NE(status.out.find("all     8/8"), std::string::npos) << status.out;
  EXPECT_NE(status.out.find("merged: 8/8 episodes"), std::string::npos) << status.out;
}

TEST_F(SlurmCluster, AShardCancelledMidRunAndResubmittedCompletesTheSameBatch) {
  const fs::path dir = FreshDir("cancelled") / "batch";
  const ProgramResult submit = Submit(dir, {"--partition", Partition()});
  ASSERT_EQ(submit.exit_code, 0) << submit.err;
  std::printf("%s", submit.out.c_str());
  const std::string array = JobId(submit.out, "array job"), merge = JobId(submit.out, "merge job");
  ASSERT_FALSE(array.empty()) << submit.out;

  // the first shard to record one of its two episodes is cut while it flies the other
  int cut = 0;
  const auto deadline = std::chrono::steady_clock::now() + kJobDeadline;
  while (cut == 0 && std::chrono::steady_clock::now() < deadline) {
    for (int k = 1; k <= kShards && cut == 0; ++k) {
      if (RecordedIn(dir / ("shard" + std::to_string(k))) == 1) cut = k;
    }
    if (cut == 0) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_NE(cut, 0) << "no shard got half way";
  const std::string task = array + "_" + std::to_string(cut);
  const ProgramResult cancel = RunProgram({"scancel", task});
  ASSERT_TRUE(cancel.ok()) << cancel.err;
  EXPECT_EQ(WaitForJob(task)[std::to_string(cut)], "CANCELLED");
  const fs::path shard = dir / ("shard" + std::to_string(cut));
  const int recorded = RecordedIn(shard);
  ASSERT_EQ(recorded, 1) << "shard " << cut << " was not cut mid-run";
  std::printf("scancel %s: shard %d/%d cancelled with %d of its 2 episodes recorded\n",
              task.c_str(), cut, kShards, recorded);
  const ProgramResult half = Lander({"mc", "status", dir.string()});
  std::printf("%s", half.out.c_str());
  EXPECT_NE(half.out.find(std::to_string(cut) + "/4     1/2"), std::string::npos) << half.out;

  // resubmitted at once, while the other shards may still run: the new tasks wait for them
  const ProgramResult again = Submit(dir, {"--partition", Partition(), "--resume"});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  std::printf("%s", again.out.c_str());
  const std::string array2 = JobId(again.out, "array job"), merge2 = JobId(again.out, "merge job");
  ASSERT_FALSE(array2.empty()) << again.out;
  ASSERT_FALSE(merge2.empty()) << again.out;
  EXPECT_NE(again.out.find("resuming them"), std::string::npos) << again.out;

  for (const auto& [t, state] : WaitForJob(array2)) EXPECT_EQ(state, "COMPLETED") << "task " << t;
  EXPECT_EQ(WaitForJob(merge2)[""], "COMPLETED") << ReadText(dir / "logs/merge.log");
  // the first merge job never ran on the cut batch
  EXPECT_EQ(WaitForJob(merge)[""], "CANCELLED");
  ExpectSameAsOneProcess(dir / "merged");

  // the resubmitted task continued its shard: it flew only the episode that was missing
  const std::string log = ReadText(dir / ("logs/shard" + std::to_string(cut) + ".log"));
  EXPECT_NE(log.find("resuming: 1 of 2 episodes recorded, 1 to run"), std::string::npos) << log;
  std::printf("logs/shard%d.log:\n%s", cut, log.c_str());
  const ProgramResult status = Lander({"mc", "status", dir.string()});
  std::printf("%s", status.out.c_str());
  EXPECT_NE(status.out.find("merged: 8/8 episodes"), std::string::npos) << status.out;
  EXPECT_NE(status.out.find("last submission (2 in all)"), std::string::npos) << status.out;
}

}  // namespace
}  // namespace lander::montecarlo
