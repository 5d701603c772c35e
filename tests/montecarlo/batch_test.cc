// lander mc batches run in-process against fake_episode (a stand-in for `lander run` that writes
// result.json from the seed, or crashes, hangs or rejects its input on listed seeds)
#include "app/montecarlo/batch.h"

#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "app/montecarlo/episode_record.h"
#include "app/montecarlo/results_log.h"
#include "app/montecarlo/statistics.h"
#include "tests/support/mc_files.h"

namespace lander::montecarlo {
namespace {

namespace fs = std::filesystem;
using test_support::Records;
using test_support::SummaryWithoutTiming;

fs::path FreshDir(const std::string& name) {
  return test_support::FreshDir("lander_mc_batch_test", name);
}

std::string WriteFakeScenario(const fs::path& dir, const nlohmann::json& config) {
  const fs::path path = dir / "fake_scenario.json";
  std::ofstream(path) << config.dump();
  return path.string();
}

BatchOptions Options(const std::string& scenario, const fs::path& out, int runs, int jobs) {
  BatchOptions o;
  o.scenario = scenario;
  o.out = out.string();
  o.runs = runs;
  o.jobs = jobs;
  o.seed0 = 10;
  o.timeout_s = 30.0;
  o.episode_command = FAKE_EPISODE;
  return o;
}

TEST(Batch, CrashAndHangAreRecordedAsErrorsAndTheBatchCompletes) {
  const fs::path dir = FreshDir("crash_hang");
  const std::string scenario = WriteFakeScenario(dir, {{"crash", {12}}, {"hang", {14}}});
  BatchOptions o = Options(scenario, dir / "out", 6, 2);
  o.timeout_s = 2.0;
  ASSERT_EQ(RunBatch(o, nullptr), 0);
  const std::vector<nlohmann::json> records = Records(dir / "out");
  ASSERT_EQ(records.size(), 6u);
  for (const nlohmann::json& r : records) {
    const uint64_t seed = r["seed"].get<uint64_t>();
    EXPECT_EQ(IsError(r), seed == 12 || seed == 14) << r.dump();
    if (seed == 12) {
      EXPECT_EQ(r["error"], "crash: signal 11 (Segmentation fault)");
    } else if (seed == 14) {
      EXPECT_EQ(r["error"].get<std::string>().rfind("timeout: no result within 2 s", 0), 0u);
    }
    if (IsError(r)) {
      EXPECT_FALSE(Succeeded(r));
      EXPECT_EQ(r["failure_reason"], "error");
      // the failed episode's folder and log stay for a look
      EXPECT_TRUE(
          fs::exists(EpisodeDirectory(dir / "out", MakeManifest(o), {0, seed}) / "log.txt"));
    }
  }
  const nlohmann::json summary = SummaryWithoutTiming(dir / "out");
  EXPECT_EQ(summary["variants"][0]["errors"], 2);
  EXPECT_EQ(summary["variants"][0]["failure_reasons"]["error"], 2);
  EXPECT_EQ(summary["variants"][0]["success"]["episodes"], 6);
}

TEST(Batch, ResultsDoNotDependOnJobs) {
  const fs::path dir = FreshDir("jobs");
  const std::string scenario = WriteFakeScenario(dir, {{"sleep_ms", 20}, {"crash", {13}}});
  ASSERT_EQ(RunBatch(Options(scenario, dir / "j1", 9, 1), nullptr), 0);
  ASSERT_EQ(RunBatch(Options(scenario, dir / "j3", 9, 3), nullptr), 0);
  const std::vector<nlohmann::json> a = Records(dir / "j1"), b = Records(dir / "j3");
  ASSERT_EQ(a.size(), 9u);
  EXPECT_EQ(test_support::WithoutTimings(a), test_support::WithoutTimings(b));
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i]["seed"], 10 + i);  // sorted by seed
  EXPECT_EQ(SummaryWithoutTiming(dir / "j1"), SummaryWithoutTiming(dir / "j3"));
  // the plots are a function of the records alone
  EXPECT_EQ(test_support::ReadText(dir / "j1" / "slope_hist.svg"),
            test_support::ReadText(dir / "j3" / "slope_hist.svg"));
}

