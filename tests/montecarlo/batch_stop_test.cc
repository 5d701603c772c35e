// a batch stopped the way a scheduler stops a job: SIGTERM to every process of it, the episodes
// perhaps first. the episodes killed that way are no results (--resume runs them again), while an
// episode killed alone is an error episode as before
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <thread>

#include "app/montecarlo/batch.h"
#include "app/montecarlo/episode_record.h"
#include "tests/support/mc_files.h"

namespace lander::montecarlo {
namespace {

namespace fs = std::filesystem;
using test_support::Records;
using test_support::WithoutTimings;

// pids of the processes whose command line mentions text (the episodes of a batch name its
// directory)
std::vector<pid_t> ProcessesMentioning(const std::string& text) {
  std::vector<pid_t> pids;
  for (const fs::directory_entry& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmdline = test_support::ReadText(entry.path() / "cmdline");
    std::replace(cmdline.begin(), cmdline.end(), '\0', ' ');
    if (cmdline.find(text) != std::string::npos && std::stoi(name) != ::getpid())
      pids.push_back(std::stoi(name));
  }
  return pids;
}

// waits until n episodes of the batch in dir run, then sends them SIGTERM (and the batch itself,
// 20 ms later, when with_batch)
std::thread SignalWhenRunning(const fs::path& dir, size_t n, bool with_batch) {
  return std::thread([dir, n, with_batch] {
    std::vector<pid_t> episodes;
    for (int i = 0; i < 500 && episodes.size() < n; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      episodes = ProcessesMentioning(dir.string());
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // well into their flight
    for (pid_t pid : episodes) ::kill(pid, SIGTERM);
    if (!with_batch) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ::kill(::getpid(), SIGTERM);
  });
}

BatchOptions Options(const fs::path& dir, const std::string& name) {
  const fs::path scenario = dir / "fake_scenario.json";
  std::ofstream(scenario) << R"({"sleep_ms": 1500})";
  BatchOptions o;
  o.scenario = scenario.string();
  o.out = (dir / name).string();
  o.runs = 4;
  o.jobs = 2;
  o.seed0 = 10;
  o.timeout_s = 30.0;
  o.episode_command = FAKE_EPISODE;
  return o;
}

TEST(BatchStop, EpisodesStoppedWithTheBatchAreNotRecordedAndResumeRunsThemAgain) {
  const fs::path dir = test_support::FreshDir("lander_mc_batch_stop", "with_batch");
  ASSERT_EQ(RunBatch(Options(dir, "whole"), nullptr), 0);

  BatchOptions cut = Options(dir, "cut");
  std::thread scheduler = SignalWhenRunning(dir / "cut", 2, /*with_batch=*/true);
  EXPECT_EQ(RunBatch(cut, nullptr), 130);
  scheduler.join();
  for (const nlohmann::json& r : Records(dir / "cut", test_support::Tail::kMayBeCut))
    EXPECT_FALSE(IsError(r)) << "recorded an episode the stop killed: " << r.dump();
  EXPECT_LT(Records(dir / "cut", test_support::Tail::kMayBeCut).size(), 4u);

  cut.resume = true;
  ASSERT_EQ(RunBatch(cut, nullptr), 0);
  EXPECT_EQ(WithoutTimings(Records(dir / "cut")), WithoutTimings(Records(dir / "whole")));
}

TEST(BatchStop, AnEpisodeKilledAloneIsAnErrorEpisode) {
  const fs::path dir = test_support::FreshDir("lander_mc_batch_stop", "alone");
  const BatchOptions o = Options(dir, "out");
  std::thread killer = SignalWhenRunning(dir / "out", 2, /*with_batch=*/false);
  EXPECT_EQ(RunBatch(o, nullptr), 0);
  killer.join();
  const std::vector<nlohmann::json> records = Records(dir / "out");
  ASSERT_EQ(records.size(), 4u);
  int errors = 0;
  for (const nlohmann::json& r : records) {
    if (!IsError(r)) continue;
    ++errors;
    EXPECT_EQ(r["error"], "crash: signal 15 (Terminated)");
  }
  EXPECT_EQ(errors, 2);
}

}  // namespace
}  // namespace lander::montecarlo
