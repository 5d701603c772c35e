// the CI side of lander mc, on batches of fake_episode: gates on the summary (after a run, a
// resume and a merge), a baseline paired by seed with McNemar's test, `lander mc compare`, and
// the JUnit file read back with an XML parser and checked against the schema
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "app/montecarlo/baseline.h"
#include "app/montecarlo/batch.h"
#include "app/montecarlo/compare_batches.h"
#include "app/montecarlo/episode_record.h"
#include "app/montecarlo/statistics.h"
#include "tests/support/mc_files.h"

namespace lander::montecarlo {
namespace {

namespace fs = std::filesystem;
using test_support::ReadText;
using test_support::Records;
using test_support::SummaryWithoutTiming;

const fs::path kJunitXsd = JUNIT_XSD;

fs::path FreshDir(const std::string& name) {
  return test_support::FreshDir("lander_mc_checks_test", name);
}

std::string WriteFakeScenario(const fs::path& dir, const nlohmann::json& config) {
  const fs::path path = dir / "fake_scenario.json";
  std::ofstream(path) << config.dump();
  return path.string();
}

// the failure reasons fake_episode reports, and the process error
CheckOptions Checks(const std::vector<std::string>& gates) {
  CheckOptions checks;
  checks.gates = gates;
  checks.failure_reasons = {"error", "crash", "slope", "off_target"};
  return checks;
}

BatchOptions Options(const std::string& scenario, const fs::path& out, int runs) {
  BatchOptions o;
  o.scenario = scenario;
  o.out = out.string();
  o.runs = runs;
  o.jobs = 2;
  o.seed0 = 10;
  o.timeout_s = 30.0;
  o.episode_command = FAKE_EPISODE;
  return o;
}

nlohmann::json Summary(const fs::path& out) {
  std::ifstream in(out / "summary.json");
  return nlohmann::json::parse(in);
}

// the result of the gate with this expression (on the first variant it names)
nlohmann::json GateResultOf(const nlohmann::json& summary, const std::string& expression) {
  for (const nlohmann::json& r : summary["gates"]["results"]) {
    if (r["expression"] == expression) return r;
  }
  ADD_FAILURE() << "no gate " << expression;
  return nlohmann::json();
}

// the file names, sizes and times of a directory tree: what "nothing written" compares
std::map<std::string, std::pair<uintmax_t, fs::file_time_type>> Listing(const fs::path& dir) {
  std::map<std::string, std::pair<uintmax_t, fs::file_time_type>> files;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file())
      files[fs::relative(e.path(), dir).string()] = {e.file_size(), e.last_write_time()};
  }
  return files;
}

// the pairs counted from the records of two batches of one variant
struct Pairs {
  int both = 0, baseline_only = 0, now_only = 0, neither = 0;
  std::vector<uint64_t> newly_failing;
};
Pairs CountPairs(const fs::path& baseline, const fs::path& now) {
  std::map<uint64_t, bool> before;
  for (const nlohmann::json& r : Records(baseline)) before[r["seed"]] = Succeeded(r);
  Pairs p;
  for (const nlohmann::json& r : Records(now)) {
    const bool was = before.at(r["seed"]), is = Succeeded(r);
    p.both += was && is;
    p.baseline_only += was && !is;
    p.now_only += !was && is;
    p.neither += !was && !is;
    if (was && !is) p.newly_failing.push_back(r["seed"]);
  }
  return p;
}