TEST(Batch, ResumeRunsOnlyTheMissingSeeds) {
  const fs::path dir = FreshDir("resume");
  const std::string scenario = WriteFakeScenario(dir, {});
  ASSERT_EQ(RunBatch(Options(scenario, dir / "whole", 8, 2), nullptr), 0);

  BatchOptions part = Options(scenario, dir / "part", 4, 2);
  ASSERT_EQ(RunBatch(part, nullptr), 0);
  const std::vector<nlohmann::json> first = Records(dir / "part");
  // a kill mid-write leaves half a line: resume drops it and runs that episode again
  std::ofstream(dir / "part" / "results.jsonl", std::ios::app) << R"({"seed": 14, "variant": "de)";
  part.runs = 8;
  EXPECT_EQ(RunBatch(part, nullptr), 2);  // an existing batch needs --resume
  part.resume = true;
  ASSERT_EQ(RunBatch(part, nullptr), 0);
  const std::vector<nlohmann::json> resumed = Records(dir / "part");
  ASSERT_EQ(resumed.size(), 8u);
  EXPECT_EQ(test_support::WithoutTimings(resumed),
            test_support::WithoutTimings(Records(dir / "whole")));
  // the recorded four were not run again: their own timing is unchanged
  for (size_t i = 0; i < first.size(); ++i) EXPECT_EQ(resumed[i], first[i]);
  EXPECT_EQ(SummaryWithoutTiming(dir / "part"), SummaryWithoutTiming(dir / "whole"));

  // resuming into another batch's directory is refused
  BatchOptions other = part;
  other.sets = {"detector=better"};
  EXPECT_EQ(RunBatch(other, nullptr), 2);
}

TEST(Batch, AnEpisodeRejectingItsInputStopsTheBatch) {
  const fs::path dir = FreshDir("bad_input");
  const std::string scenario = WriteFakeScenario(dir, {{"bad_input", {11}}});
  ASSERT_EQ(RunBatch(Options(scenario, dir / "out", 4, 1), nullptr), 2);
  for (const nlohmann::json& r : Records(dir / "out")) EXPECT_NE(r["seed"], 11);
  BatchOptions missing = Options((dir / "nope.yaml").string(), dir / "out2", 4, 1);
  EXPECT_EQ(RunBatch(missing, nullptr), 2);
  EXPECT_FALSE(fs::exists(dir / "out2"));  // nothing written for bad input
}

TEST(Batch, ShardsMergeIntoTheUnshardedBatch) {
  const fs::path dir = FreshDir("shards");
  const std::string scenario = WriteFakeScenario(dir, {{"hang", {15}}});
  BatchOptions whole = Options(scenario, dir / "whole", 10, 2);
  whole.timeout_s = 1.0;
  whole.compare = VariantAxis{"detector", {"paper", "better"}};
  ASSERT_EQ(RunBatch(whole, nullptr), 0);
  std::vector<std::string> shards;
  for (int k = 1; k <= 3; ++k) {
    BatchOptions shard = whole;
    shard.jobs = 1;
    shard.shard = Shard{k, 3};
    shard.out = (dir / ("shard" + std::to_string(k))).string();
    ASSERT_EQ(RunBatch(shard, nullptr), 0);
    EXPECT_LT(Records(shard.out).size(), 20u);
    shards.push_back(shard.out);
  }
  ASSERT_EQ(MergeBatches(shards, (dir / "merged").string(), nullptr), 0);
  const std::vector<nlohmann::json> merged = Records(dir / "merged");
  ASSERT_EQ(merged.size(), 20u);
  EXPECT_EQ(test_support::WithoutTimings(merged),
            test_support::WithoutTimings(Records(dir / "whole")));
  EXPECT_EQ(SummaryWithoutTiming(dir / "merged"), SummaryWithoutTiming(dir / "whole"));
  // merging the same shard twice is harmless; a shard of another batch is refused
  EXPECT_EQ(MergeBatches({shards[0], shards[0]}, (dir / "twice").string(), nullptr), 0);
  BatchOptions foreign = Options(scenario, dir / "foreign", 2, 1);
  ASSERT_EQ(RunBatch(foreign, nullptr), 0);
  EXPECT_EQ(MergeBatches({shards[0], foreign.out}, (dir / "mixed").string(), nullptr), 2);
}

TEST(Batch, CompareCountsThePairsForMcNemar) {
  const fs::path dir = FreshDir("compare");
  const std::string scenario = WriteFakeScenario(dir, {});
  BatchOptions o = Options(scenario, dir / "out", 40, 2);
  o.compare = VariantAxis{"detector", {"paper", "better"}};
  ASSERT_EQ(RunBatch(o, nullptr), 0);
  // count the pairs from the records themselves
  std::map<uint64_t, bool> paper, better;
  for (const nlohmann::json& r : Records(dir / "out"))
    (r["variant"] == "detector=paper" ? paper : better)[r["seed"]] = Succeeded(r);
  int b = 0, c = 0, paper_wins = 0;
  for (const auto& [seed, ok] : paper) {
    b += ok && !better[seed];
    c += !ok && better[seed];
    paper_wins += ok;
  }
  const nlohmann::json summary = SummaryWithoutTiming(dir / "out");
  const nlohmann::json& pair = summary["compare"]["pairs"][0];
  EXPECT_EQ(pair["pairs"], 40);
  EXPECT_EQ(pair["first_only"], b);
  EXPECT_EQ(pair["second_only"], c);
  EXPECT_GT(c, 0);  // the fake's better detector wins on the seeds between its two rates
  EXPECT_DOUBLE_EQ(pair["mcnemar_exact_p"].get<double>(), McNemarExactP(b, c));
  const nlohmann::json& rate = summary["variants"][0]["success"];
  EXPECT_EQ(rate["successes"], paper_wins);
  const Interval ci = WilsonInterval(paper_wins, 40);
  EXPECT_DOUBLE_EQ(rate["wilson95"][0].get<double>(), ci.lo);
  EXPECT_DOUBLE_EQ(rate["wilson95"][1].get<double>(), ci.hi);
}

