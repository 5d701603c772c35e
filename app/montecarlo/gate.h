#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace lander::montecarlo {

// the comparison of a gate: measured OP threshold
enum class Comparison { kGreaterEqual, kLessEqual, kEqual, kNotEqual, kGreater, kLess };
const char* ToString(Comparison comparison);  // ">=", "<=", "==", "!=", ">", "<"

// one `--gate` expression, parsed: metric OP number, or the word no_regression
// (= regression_p >= 0.05)
struct Gate {
  std::string expression;  // as written, without surrounding blanks
  std::string metric;      // "success_lower", "failures.crash", "slope_p95", "regression_p", ...
  Comparison comparison = Comparison::kGreaterEqual;
  double threshold = 0.0;
  bool needs_baseline = false;  // measured on the paired comparison with --baseline
};

// the grammar, one gate per expression (blanks allowed between the parts):
//   gate   = metric op number | "no_regression"
//   op     = ">=" | "<=" | "==" | "!=" | ">" | "<"
//   metric = success | success_lower | success_upper | episodes | successes | errors
//          | site_gt_safe | failures.<reason> | <name>_<stat> | regression_p | newly_failing
// with <name>_<stat> a distribution of the summary (slope_p95, touchdown_error_median, ...;
// GateMetricNames lists them). a rate or a p-value is compared as a fraction in [0, 1].
// failure_reasons are the names failures.<reason> accepts. nullopt with *error naming the bad
// part ("unknown metric 'sucess' (did you mean success?)") for anything else
std::optional<Gate> ParseGate(const std::string& text,
                              const std::vector<std::string>& failure_reasons, std::string* error);

// every metric name a gate accepts, failures.<reason> spelt out for the given reasons
std::vector<std::string> GateMetricNames(const std::vector<std::string>& failure_reasons);

// one gate measured on one variant of the summary
struct GateResult {
  std::string expression;
  std::string variant;
  double measured = 0.0;  // NaN when the summary has no value (e.g. no touchdown for slope_p95)
  bool pass = false;      // the comparison holds; never for an unmeasured value
};

// measures the gate on a variant's entry of summary.json ("variants"[i]) and, for a baseline
// gate, on that variant's entry of the paired comparison (summary "baseline" "variants"[i])
GateResult EvaluateGate(const Gate& gate, const nlohmann::json& variant,
                        const nlohmann::json& paired);

// "0.7225", "3", "12.346", "n/a": the measured value as the gate lines and the report print it
std::string MeasuredText(const Gate& gate, double measured);

}  // namespace lander::montecarlo