TEST(BatchGates, AllHoldingGatesExitZeroAndMeasureTheSummarysOwnNumbers) {
  const fs::path dir = FreshDir("hold");
  BatchOptions o = Options(WriteFakeScenario(dir, {}), dir / "out", 12);
  o.checks = Checks({"success_lower>=0.2", "errors==0", "slope_p95<=30", "failures.crash==0",
                     "touchdown_error_median < 1.5"});
  ASSERT_EQ(RunBatch(o, nullptr), 0);
  const nlohmann::json summary = Summary(dir / "out");
  const nlohmann::json& v = summary["variants"][0];
  ASSERT_TRUE(summary.contains("gates"));
  EXPECT_EQ(summary["gates"]["pass"], true);
  EXPECT_EQ(summary["gates"]["failed"], 0);
  ASSERT_EQ(summary["gates"]["results"].size(), 5u);
  EXPECT_EQ(GateResultOf(summary, "success_lower>=0.2")["measured"], v["success"]["wilson95"][0]);
  EXPECT_EQ(GateResultOf(summary, "errors==0")["measured"], v["errors"]);
  EXPECT_EQ(GateResultOf(summary, "slope_p95<=30")["measured"],
            v["metrics"]["landing.slope_deg"]["p95"]);
  EXPECT_EQ(GateResultOf(summary, "touchdown_error_median < 1.5")["measured"],
            v["metrics"]["landing.touchdown_error_m"]["median"]);
  EXPECT_EQ(GateResultOf(summary, "failures.crash==0")["measured"], 0.0);
  for (const nlohmann::json& r : summary["gates"]["results"]) {
    EXPECT_EQ(r["pass"], true) << r.dump();
    EXPECT_EQ(r["variant"], "default");
  }
  EXPECT_NE(ReadText(dir / "out" / "summary.md").find("## Gates: all hold"), std::string::npos);
  const std::string html = ReadText(dir / "out" / "report.html");
  EXPECT_NE(html.find("Gates: all hold"), std::string::npos);
  EXPECT_NE(html.find("<code>success_lower&gt;=0.2</code>"), std::string::npos);
}

TEST(BatchGates, AFailingGateExitsThreeAndIsCheckedAgainOnResumeAndMerge) {
  const fs::path dir = FreshDir("fail");
  BatchOptions o = Options(WriteFakeScenario(dir, {{"crash", {12}}}), dir / "out", 6);
  o.checks = Checks({"errors==0", "success>=0"});
  ASSERT_EQ(RunBatch(o, nullptr), kGateFailedExit);
  // the batch itself is complete and written whatever the gates say
  EXPECT_EQ(Records(dir / "out").size(), 6u);
  nlohmann::json summary = Summary(dir / "out");
  EXPECT_EQ(summary["gates"]["pass"], false);
  EXPECT_EQ(summary["gates"]["failed"], 1);
  EXPECT_EQ(GateResultOf(summary, "errors==0")["measured"], 1.0);
  EXPECT_EQ(GateResultOf(summary, "errors==0")["pass"], false);
  EXPECT_EQ(GateResultOf(summary, "success>=0")["pass"], true);
  EXPECT_NE(ReadText(dir / "out" / "report.html").find("<b>FAIL</b>"), std::string::npos);
  EXPECT_NE(ReadText(dir / "out" / "summary.md").find("## Gates: FAILED"), std::string::npos);

  // --resume of the finished batch runs nothing and checks the gates it is given now
  const std::vector<nlohmann::json> before = Records(dir / "out");
  o.resume = true;
  o.checks = Checks({"errors<=1"});
  ASSERT_EQ(RunBatch(o, nullptr), 0);
  EXPECT_EQ(Records(dir / "out"), before);
  summary = Summary(dir / "out");
  EXPECT_EQ(summary["gates"]["pass"], true);
  EXPECT_EQ(summary["gates"]["results"].size(), 1u);

  // so does a merge
  EXPECT_EQ(MergeBatches({o.out}, (dir / "merged").string(), nullptr, Checks({"errors==0"})),
            kGateFailedExit);
  EXPECT_EQ(Summary(dir / "merged")["gates"]["pass"], false);
  EXPECT_EQ(MergeBatches({o.out}, (dir / "merged2").string(), nullptr, Checks({"errors==1"})), 0);
}

