// the CI recipe of docs/montecarlo.md, run as written: the GitLab and the GitHub Actions job are
// read out of the page (YAML), and their commands (all but building and fetching main's batch)
// run in bash with the real `lander` on tests/montecarlo/tiny.yaml and a few seeds. the fetch is
// played by copying the main run's batch where the job expects it; a worse branch is a build that
// adds a debug fault to every episode
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/montecarlo/episode_record.h"
#include "app/montecarlo/statistics.h"
#include "app/montecarlo/summary.h"
#include "tests/support/mc_files.h"

namespace lander::montecarlo {
namespace {

namespace fs = std::filesystem;
using test_support::ReadText;
using test_support::Records;

const std::string kLander = LANDER_BIN;
const std::string kScenario = TINY_SCENARIO;
const fs::path kDoc = MONTECARLO_DOC;
const fs::path kXsd = JUNIT_XSD;

// a few seeds of the tiny scenario: cheap, and enough lost pairs for McNemar's test to see a
// regression (6 lost of 6 gives p = 2/64)
const std::map<std::string, std::string> kCheap = {
    {"SCENARIO", kScenario}, {"RUNS", "6"}, {"MIN_SUCCESS", "0.5"}};

// makes every episode of the "branch" build abort early: a regression no landing survives
const std::string kRegression = "--set debug.fault=crash --set debug.at=0.2";

// the commands of one CI job, as the page gives them
struct Job {
  std::map<std::string, std::string> env;  // the job's variables
  std::string script;                      // what the test runs, one command per line
  std::string junit;                       // the JUnit file the job publishes
};

std::vector<YAML::Node> YamlBlocks() {
  const std::string page = ReadText(kDoc);
  std::vector<YAML::Node> blocks;
  const std::string open = "```yaml\n";
  for (size_t at = page.find(open); at != std::string::npos; at = page.find(open, at)) {
    at += open.size();
    const size_t end = page.find("\n```", at);
    blocks.push_back(YAML::Load(page.substr(at, end - at)));
  }
  return blocks;
}

// a command the test does not run: building (done by ctest) and fetching from the CI server
bool BuildsOrFetches(const std::string& command) {
  return command.rfind("tools/", 0) == 0 || command.find("curl") != std::string::npos ||
         command.find("$CI_") != std::string::npos;
}

Job GitLabJob() {
  Job job;
  for (const YAML::Node& block : YamlBlocks()) {
    const YAML::Node gate = block["landing-gate"];
    if (!gate || !gate["script"]) continue;
    for (const auto& variable : gate["variables"])
      job.env[variable.first.as<std::string>()] = variable.second.as<std::string>();
    for (const YAML::Node& line : gate["script"]) {
      const std::string command = line.as<std::string>();
      if (!BuildsOrFetches(command)) job.script += command + "\n";
    }
    job.junit = gate["artifacts"]["reports"]["junit"].as<std::string>();
    EXPECT_EQ(gate["artifacts"]["when"].as<std::string>(), "always");
    return job;
  }
  ADD_FAILURE() << kDoc << " has no GitLab job landing-gate with a script";
  return job;
}

Job GitHubJob() {
  Job job;
  for (const YAML::Node& block : YamlBlocks()) {
    if (!block["jobs"] || !block["jobs"]["landing-gate"]) continue;
    const YAML::Node gate = block["jobs"]["landing-gate"];
    for (const auto& variable : gate["env"])
      job.env[variable.first.as<std::string>()] = variable.second.as<std::string>();
    bool downloads = false;
    for (const YAML::Node& step : gate["steps"]) {
      const std::string uses = step["uses"] ? step["uses"].as<std::string>() : "";
      if (uses.find("download-artifact") != std::string::npos) {
        downloads = true;
        EXPECT_EQ(step["with"]["path"].as<std::string>(), "main/mc");  // where the test copies
      }
      if (uses.find("junit") != std::string::npos)
        job.junit = step["with"]["report_paths"].as<std::string>();
      if (!step["run"]) continue;
      const std::string run = step["run"].as<std::string>();
      if (run.find("lander mc") != std::string::npos) job.script += run;
    }
    EXPECT_TRUE(downloads) << "the GitHub job fetches no baseline";
    return job;
  }
  ADD_FAILURE() << kDoc << " has no GitHub Actions job landing-gate";
  return job;
}

// a checkout where the job runs: build/bin/lander is this build, with `extra` appended to its
// arguments (a worse build, for the regressed branch)
fs::path Workspace(const std::string& name, const std::string& extra) {
  const fs::path dir = test_support::FreshDir("lander_mc_ci_recipe", name);
  fs::create_directories(dir / "build" / "bin");
  const fs::path wrapper = dir / "build" / "bin" / "lander";
  std::ofstream(wrapper) << "#!/bin/sh\nexec '" << kLander << "' \"$@\" " << extra << "\n";
  fs::permissions(wrapper, fs::perms::owner_all);
  return dir;
}

// runs a program in dir with the variables set, its output to log; returns the exit status
int RunProgram(const std::vector<std::string>& args, const fs::path& dir,
               const std::map<std::string, std::string>& env, const fs::path& log) {
  std::vector<std::string> copy = args;
  std::vector<char*> argv;
  for (std::string& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
    if (::chdir(dir.c_str()) != 0) ::_exit(126);
    for (const auto& [name, value] : env) ::setenv(name.c_str(), value.c_str(), 1);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// runs the job's commands in bash -e (a CI runner stops at the first failing line) in the
// workspace, with the job's variables made cheap (kCheap, then `also`); returns the exit status
int RunJob(const Job& job, const fs::path& workspace, const fs::path& log,
           const std::map<std::string, std::string>& also = {}) {
  std::map<std::string, std::string> env = job.env;
  for (const auto& [name, value] : kCheap) env[name] = value;
  for (const auto& [name, value] : also) env[name] = value;
  return RunProgram({"/bin/bash", "-e", "-c", job.script}, workspace, env, log);
}

nlohmann::json Summary(const fs::path& out) {
  std::ifstream in(out / "summary.json");
  return nlohmann::json::parse(in);
}

// what the CI server would publish: a JUnit file valid by the schema, agreeing with the summary
void ExpectPublishedJunit(const fs::path& workspace, const Job& job) {
  const fs::path junit = workspace / job.junit;
  ASSERT_TRUE(fs::is_regular_file(junit)) << junit;
  EXPECT_EQ(test_support::SchemaErrors(junit, kXsd), "");
  test_support::ExpectJunitMatchesSummary(test_support::ReadJunit(junit),
                                          Summary(workspace / "mc"));
}

// main's batch where the job's fetch step leaves it
void FetchBaseline(const fs::path& main, const fs::path& branch) {
  fs::create_directories(branch / "main" / "mc");
  for (const char* file : {"batch.json", "results.jsonl"})
    fs::copy_file(main / "mc" / file, branch / "main" / "mc" / file);
}

void ExpectContains(const fs::path& log, const std::string& text) {
  EXPECT_NE(ReadText(log).find(text), std::string::npos) << "no '" << text << "' in\n"
                                                         << ReadText(log);
}

// a batch directory without episodes (as a killed first run leaves it): batch.json of the tiny
// scenario at seeds 0 .. runs - 1 and an empty results.jsonl
fs::path EmptyBatch(const fs::path& dir, int runs) {
  fs::create_directories(dir);
  std::ofstream(dir / "batch.json") << nlohmann::json{
      {"scenario", kScenario},
      {"seed0", 0},
      {"runs", runs},
      {"sets", nlohmann::json::array()},
      {"axis", {{"kind", ""}, {"path", ""}}},
      {"variants", {{{"name", "default"}, {"sets", nlohmann::json::array()}}}},
      {"shard",
       {{"index", 1}, {"count", 1}}}}.dump();
  std::ofstream(dir / "results.jsonl") << "";
  return dir;
}

TEST(McCiRecipe, TheJobsKeepTheirKnobsAsVariables) {
  // the test runs the jobs cheap through these: they must stay variables of the jobs
  for (const Job& job : {GitLabJob(), GitHubJob()}) {
    for (const auto& [name, value] : kCheap) EXPECT_TRUE(job.env.count(name)) << name;
    EXPECT_EQ(job.env.at("MIN_SUCCESS"), "0.9");
    EXPECT_EQ(job.junit, "mc/junit.xml");
    EXPECT_NE(job.script.find("--junit " + job.junit), std::string::npos) << job.script;
    EXPECT_NE(job.script.find("--gate no_regression"), std::string::npos) << job.script;
  }
}

TEST(McCiRecipe, GitLabJobPassesOnMainAndFailsARegressedBranch) {
  const Job job = GitLabJob();
  ASSERT_FALSE(job.script.empty());

  // main's first pipeline: nothing to compare with yet, the absolute gates hold
  const fs::path main = Workspace("gitlab_main", "");
  ASSERT_EQ(RunJob(job, main, main / "job.log"), 0) << ReadText(main / "job.log");
  ExpectContains(main / "job.log", "no baseline from main yet");
  ExpectContains(main / "job.log", "lander mc: gate errors==0: measured 0: PASS");
  ExpectContains(main / "job.log", "lander mc: all 2 gates hold");
  ExpectPublishedJunit(main, job);
  const nlohmann::json before = Summary(main / "mc");
  const int successes = before["variants"][0]["success"]["successes"].get<int>();
  ASSERT_EQ(successes, 6) << "the tiny scenario should land every seed";

  // a branch whose build crashes every episode: every pair is lost
  const fs::path branch = Workspace("gitlab_branch", kRegression);
  FetchBaseline(main, branch);
  ASSERT_EQ(RunJob(job, branch, branch / "job.log"), 3) << ReadText(branch / "job.log");
  const nlohmann::json after = Summary(branch / "mc");
  const nlohmann::json& paired = after["baseline"]["variants"][0];
  EXPECT_EQ(paired["pairs"], 6);
  EXPECT_EQ(paired["baseline_only"], successes);
  EXPECT_EQ(paired["now_only"], 0);
  EXPECT_DOUBLE_EQ(paired["regression_p"].get<double>(), McNemarExactP(successes, 0));
  ASSERT_EQ(paired["newly_failing"].size(), 6u);
  for (const nlohmann::json& f : paired["newly_failing"]) {
    EXPECT_EQ(f["failure_reason"], "error");
    EXPECT_EQ(f["detail"].get<std::string>().rfind("crash: signal", 0), 0u) << f.dump();
  }
  ExpectContains(branch / "job.log",
                 "lander mc: paired with the baseline main/mc (default): 6 pairs: both succeed 0, "
                 "only baseline 6, only now 0, both fail 0; McNemar exact p = 0.0312");
  ExpectContains(branch / "job.log", "lander mc:   newly failing seed 0: error (crash: signal");
  ExpectContains(branch / "job.log", "lander mc: gate no_regression: measured 0.0312: FAIL");
  ExpectContains(branch / "job.log", "lander mc: gate errors==0: measured 6: FAIL");
  ExpectContains(branch / "job.log", "lander mc: 3 of 3 gates FAIL (exit status 3)");
  ExpectPublishedJunit(branch, job);
  const test_support::JunitFile junit = test_support::ReadJunit(branch / job.junit);
  EXPECT_EQ(junit.errors, 6);
  EXPECT_EQ(junit.failures, 3);  // the three gates
}

TEST(McCiRecipe, GitHubJobFailsAStrictGateAndPassesAnUnchangedBranch) {
  const Job job = GitHubJob();
  ASSERT_FALSE(job.script.empty());

  // the recipe's own threshold on six seeds: a deliberately failing gate, since six straight
  // successes bound the rate only above 6 / (6 + 1.96^2) = 0.61
  const fs::path main = Workspace("github_main", "");
  ASSERT_EQ(RunJob(job, main, main / "job.log", {{"MIN_SUCCESS", job.env.at("MIN_SUCCESS")}}), 3)
      << ReadText(main / "job.log");
  const nlohmann::json before = Summary(main / "mc");
  const nlohmann::json& lower = before["variants"][0]["success"]["wilson95"][0];
  ExpectContains(main / "job.log", "lander mc: gate success_lower>=0.9: measured " +
                                       FormatNumber(lower, 4) + ": FAIL");
  ExpectContains(main / "job.log", "lander mc: 1 of 2 gates FAIL (exit status 3)");
  EXPECT_EQ(before["gates"]["failed"], 1);
  ExpectPublishedJunit(main, job);
  const test_support::JunitFile strict_junit = test_support::ReadJunit(main / job.junit);
  ASSERT_FALSE(strict_junit.cases.empty());
  bool gate_failed = false;
  for (const test_support::JunitCase& c : strict_junit.cases)
    gate_failed |= c.name == "gate success_lower>=0.9" && c.outcome == "failure";
  EXPECT_TRUE(gate_failed);

  // an unchanged branch against main's batch: the same episodes, no regression
  const fs::path branch = Workspace("github_branch", "");
  FetchBaseline(main, branch);
  ASSERT_EQ(RunJob(job, branch, branch / "job.log"), 0) << ReadText(branch / "job.log");
  ExpectContains(branch / "job.log", "lander mc: gate no_regression: measured 1.0000: PASS");
  ExpectContains(branch / "job.log", "lander mc: all 3 gates hold");
  const nlohmann::json paired = Summary(branch / "mc")["baseline"]["variants"][0];
  EXPECT_EQ(paired["baseline_only"], 0);
  EXPECT_EQ(paired["now_only"], 0);
  EXPECT_TRUE(paired["newly_failing"].empty());
  EXPECT_EQ(test_support::WithoutTimings(Records(branch / "mc")),
            test_support::WithoutTimings(Records(main / "mc")));
  ExpectPublishedJunit(branch, job);
}

TEST(McCiRecipe, BadGatesAndForeignBaselinesStopTheBatchBeforeAnyEpisode) {
  const fs::path dir = test_support::FreshDir("lander_mc_ci_recipe", "bad_input");
  const auto lander_mc = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = {
        kLander, "mc", kScenario, "--runs", "2", "--out", (dir / "out").string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return RunProgram(args, dir, {}, dir / "log.txt");
  };
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--gate", "success_lower=>0.9"},
       "lander mc: --gate 'success_lower=>0.9': expected a comparison (>=, <=, ==, !=, >, <) "
       "after 'success_lower', found '=>0.9' (write '>=')\n"},
      {{"--gate", "errors==0", "--gate", "slope_p59<=10"},
       "lander mc: --gate 'slope_p59<=10': unknown metric 'slope_p59' (did you mean slope_p5?)"},
      {{"--gate", "failures.crashed==0"},
       "lander mc: --gate 'failures.crashed==0': unknown failure reason 'crashed' (did you mean "
       "crash?); the reasons are error, diverged, contacts_dropped, crash,"},
      {{"--gate", "no_regression"},
       "lander mc: --gate 'no_regression': compares with a baseline: pass --baseline DIR"},
      {{"--baseline", (dir / "nowhere").string()},
       "lander mc: --baseline " + (dir / "nowhere").string() + ": no such directory\n"}};
  for (const auto& [extra, message] : cases) {
    EXPECT_EQ(lander_mc(extra), 2) << extra.back();
    ExpectContains(dir / "log.txt", message);
    EXPECT_FALSE(fs::exists(dir / "out")) << "written before the bad input was found";
  }

  // one expression per --gate: a SCENARIO after it stays the scenario
  EXPECT_EQ(RunProgram({kLander, "mc", "--gate", "errors==0", kScenario, "--runs", "0", "--out",
                        (dir / "out").string()},
                       dir, {}, dir / "log.txt"),
            2);
  ExpectContains(dir / "log.txt", "lander mc: runs = 0: must be >= 1\n");

  // a baseline of other seeds: its batch.json says so
  const fs::path other = EmptyBatch(dir / "other", 3);
  EXPECT_EQ(lander_mc({"--seed0", "0", "--baseline", other.string()}), 2);
  ExpectContains(dir / "log.txt",
                 "lander mc: --baseline " + other.string() +
                     ": seeds differ: the baseline has 0..2 (seed0 0, runs 3), this batch 0..1 "
                     "(seed0 0, runs 2)\n");
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(McCiRecipe, MergeAndCompareCheckTheGatesOfFinishedBatches) {
  const fs::path dir = test_support::FreshDir("lander_mc_ci_recipe", "finished");
  const fs::path a = EmptyBatch(dir / "a", 3), b = EmptyBatch(dir / "b", 3);
  const fs::path log = dir / "log.txt";
  // `lander mc compare` runs nothing: gates on B, JUnit of B
  EXPECT_EQ(RunProgram({kLander, "mc", "compare", a.string(), b.string(), "--gate", "errors>=0",
                        "--junit", (dir / "compare.xml").string()},
                       dir, {}, log),
            0);
  ExpectContains(log, "lander mc compare: gate errors>=0: measured 0: PASS");
  EXPECT_EQ(test_support::SchemaErrors(dir / "compare.xml", kXsd), "");
  EXPECT_EQ(RunProgram({kLander, "mc", "compare", a.string(), b.string(), "--gate", "errors>="},
                       dir, {}, log),
            2);
  ExpectContains(log, "lander mc compare: --gate 'errors>=': expected a number after '>='");
  // `lander mc merge` checks the gates on the merged batch
  EXPECT_EQ(RunProgram({kLander, "mc", "merge", a.string(), "--out", (dir / "merged").string(),
                        "--gate", "episodes>=1", "--junit", (dir / "merged.xml").string()},
                       dir, {}, log),
            3);
  ExpectContains(log, "lander mc: gate episodes>=1: measured 0: FAIL");
  EXPECT_EQ(test_support::SchemaErrors(dir / "merged.xml", kXsd), "");
  EXPECT_EQ(RunProgram({kLander, "mc", "merge", a.string(), "--out", (dir / "merged2").string(),
                        "--gate", "episodes=>1"},
                       dir, {}, log),
            2);
  ExpectContains(log, "lander mc: merge: --gate 'episodes=>1': expected a comparison");
  EXPECT_FALSE(fs::exists(dir / "merged2"));
}

}  // namespace
}  // namespace lander::montecarlo
