// lander mc with the real `lander run`, on tests/montecarlo/tiny.yaml (a few seconds of flight
// over flat ground): crash and hang episodes, a batch killed with SIGKILL and resumed, shards run
// through GNU parallel and merged, and the report rendered by headless Chromium
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/montecarlo/episode_record.h"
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

fs::path FreshDir(const std::string& name) {
  return test_support::FreshDir("lander_mc_acceptance", name);
}

// starts args[0] with args, output to log; returns the pid
pid_t Spawn(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> copy = args;
  std::vector<char*> argv;
  for (std::string& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
    ::execvp(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

int Wait(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// runs a command to its end; on failure the test shows its output
int RunToEnd(const std::vector<std::string>& args, const fs::path& log) {
  const int code = Wait(Spawn(args, log));
  if (code != 0)
    ADD_FAILURE() << args[0] << " " << args[1] << " exited " << code << ":\n" << ReadText(log);
  return code;
}

std::vector<std::string> Mc(const fs::path& out, int runs, int jobs,
                            std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {kLander,
                                   "mc",
                                   kScenario,
                                   "--runs",
                                   std::to_string(runs),
                                   "--jobs",
                                   std::to_string(jobs),
                                   "--seed0",
                                   "1",
                                   "--out",
                                   out.string(),
                                   "--progress",
                                   "lines"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

size_t Lines(const fs::path& path) {
  const std::string text = ReadText(path);
  return static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));
}

// processes whose command line mentions text (episodes of a batch name its directory)
int ProcessesMentioning(const std::string& text) {
  int count = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmdline = ReadText(entry.path() / "cmdline");
    std::replace(cmdline.begin(), cmdline.end(), '\0', ' ');
    if (cmdline.find(text) != std::string::npos && std::stoi(name) != ::getpid()) ++count;
  }
  return count;
}

TEST(McAcceptance, CrashingAndHangingEpisodesAreErrorsAndTheBatchCompletes) {
  const fs::path dir = FreshDir("faults");
  // seed 1 crashes in one variant and hangs in the other; seed 2 flies normally in both. four
  // jobs: the hung episode's timeout runs alongside the others instead of after them
  ASSERT_EQ(RunToEnd(Mc(dir / "out", 2, 4,
                        {"--compare", "debug.fault=crash,hang", "--set", "debug.seeds=[1]", "--set",
                         "debug.at=0.5", "--timeout", TINY_TIMEOUT_S}),
                     dir / "log.txt"),
            0);
  const std::vector<nlohmann::json> records = Records(dir / "out", Tail::kMayBeCut);
  ASSERT_EQ(records.size(), 4u);
  for (const nlohmann::json& r : records) {
    const bool faulty = r["seed"] == 1;
    EXPECT_EQ(IsError(r), faulty) << r.dump();
    if (!faulty) continue;
    const std::string error = r["error"].get<std::string>();
    if (r["variant"] == "debug.fault=crash") {
      EXPECT_EQ(error.rfind("crash: signal ", 0), 0u) << error;
    } else {
      EXPECT_EQ(error.rfind("timeout: ", 0), 0u) << error;
    }
  }
  const nlohmann::json summary = SummaryWithoutTiming(dir / "out");
  for (const nlohmann::json& v : summary["variants"]) {
    EXPECT_EQ(v["errors"], 1);
    EXPECT_EQ(v["success"]["episodes"], 2);
  }
  EXPECT_EQ(ProcessesMentioning((dir / "out").string()), 0);  // the hung episode is gone
}

TEST(McAcceptance, ABatchKilledHalfwayAndResumedEqualsAnUninterruptedOne) {
  const fs::path dir = FreshDir("resume");
  constexpr int kRuns = 4;
  ASSERT_EQ(RunToEnd(Mc(dir / "whole", kRuns, 2), dir / "whole.log"), 0);

  const fs::path cut = dir / "cut";
  const pid_t batch = Spawn(Mc(cut, kRuns, 2), dir / "cut.log");
  while (Lines(cut / "results.jsonl") < kRuns / 2) {
    int status = 0;
    ASSERT_EQ(::waitpid(batch, &status, WNOHANG), 0) << "the batch ended before it was killed";
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ::kill(batch, SIGKILL);
  Wait(batch);
  const size_t recorded = Lines(cut / "results.jsonl");
  EXPECT_LT(recorded, static_cast<size_t>(kRuns)) << "killed too late to test a resume";
  // the episodes that were running died with the batch
  for (int i = 0; i < 100 && ProcessesMentioning(cut.string()) > 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(ProcessesMentioning(cut.string()), 0);

  std::vector<std::string> resume = Mc(cut, kRuns, 2, {"--resume"});
  ASSERT_EQ(RunToEnd(resume, dir / "resume.log"), 0);
  EXPECT_NE(ReadText(dir / "resume.log")
                .find("resuming: " + std::to_string(recorded) + " of " + std::to_string(kRuns)),
            std::string::npos)
      << ReadText(dir / "resume.log");
  EXPECT_EQ(SummaryWithoutTiming(cut), SummaryWithoutTiming(dir / "whole"));
  EXPECT_EQ(WithoutTimings(Records(cut, Tail::kMayBeCut)),
            WithoutTimings(Records(dir / "whole", Tail::kMayBeCut)));
}

TEST(McAcceptance, FourShardsThroughGnuParallelMergeIntoOneRunWhateverTheJobs) {
  const fs::path dir = FreshDir("shards");
  constexpr int kRuns = 4;
  ASSERT_EQ(RunToEnd(Mc(dir / "whole", kRuns, 2), dir / "whole.log"), 0);

  // GNU parallel places the shards (--sshlogin 2/: : two at a time on this machine; the same
  // command with remote logins spreads them over hosts), each shard one episode at a time
  std::string shard_command;
  for (const std::string& a : Mc(dir / "shard{}", kRuns, 1, {"--shard", "{}/4"}))
    shard_command += a + " ";
  ASSERT_EQ(RunToEnd({"parallel", "--will-cite", "--halt", "now,fail=1", "--sshlogin",
                      "2/:", shard_command, ":::", "1", "2", "3", "4"},
                     dir / "parallel.log"),
            0);
  std::vector<std::string> merge = {kLander, "mc", "merge"};
  for (int k = 1; k <= 4; ++k) {
    merge.push_back((dir / ("shard" + std::to_string(k))).string());
    EXPECT_GT(Records(dir / ("shard" + std::to_string(k))).size(), 0u);
  }
  merge.insert(merge.end(), {"--out", (dir / "merged").string()});
  ASSERT_EQ(RunToEnd(merge, dir / "merge.log"), 0);

  // episode for episode, every field but timing
  const std::vector<nlohmann::json> whole = Records(dir / "whole", Tail::kMayBeCut),
                                    merged = Records(dir / "merged", Tail::kMayBeCut);
  ASSERT_EQ(merged.size(), static_cast<size_t>(kRuns));
  EXPECT_EQ(WithoutTimings(merged), WithoutTimings(whole));
  EXPECT_EQ(SummaryWithoutTiming(dir / "merged"), SummaryWithoutTiming(dir / "whole"));
  for (const nlohmann::json& r : merged) EXPECT_FALSE(IsError(r)) << r.dump();

  // the merged report renders offline in headless Chromium
  const fs::path profile = dir / "chromium_profile", shot = dir / "report.png";
  fs::create_directories(profile);
  ASSERT_EQ(
      RunToEnd(
          {"chromium", "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
           "--no-first-run", "--disable-background-networking", "--disable-component-update",
           "--disable-sync", "--user-data-dir=" + profile.string(), "--screenshot=" + shot.string(),
           "--window-size=1100,2400", "file://" + (dir / "merged" / "report.html").string()},
          dir / "chromium.log"),
      0);
  const cv::Mat image = cv::imread(shot.string());
  ASSERT_FALSE(image.empty()) << ReadText(dir / "chromium.log");
  EXPECT_EQ(image.cols, 1100);
  cv::Scalar mean, stddev;
  cv::meanStdDev(image, mean, stddev);
  EXPECT_GT(stddev[0], 10.0) << "the screenshot is blank";
  // a good part of the page is not background: tables and plots were drawn
  cv::Mat gray, ink;
  cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  cv::threshold(gray, ink, 240, 255, cv::THRESH_BINARY_INV);
  EXPECT_GT(cv::countNonZero(ink), image.total() / 50);
}

}  // namespace
}  // namespace lander::montecarlo