TEST(BatchGates, AGateOnEveryVariantFailsWhenOneVariantFails) {
  const fs::path dir = FreshDir("variants");
  BatchOptions o = Options(WriteFakeScenario(dir, {}), dir / "out", 20);
  o.compare = VariantAxis{"detector", {"paper", "better"}};
  // the better detector's rate is 0.9, the paper one's 0.6 (fake_episode; on these seeds 0.95
  // and 0.7): 0.8 splits them
  o.checks = Checks({"success>=0.8"});
  ASSERT_EQ(RunBatch(o, nullptr), kGateFailedExit);
  const nlohmann::json summary = Summary(dir / "out");
  ASSERT_EQ(summary["gates"]["results"].size(), 2u);
  for (size_t v = 0; v < 2; ++v) {
    const nlohmann::json& r = summary["gates"]["results"][v];
    EXPECT_EQ(r["variant"], summary["variants"][v]["name"]);
    EXPECT_EQ(r["measured"], summary["variants"][v]["success"]["rate"]);
    EXPECT_EQ(r["pass"], r["measured"].get<double>() >= 0.8);
  }
  EXPECT_EQ(summary["gates"]["failed"], 1);
}

TEST(BatchGates, BadChecksAreBadInputBeforeAnyEpisodeRuns) {
  const fs::path dir = FreshDir("bad");
  const std::string scenario = WriteFakeScenario(dir, {});
  for (const std::vector<std::string>& gates : {std::vector<std::string>{"sucess>=0.9"},
                                                {"errors==0", "success_lower=>0.9"},
                                                {"failures.crsh==0"},
                                                {"success_lower>=90"},
                                                {"no_regression"}}) {
    BatchOptions o = Options(scenario, dir / "out", 4);
    o.checks = Checks(gates);
    EXPECT_NE(o.Validate(), "") << gates.back();
    EXPECT_EQ(RunBatch(o, nullptr), 2) << gates.back();
    EXPECT_FALSE(fs::exists(dir / "out")) << gates.back();
  }
  BatchOptions o = Options(scenario, dir / "out", 4);
  o.checks = Checks({});
  o.checks.junit = dir.string();  // a directory
  EXPECT_EQ(o.Validate(),
            "--junit " + dir.string() + ": is a directory; name the XML file to write");
  EXPECT_EQ(RunBatch(o, nullptr), 2);
  EXPECT_FALSE(fs::exists(dir / "out"));
  EXPECT_EQ(CheckOptions{}.Validate(), "");  // the defaults are valid
}