TEST(Batch, WritesPlotsAndASelfContainedReport) {
  const fs::path dir = FreshDir("report");
  const std::string scenario = WriteFakeScenario(dir, {});
  BatchOptions o = Options(scenario, dir / "out", 12, 2);
  o.sweep = VariantAxis{"wind", {"0", "2", "4"}};
  // a synthetic world: the west half safe
  const BackdropProvider backdrop = [](const Manifest&) {
    SafetyBackdrop b;
    b.safe = cv::Mat(200, 200, CV_8U, cv::Scalar(0));
    b.safe.colRange(0, 100).setTo(255);
    b.frame = worlds::MapFrame{-10.0, 10.0, 0.1, 200, 200};
    b.caption = "test world";
    return std::optional<SafetyBackdrop>(b);
  };
  ASSERT_EQ(RunBatch(o, backdrop), 0);
  // gnuplot's SVGs, each with its title and data drawn; the map over its backdrop picture
  const std::vector<std::pair<const char*, const char*>> plots = {
      {"slope_hist.svg", "Terrain slope under the footprint at touchdown"},
      {"touchdown_error_cdf.svg", "Touchdown error: distance from the chosen site"},
      {"success_rate.svg", "Success rate against wind"},
      {"touchdown_map.svg", "Touchdown points over the ground-truth safety map"}};
  for (const auto& [file, title] : plots) {
    const std::string svg = test_support::ReadText(dir / "out" / file);
    EXPECT_EQ(svg.rfind("<?xml", 0), 0u) << file;
    EXPECT_NE(svg.find("Produced by GNUPLOT"), std::string::npos) << file;
    EXPECT_NE(svg.find(title), std::string::npos) << file << " lacks its title";
    EXPECT_NE(svg.find("</svg>"), std::string::npos) << file << " is cut short";
    EXPECT_EQ(svg.find("<script"), std::string::npos) << file;
    // a drawn series is a path beyond the frame's and the grid's few
    size_t paths = 0;
    for (size_t at = svg.find("<path"); at != std::string::npos; at = svg.find("<path", at + 1))
      ++paths;
    EXPECT_GT(paths, 10u) << file;
  }
  EXPECT_NE(
      test_support::ReadText(dir / "out" / "touchdown_map.svg").find("data:image/png;base64,"),
      std::string::npos)
      << "the safety map is not under the touchdown points";
  const std::string html = test_support::ReadText(dir / "out" / "report.html");
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  EXPECT_EQ(html.find("href="), std::string::npos);  // nothing fetched, nothing linked
  size_t images = 0;
  for (size_t at = html.find("data:image/svg+xml;base64,"); at != std::string::npos;
       at = html.find("data:image/svg+xml;base64,", at + 1))
    ++images;
  EXPECT_EQ(images, 4u);
  EXPECT_NE(html.find("Sweep of wind"), std::string::npos);
  const std::string md = test_support::ReadText(dir / "out" / "summary.md");
  EXPECT_NE(md.find("| wind=4 |"), std::string::npos);
}

TEST(Batch, TheFailureTableLinksTheKeptFailedEpisodesPages) {
  const fs::path dir = FreshDir("pages");
  // every episode writes a page; the failed ones keep their folder (--keep failed)
  const std::string scenario = WriteFakeScenario(dir, {{"report", true}, {"fail", {11, 13}}});
  ASSERT_EQ(RunBatch(Options(scenario, dir / "out", 6, 2), nullptr), 0);
  const std::string html = test_support::ReadText(dir / "out" / "report.html");
  const BatchOptions o = Options(scenario, dir / "out", 6, 2);
  int linked = 0;
  for (const nlohmann::json& r : Records(dir / "out")) {
    const uint64_t seed = r["seed"].get<uint64_t>();
    const fs::path page = EpisodeDirectory(dir / "out", MakeManifest(o), {0, seed}) / "report.html";
    const std::string href = "href=\"" + fs::relative(page, dir / "out").generic_string() +
                             "\">seed " + std::to_string(seed) + "</a>";
    if (Succeeded(r)) {
      EXPECT_FALSE(fs::exists(page)) << "seed " << seed << " succeeded: its folder goes";
      EXPECT_EQ(html.find(href), std::string::npos) << href;
    } else {
      EXPECT_TRUE(fs::exists(page)) << page;
      EXPECT_NE(html.find(href), std::string::npos) << "no link to " << page;
      ++linked;
    }
  }
  EXPECT_GE(linked, 2);  // seeds 11 and 13 at least
}

}  // namespace
}  // namespace lander::montecarlo
