// the --gate grammar (metric, comparison, number; no_regression) and gates measured on the
// summary's own numbers
#include "app/montecarlo/gate.h"

#include <gtest/gtest.h>

#include <cmath>

#include "app/montecarlo/statistics.h"

namespace lander::montecarlo {
namespace {

const std::vector<std::string> kReasons = {"error", "crash", "slope", "off_target"};

Gate Parse(const std::string& text) {
  std::string error;
  const std::optional<Gate> gate = ParseGate(text, kReasons, &error);
  EXPECT_TRUE(gate) << text << ": " << error;
  return gate.value_or(Gate{});
}

std::string ErrorOf(const std::string& text) {
  std::string error;
  const std::optional<Gate> gate = ParseGate(text, kReasons, &error);
  EXPECT_FALSE(gate) << text << " parsed";
  return error;
}

// a variant of summary.json: 17 of 20 succeeded, 1 error, 2 slope failures
nlohmann::json Variant() {
  const Interval ci = WilsonInterval(17, 20);
  return {{"name", "default"},
          {"success",
           {{"successes", 17}, {"episodes", 20}, {"rate", 0.85}, {"wilson95", {ci.lo, ci.hi}}}},
          {"errors", 1},
          {"failure_reasons", {{"none", 17}, {"error", 1}, {"slope", 2}}},
          {"site_gt_safe", {{"rate", 0.9}}},
          {"metrics",
           {{"landing.slope_deg", {{"n", 19}, {"median", 4.0}, {"p95", 12.5}}},
            {"landing.touchdown_error_m", {{"n", 0}, {"median", nullptr}, {"p95", nullptr}}}}}};
}

TEST(GateGrammar, ParsesEveryComparisonWithOrWithoutBlanks) {
  const std::vector<std::pair<std::string, Comparison>> cases = {
      {"success>=0.8", Comparison::kGreaterEqual},
      {"success <= 0.8", Comparison::kLessEqual},
      {"errors==0", Comparison::kEqual},
      {"errors != 3", Comparison::kNotEqual},
      {" slope_p95>10 ", Comparison::kGreater},
      {"touchdown_error_p95<1.5e0", Comparison::kLess}};
  for (const auto& [text, comparison] : cases) {
    const Gate gate = Parse(text);
    EXPECT_EQ(gate.comparison, comparison) << text;
    EXPECT_FALSE(gate.needs_baseline) << text;
  }
  const Gate gate = Parse("  touchdown_error_p95 < 1.5e0 ");
  EXPECT_EQ(gate.expression, "touchdown_error_p95 < 1.5e0");
  EXPECT_EQ(gate.metric, "touchdown_error_p95");
  EXPECT_DOUBLE_EQ(gate.threshold, 1.5);
}

TEST(GateGrammar, NoRegressionIsRegressionPAtFivePercent) {
  const Gate gate = Parse("no_regression");
  EXPECT_EQ(gate.metric, "regression_p");
  EXPECT_EQ(gate.comparison, Comparison::kGreaterEqual);
  EXPECT_DOUBLE_EQ(gate.threshold, 0.05);
  EXPECT_TRUE(gate.needs_baseline);
  EXPECT_TRUE(Parse("regression_p>=0.01").needs_baseline);
  EXPECT_TRUE(Parse("newly_failing<=2").needs_baseline);
}

TEST(GateGrammar, FailureReasonsAreMetrics) {
  EXPECT_EQ(Parse("failures.crash==0").metric, "failures.crash");
  EXPECT_EQ(Parse("failures.error<=1").metric, "failures.error");
}

TEST(GateGrammar, MalformedExpressionsNameTheirBadPart) {
  EXPECT_EQ(ErrorOf(""), "--gate '': empty; expected metric OP number, e.g. success_lower>=0.9");
  EXPECT_EQ(ErrorOf("sucess_lower>=0.9"),
            "--gate 'sucess_lower>=0.9': unknown metric 'sucess_lower' (did you mean "
            "success_lower?); see `lander mc --help` or docs/montecarlo.md for the metrics");
  EXPECT_EQ(ErrorOf("failures.crsh==0"),
            "--gate 'failures.crsh==0': unknown failure reason 'crsh' (did you mean crash?); "
            "the reasons are error, crash, slope, off_target");
  EXPECT_EQ(ErrorOf("success=0.9"),
            "--gate 'success=0.9': expected a comparison (>=, <=, ==, !=, >, <) after "
            "'success', found '=0.9' ('=' is not one: write '==')");
  EXPECT_EQ(ErrorOf("success_lower=>0.9"),
            "--gate 'success_lower=>0.9': expected a comparison (>=, <=, ==, !=, >, <) after "
            "'success_lower', found '=>0.9' (write '>=')");
  EXPECT_EQ(ErrorOf("errors"),
            "--gate 'errors': expected a comparison (>=, <=, ==, !=, >, <) after 'errors', "
            "found nothing");
  EXPECT_EQ(ErrorOf("errors<="), "--gate 'errors<=': expected a number after '<='");
  EXPECT_EQ(ErrorOf("errors<=few"), "--gate 'errors<=few': 'few' is not a number");
  EXPECT_EQ(ErrorOf("errors<=1 2"), "--gate 'errors<=1 2': '1 2' is not a number");
  EXPECT_EQ(ErrorOf("success>=90%"),
            "--gate 'success>=90%': '90%' is not a number (rates are fractions: 0.9 for 90%)");
  EXPECT_EQ(ErrorOf("success_lower>=90"),
            "--gate 'success_lower>=90': success_lower is a fraction in [0, 1]; 90 is outside it "
            "(for 90% write 0.9)");
  EXPECT_EQ(ErrorOf("errors<=nan"), "--gate 'errors<=nan': 'nan' is not a number");
  EXPECT_EQ(ErrorOf(">=0.9"), "--gate '>=0.9': expected a metric name first, found '>=0.9'");
  EXPECT_EQ(ErrorOf("no_regression>=0.1"),
            "--gate 'no_regression>=0.1': no_regression takes no comparison (it means "
            "regression_p>=0.05); found '>=0.1'");
  EXPECT_NE(ErrorOf("slope_p96<=10").find("unknown metric 'slope_p96' (did you mean slope_p95?)"),
            std::string::npos);
}

TEST(GateGrammar, EveryListedMetricParses) {
  const std::vector<std::string> names = GateMetricNames(kReasons);
  EXPECT_GT(names.size(), 50u);
  for (const std::string& name : names) {
    if (name == "no_regression") continue;
    std::string error;
    EXPECT_TRUE(ParseGate(name + ">=0", kReasons, &error)) << error;
  }
}

TEST(GateEvaluation, MeasuresTheSummarysOwnNumbers) {
  const nlohmann::json v = Variant();
  const nlohmann::json none;
  const Interval ci = WilsonInterval(17, 20);
  const GateResult lower = EvaluateGate(Parse("success_lower>=0.9"), v, none);
  EXPECT_DOUBLE_EQ(lower.measured, ci.lo);
  EXPECT_FALSE(lower.pass);  // 17/20 cannot show 90% with confidence
  EXPECT_EQ(lower.variant, "default");
  EXPECT_TRUE(EvaluateGate(Parse("success_lower>=0.6"), v, none).pass);
  EXPECT_DOUBLE_EQ(EvaluateGate(Parse("success_upper<=1"), v, none).measured, ci.hi);
  EXPECT_DOUBLE_EQ(EvaluateGate(Parse("success>=0.85"), v, none).measured, 0.85);
  EXPECT_TRUE(EvaluateGate(Parse("success>=0.85"), v, none).pass);  // >= holds at equality
  EXPECT_FALSE(EvaluateGate(Parse("success>0.85"), v, none).pass);
  EXPECT_FALSE(EvaluateGate(Parse("errors==0"), v, none).pass);
  EXPECT_TRUE(EvaluateGate(Parse("errors!=0"), v, none).pass);
  EXPECT_DOUBLE_EQ(EvaluateGate(Parse("failures.slope==2"), v, none).measured, 2.0);
  // a reason no episode failed with is absent from the summary: none of them
  const GateResult crash = EvaluateGate(Parse("failures.crash==0"), v, none);
  EXPECT_DOUBLE_EQ(crash.measured, 0.0);
  EXPECT_TRUE(crash.pass);
  EXPECT_DOUBLE_EQ(EvaluateGate(Parse("slope_p95<=12.5"), v, none).measured, 12.5);
  EXPECT_TRUE(EvaluateGate(Parse("slope_p95<=12.5"), v, none).pass);
  EXPECT_DOUBLE_EQ(EvaluateGate(Parse("slope_median<5"), v, none).measured, 4.0);
  EXPECT_DOUBLE_EQ(EvaluateGate(Parse("site_gt_safe>=0.9"), v, none).measured, 0.9);
  EXPECT_DOUBLE_EQ(EvaluateGate(Parse("episodes==20"), v, none).measured, 20.0);
}

TEST(GateEvaluation, AnUnmeasuredValueFailsEveryComparison) {
  // no episode had a touchdown error: nothing shows the gate holds
  const nlohmann::json v = Variant();
  for (const char* text :
       {"touchdown_error_p95<=1", "touchdown_error_p95>=1", "touchdown_error_p95!=1"}) {
    const Gate gate = Parse(text);
    const GateResult r = EvaluateGate(gate, v, nlohmann::json());
    EXPECT_TRUE(std::isnan(r.measured)) << text;
    EXPECT_FALSE(r.pass) << text;
    EXPECT_EQ(MeasuredText(gate, r.measured), "n/a");
  }
}

TEST(GateEvaluation, RegressionGatesReadThePairedComparison) {
  const nlohmann::json v = Variant();
  // 7 pairs lost, none won: McNemar p = 2 / 2^7
  const nlohmann::json lost = {{"baseline_only", 7},
                               {"now_only", 0},
                               {"mcnemar_exact_p", McNemarExactP(7, 0)},
                               {"regression_p", McNemarExactP(7, 0)}};
  const GateResult r = EvaluateGate(Parse("no_regression"), v, lost);
  EXPECT_DOUBLE_EQ(r.measured, 2.0 / 128.0);
  EXPECT_FALSE(r.pass);
  EXPECT_EQ(r.expression, "no_regression");
  EXPECT_DOUBLE_EQ(EvaluateGate(Parse("newly_failing<=2"), v, lost).measured, 7.0);
  const nlohmann::json same = {{"baseline_only", 0}, {"now_only", 0}, {"regression_p", 1.0}};
  EXPECT_TRUE(EvaluateGate(Parse("no_regression"), v, same).pass);
}

TEST(GateEvaluation, MeasuredTextByKind) {
  EXPECT_EQ(MeasuredText(Parse("errors==0"), 3.0), "3");
  EXPECT_EQ(MeasuredText(Parse("success_lower>=0.9"), 0.72246), "0.7225");
  EXPECT_EQ(MeasuredText(Parse("slope_p95<=10"), 12.34567), "12.346");
}

}  // namespace
}  // namespace lander::montecarlo