TEST(BatchBaseline, PairsTheEpisodesBySeedAndFlagsARegression) {
  const fs::path dir = FreshDir("regression");
  const std::string scenario = WriteFakeScenario(dir, {});
  // fake_episode succeeds with probability 0.9 - 0.1 wind, the same seeds failing first: wind 5
  // loses every seed with a draw between 0.4 and 0.9 and wins none
  BatchOptions main = Options(scenario, dir / "main", 30);
  main.sets = {"wind=0"};
  ASSERT_EQ(RunBatch(main, nullptr), 0);

  BatchOptions branch = Options(scenario, dir / "branch", 30);
  branch.sets = {"wind=5"};
  branch.checks = Checks({"no_regression", "newly_failing<=0", "success>=0"});
  branch.checks.baseline = main.out;
  ASSERT_EQ(RunBatch(branch, nullptr), kGateFailedExit);

  const Pairs p = CountPairs(dir / "main", dir / "branch");
  ASSERT_GT(p.baseline_only, 5);  // enough lost pairs for a significant loss
  EXPECT_EQ(p.now_only, 0);
  const nlohmann::json summary = Summary(dir / "branch");
  const nlohmann::json& b = summary["baseline"];
  EXPECT_EQ(b["dir"], main.out);
  EXPECT_EQ(b["sets"], nlohmann::json({"wind=0"}));
  const nlohmann::json& paired = b["variants"][0];
  EXPECT_EQ(paired["pairs"], 30);
  EXPECT_EQ(paired["both_success"], p.both);
  EXPECT_EQ(paired["baseline_only"], p.baseline_only);
  EXPECT_EQ(paired["now_only"], p.now_only);
  EXPECT_EQ(paired["both_fail"], p.neither);
  EXPECT_EQ(paired["unpaired"], 0);
  const double mcnemar = McNemarExactP(p.baseline_only, p.now_only);
  EXPECT_DOUBLE_EQ(paired["mcnemar_exact_p"].get<double>(), mcnemar);
  EXPECT_DOUBLE_EQ(paired["regression_p"].get<double>(), mcnemar);
  EXPECT_LT(mcnemar, 0.05);
  // the newly failing seeds, in seed order, each with its reason and the grader's detail
  ASSERT_EQ(paired["newly_failing"].size(), p.newly_failing.size());
  std::map<uint64_t, nlohmann::json> now;
  for (const nlohmann::json& r : Records(dir / "branch")) now[r["seed"]] = r;
  for (size_t i = 0; i < p.newly_failing.size(); ++i) {
    const nlohmann::json& f = paired["newly_failing"][i];
    EXPECT_EQ(f["seed"], p.newly_failing[i]);
    EXPECT_EQ(f["failure_reason"], now[p.newly_failing[i]]["failure_reason"]);
    EXPECT_EQ(f["detail"], now[p.newly_failing[i]]["detail"]);
    EXPECT_NE(f["detail"], "");
  }
  EXPECT_EQ(GateResultOf(summary, "no_regression")["measured"], paired["regression_p"]);
  EXPECT_EQ(GateResultOf(summary, "no_regression")["pass"], false);
  EXPECT_EQ(GateResultOf(summary, "newly_failing<=0")["measured"], p.baseline_only);
  EXPECT_EQ(summary["gates"]["failed"], 2);
  const std::string md = ReadText(dir / "branch" / "summary.md");
  EXPECT_NE(md.find("## Paired with the baseline " + main.out), std::string::npos);

  // the same code again: identical episodes, nothing lost
  BatchOptions same = Options(scenario, dir / "same", 30);
  same.sets = {"wind=0"};
  same.checks = Checks({"no_regression", "newly_failing==0"});
  same.checks.baseline = main.out;
  ASSERT_EQ(RunBatch(same, nullptr), 0);
  const nlohmann::json unchanged = Summary(dir / "same")["baseline"]["variants"][0];
  EXPECT_EQ(unchanged["baseline_only"], 0);
  EXPECT_EQ(unchanged["now_only"], 0);
  EXPECT_EQ(unchanged["regression_p"], 1.0);

  // a significant gain is no regression (the two-sided p is small, regression_p is 1)
  BatchOptions better = Options(scenario, dir / "better", 30);
  better.sets = {"wind=0"};
  better.checks = Checks({"no_regression"});
  better.checks.baseline = branch.out;
  ASSERT_EQ(RunBatch(better, nullptr), 0);
  const nlohmann::json gain = Summary(dir / "better")["baseline"]["variants"][0];
  EXPECT_EQ(gain["now_only"], p.baseline_only);
  EXPECT_LT(gain["mcnemar_exact_p"].get<double>(), 0.05);
  EXPECT_EQ(gain["regression_p"], 1.0);
}

TEST(BatchBaseline, AMismatchedBaselineIsBadInputNamingTheDifference) {
  const fs::path dir = FreshDir("mismatch");
  const std::string scenario = WriteFakeScenario(dir, {});
  const BatchOptions main = Options(scenario, dir / "main", 6);
  ASSERT_EQ(RunBatch(main, nullptr), 0);
  std::string error;

  BatchOptions now = Options(scenario, dir / "now", 8);
  EXPECT_FALSE(LoadBaseline(main.out, MakeManifest(now), &error));
  EXPECT_EQ(error, "--baseline " + main.out +
                       ": seeds differ: the baseline has 10..15 (seed0 10, runs 6), this batch "
                       "10..17 (seed0 10, runs 8)");
  now.checks = Checks({"no_regression"});
  now.checks.baseline = main.out;
  EXPECT_EQ(RunBatch(now, nullptr), 2);
  EXPECT_FALSE(fs::exists(now.out));  // refused before anything ran

  now = Options(scenario, dir / "now", 6);
  now.seed0 = 11;
  EXPECT_FALSE(LoadBaseline(main.out, MakeManifest(now), &error));
  EXPECT_NE(error.find("seeds differ"), std::string::npos) << error;

  fs::create_directories(dir / "other");
  now = Options(WriteFakeScenario(dir / "other", {}), dir / "now", 6);
  EXPECT_FALSE(LoadBaseline(main.out, MakeManifest(now), &error));
  EXPECT_EQ(error, "--baseline " + main.out + ": scenario differs: the baseline ran " + scenario +
                       ", this batch " + now.scenario);

  now = Options(scenario, dir / "now", 6);
  now.compare = VariantAxis{"detector", {"paper", "better"}};
  EXPECT_FALSE(LoadBaseline(main.out, MakeManifest(now), &error));
  EXPECT_EQ(error, "--baseline " + main.out +
                       ": variants differ: the baseline has [default], this batch "
                       "[detector=paper, detector=better]");

  BatchOptions shard = Options(scenario, dir / "shard", 6);
  shard.shard = Shard{2, 3};
  ASSERT_EQ(RunBatch(shard, nullptr), 0);
  now = Options(scenario, dir / "now", 6);
  EXPECT_FALSE(LoadBaseline(shard.out, MakeManifest(now), &error));
  EXPECT_NE(error.find("the baseline is shard 2/3 of its batch"), std::string::npos) << error;
  now.shard = Shard{2, 3};  // the same shard pairs
  EXPECT_TRUE(LoadBaseline(shard.out, MakeManifest(now), &error)) << error;

  EXPECT_FALSE(LoadBaseline((dir / "nowhere").string(), MakeManifest(now), &error));
  EXPECT_EQ(error, "--baseline " + (dir / "nowhere").string() + ": no such directory");
  EXPECT_FALSE(LoadBaseline(dir.string(), MakeManifest(now), &error));
  EXPECT_NE(error.find("batch.json: cannot read"), std::string::npos) << error;

  // the batch's own directory is no baseline
  BatchOptions self = main;
  self.resume = true;
  self.checks.baseline = main.out;
  EXPECT_EQ(RunBatch(self, nullptr), 2);
}

TEST(BatchJunit, OneTestcasePerEpisodeAndGateAgreeingWithTheSummaryAndTheSchema) {
  const fs::path dir = FreshDir("junit");
  BatchOptions o = Options(
      WriteFakeScenario(dir, {{"crash", {12}}, {"hang", {14}}, {"fail", {11}}}), dir / "out", 6);
  o.timeout_s = 2.0;
  o.compare = VariantAxis{"detector", {"paper", "better"}};
  o.checks = Checks({"errors==0", "success>=0"});
  o.checks.junit = (dir / "reports" / "junit.xml").string();  // its folder is made
  ASSERT_EQ(RunBatch(o, nullptr), kGateFailedExit);

  const fs::path xml = o.checks.junit;
  EXPECT_EQ(test_support::SchemaErrors(xml, kJunitXsd), "");
  const test_support::JunitFile junit = test_support::ReadJunit(xml);
  const nlohmann::json summary = Summary(dir / "out");
  test_support::ExpectJunitMatchesSummary(junit, summary);
  EXPECT_EQ(junit.tests, 12 + 4);
  EXPECT_EQ(junit.errors, 4);  // seeds 12 and 14 in both variants

  std::map<std::string, nlohmann::json> records;  // by "variant seed"
  for (const nlohmann::json& r : Records(dir / "out"))
    records[r["variant"].get<std::string>() + " " + std::to_string(r["seed"].get<uint64_t>())] = r;
  std::set<std::string> suites;
  for (const test_support::JunitCase& c : junit.cases) {
    suites.insert(c.suite);
    if (c.name.rfind("gate ", 0) == 0) {
      EXPECT_EQ(c.classname.substr(c.classname.size() - 6), ".gates");
      EXPECT_EQ(c.outcome, c.name == "gate errors==0" ? "failure" : "") << c.name;
      if (!c.outcome.empty()) {
        EXPECT_EQ(c.message, "measured 2, needs errors==0");
      }
      continue;
    }
    const std::string variant =
        c.suite.find("better") != std::string::npos ? "detector=better" : "detector=paper";
    const std::string seed = c.name.substr(c.name.rfind(' ') + 1);
    EXPECT_EQ(c.name, "fake_scenario seed " + seed);
    const nlohmann::json& r = records.at(variant + " " + seed);
    EXPECT_NEAR(c.time_s, NumberAt(r, "timing.episode_wall_s"), 5e-4) << c.name;
    if (seed == "12" || seed == "14") {
      EXPECT_EQ(c.outcome, "error") << c.name;
      EXPECT_EQ(c.type, "error");
      EXPECT_EQ(c.message, "error: " + r["error"].get<std::string>());
    } else if (Succeeded(r)) {
      EXPECT_EQ(c.outcome, "") << c.name;
    } else {
      EXPECT_EQ(c.outcome, "failure") << c.name;
      EXPECT_EQ(c.type, r["failure_reason"]);
      EXPECT_EQ(c.message,
                r["failure_reason"].get<std::string>() + ": " + r["detail"].get<std::string>());
    }
  }
  EXPECT_EQ(suites, (std::set<std::string>{"fake_scenario [detector=paper]",
                                           "fake_scenario [detector=better]"}));
}

TEST(BatchCompare, PairsTwoFinishedBatchesWithoutRunningOrWritingThem) {
  const fs::path dir = FreshDir("compare");
  const std::string scenario = WriteFakeScenario(dir, {});
  BatchOptions a = Options(scenario, dir / "a", 30);
  a.sets = {"wind=0"};
  ASSERT_EQ(RunBatch(a, nullptr), 0);
  BatchOptions b = Options(scenario, dir / "b", 30);
  b.sets = {"wind=5"};
  ASSERT_EQ(RunBatch(b, nullptr), 0);
  const auto listing_a = Listing(dir / "a"), listing_b = Listing(dir / "b");

  CheckOptions checks = Checks({"no_regression", "success>=0"});
  checks.junit = (dir / "compare.xml").string();
  ASSERT_EQ(CompareBatches(a.out, b.out, checks), kGateFailedExit);
  EXPECT_EQ(Listing(dir / "a"), listing_a);
  EXPECT_EQ(Listing(dir / "b"), listing_b);

  const test_support::JunitFile junit = test_support::ReadJunit(checks.junit);
  EXPECT_EQ(test_support::SchemaErrors(checks.junit, kJunitXsd), "");
  // B's episodes and the two gates, the regression gate failing
  nlohmann::json summary = SummaryWithoutTiming(dir / "b");
  const Pairs p = CountPairs(dir / "a", dir / "b");
  summary["gates"] = {{"pass", false},
                      {"results",
                       {{{"expression", "no_regression"}, {"pass", false}},
                        {{"expression", "success>=0"}, {"pass", true}}}}};
  test_support::ExpectJunitMatchesSummary(junit, summary);
  EXPECT_EQ(junit.cases.back().name, "gate success>=0");
  EXPECT_GT(p.baseline_only, 5);

  EXPECT_EQ(CompareBatches(a.out, b.out, Checks({})), 0);                 // no gate: a report only
  EXPECT_EQ(CompareBatches(b.out, a.out, Checks({"no_regression"})), 0);  // a gain
  BatchOptions fewer = Options(scenario, dir / "fewer", 4);
  ASSERT_EQ(RunBatch(fewer, nullptr), 0);
  EXPECT_EQ(CompareBatches(a.out, fewer.out, Checks({})), 2);  // other seeds
  EXPECT_EQ(CompareBatches(a.out, (dir / "nowhere").string(), Checks({})), 2);
  EXPECT_EQ(CompareBatches(a.out, b.out, Checks({"regression_p>=2"})), 2);
}

}  // namespace
}  // namespace lander::montecarlo
