#include "app/montecarlo/gate.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include "app/montecarlo/batch_options.h"
#include "app/montecarlo/summary.h"
#include "core/did_you_mean.h"

namespace lander::montecarlo {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kNoRegression = "no_regression";
constexpr const char* kFailuresPrefix = "failures.";
const std::vector<std::string> kStats = {"median", "p5", "p95", "mean"};

// what a metric is: how its threshold is checked and its value printed
enum class Kind { kRate, kCount, kValue, kPValue };

struct Metric {
  Kind kind = Kind::kValue;
  bool needs_baseline = false;
};

double NumberIn(const nlohmann::json& node) { return node.is_number() ? node.get<double>() : kNaN; }

double Member(const nlohmann::json& object, const std::string& key) {
  return object.is_object() && object.contains(key) ? NumberIn(object[key]) : kNaN;
}

// "landing.slope_deg" -> "slope": the last part without its unit
std::string ShortName(const std::string& path) {
  std::string name = path.substr(path.rfind('.') + 1);
  for (const std::string unit : {"_deg", "_mps", "_wh", "_m", "_s"}) {
    if (name.size() > unit.size() && name.ends_with(unit)) {
      name.resize(name.size() - unit.size());
      break;
    }
  }
  return name;
}

// the summary metric ("landing.slope_deg") and statistic ("p95") behind "slope_p95"
std::optional<std::pair<std::string, std::string>> Distribution(const std::string& metric) {
  for (const std::string& path : SummaryMetrics()) {
    for (const std::string& stat : kStats) {
      if (metric == ShortName(path) + "_" + stat) return std::make_pair(path, stat);
    }
  }
  return std::nullopt;
}

// the metrics with a fixed name; failures.<reason> and the distributions come on top
const std::vector<std::pair<std::string, Metric>>& FixedMetrics() {
  static const std::vector<std::pair<std::string, Metric>> metrics = {
      {"success", {Kind::kRate, false}},       {"success_lower", {Kind::kRate, false}},
      {"success_upper", {Kind::kRate, false}}, {"episodes", {Kind::kCount, false}},
      {"successes", {Kind::kCount, false}},    {"errors", {Kind::kCount, false}},
      {"site_gt_safe", {Kind::kRate, false}},  {"regression_p", {Kind::kPValue, true}},
      {"newly_failing", {Kind::kCount, true}}};
  return metrics;
}

// the metric of a name, whatever the reason after failures.; nullopt when unknown
std::optional<Metric> Lookup(const std::string& name) {
  for (const auto& [fixed, metric] : FixedMetrics()) {
    if (name == fixed) return metric;
  }
  if (name.starts_with(kFailuresPrefix)) return Metric{Kind::kCount, false};
  if (Distribution(name)) return Metric{Kind::kValue, false};
  return std::nullopt;
}

bool Holds(double measured, Comparison comparison, double threshold) {
  if (!std::isfinite(measured)) return false;
  switch (comparison) {
    case Comparison::kGreaterEqual:
      return measured >= threshold;
    case Comparison::kLessEqual:
      return measured <= threshold;
    case Comparison::kEqual:
      return measured == threshold;
    case Comparison::kNotEqual:
      return measured != threshold;
    case Comparison::kGreater:
      return measured > threshold;
    case Comparison::kLess:
      return measured < threshold;
  }
  return false;
}

std::string Trim(const std::string& text) {
  const size_t begin = text.find_first_not_of(" \t");
  if (begin == std::string::npos) return "";
  return text.substr(begin, text.find_last_not_of(" \t") - begin + 1);
}

bool IsMetricChar(char ch) {
  return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '.';
}

std::optional<Gate> Fail(const std::string& expression, const std::string& why,
                         std::string* error) {
  *error = "--gate '" + expression + "': " + why;
  return std::nullopt;
}

}  // namespace

const char* ToString(Comparison comparison) {
  switch (comparison) {
    case Comparison::kGreaterEqual:
      return ">=";
    case Comparison::kLessEqual:
      return "<=";
    case Comparison::kEqual:
      return "==";
    case Comparison::kNotEqual:
      return "!=";
    case Comparison::kGreater:
      return ">";
    case Comparison::kLess:
      return "<";
  }
  return "?";
}

std::vector<std::string> GateMetricNames(const std::vector<std::string>& failure_reasons) {
  std::vector<std::string> names;
  for (const auto& [name, metric] : FixedMetrics()) names.push_back(name);
  names.push_back(kNoRegression);
  for (const std::string& reason : failure_reasons) names.push_back(kFailuresPrefix + reason);
  for (const std::string& path : SummaryMetrics()) {
    for (const std::string& stat : kStats) names.push_back(ShortName(path) + "_" + stat);
  }
  return names;
}

std::optional<Gate> ParseGate(const std::string& text,
                              const std::vector<std::string>& failure_reasons, std::string* error) {
  const std::string expression = Trim(text);
  if (expression.empty())
    return Fail(text, "empty; expected metric OP number, e.g. success_lower>=0.9", error);

  size_t at = 0;
  while (at < expression.size() && IsMetricChar(expression[at])) ++at;
  const std::string metric = expression.substr(0, at);
  if (metric.empty())
    return Fail(expression, "expected a metric name first, found '" + expression + "'", error);
  while (at < expression.size() && (expression[at] == ' ' || expression[at] == '\t')) ++at;
  const std::string rest = expression.substr(at);

  Gate gate;
  gate.expression = expression;
  if (metric == kNoRegression) {
    if (!rest.empty())
      return Fail(
          expression,
          "no_regression takes no comparison (it means regression_p>=0.05); found '" + rest + "'",
          error);
    gate.metric = "regression_p";
    gate.comparison = Comparison::kGreaterEqual;
    gate.threshold = 0.05;
    gate.needs_baseline = true;
    return gate;
  }

  // the metric first: a misspelt name is the likelier mistake and the more useful message
  const std::optional<Metric> known = Lookup(metric);
  if (metric.starts_with(kFailuresPrefix)) {
    const std::string reason = metric.substr(std::string(kFailuresPrefix).size());
    if (std::find(failure_reasons.begin(), failure_reasons.end(), reason) ==
        failure_reasons.end()) {
      const std::string guess = DidYouMean(reason, failure_reasons);
      std::string known_reasons;
      for (const std::string& r : failure_reasons)
        known_reasons += (known_reasons.empty() ? "" : ", ") + r;
      return Fail(expression,
                  "unknown failure reason '" + reason + "'" +
                      (guess.empty() ? "" : " (did you mean " + guess + "?)") +
                      "; the reasons are " + known_reasons,
                  error);
    }
  } else if (!known) {
    const std::string guess = DidYouMean(metric, GateMetricNames(failure_reasons));
    return Fail(expression,
                "unknown metric '" + metric + "'" +
                    (guess.empty() ? "" : " (did you mean " + guess + "?)") +
                    "; see `lander mc --help` or docs/montecarlo.md for the metrics",
                error);
  }
  gate.metric = metric;
  gate.needs_baseline = known->needs_baseline;

  // the longest operator that matches: ">=" before ">"
  std::optional<Comparison> comparison;
  size_t length = 0;
  for (Comparison c : {Comparison::kGreaterEqual, Comparison::kLessEqual, Comparison::kEqual,
                       Comparison::kNotEqual, Comparison::kGreater, Comparison::kLess}) {
    const std::string op = ToString(c);
    if (rest.starts_with(op) && op.size() > length) {
      comparison = c;
      length = op.size();
    }
  }
  if (!comparison) {
    const std::string found = rest.empty() ? "nothing" : "'" + rest + "'";
    const std::string hint = rest.starts_with("=>")   ? " (write '>=')"
                             : rest.starts_with("=<") ? " (write '<=')"
                             : rest.starts_with("=")  ? " ('=' is not one: write '==')"
                                                      : "";
    return Fail(expression,
                "expected a comparison (>=, <=, ==, !=, >, <) after '" + metric + "', found " +
                    found + hint,
                error);
  }
  gate.comparison = *comparison;

  const std::string number = Trim(rest.substr(length));
  if (number.empty())
    return Fail(expression, std::string("expected a number after '") + ToString(*comparison) + "'",
                error);
  if (!ParseNumber(number, &gate.threshold)) {
    const std::string hint = number.ends_with("%") ? " (rates are fractions: 0.9 for 90%)" : "";
    return Fail(expression, "'" + number + "' is not a number" + hint, error);
  }
  if ((known->kind == Kind::kRate || known->kind == Kind::kPValue) &&
      (gate.threshold < 0.0 || gate.threshold > 1.0))
    return Fail(
        expression,
        metric + " is a fraction in [0, 1]; " + number + " is outside it (for 90% write 0.9)",
        error);
  return gate;
}

GateResult EvaluateGate(const Gate& gate, const nlohmann::json& variant,
                        const nlohmann::json& paired) {
  GateResult result;
  result.expression = gate.expression;
  result.variant = variant.value("name", "");
  const nlohmann::json success = variant.value("success", nlohmann::json());
  const std::string& m = gate.metric;
  double measured = kNaN;
  if (m == "success") {
    measured = Member(success, "rate");
  } else if (m == "success_lower" || m == "success_upper") {
    const nlohmann::json ci =
        success.is_object() ? success.value("wilson95", nlohmann::json()) : nlohmann::json();
    if (ci.is_array() && ci.size() == 2) measured = NumberIn(ci[m == "success_lower" ? 0 : 1]);
  } else if (m == "episodes" || m == "successes") {
    measured = Member(success, m);
  } else if (m == "errors") {
    measured = Member(variant, "errors");
  } else if (m == "site_gt_safe") {
    measured = Member(variant.value("site_gt_safe", nlohmann::json()), "rate");
  } else if (m == "regression_p") {
    measured = Member(paired, "regression_p");
  } else if (m == "newly_failing") {
    measured = Member(paired, "baseline_only");
  } else if (m.starts_with(kFailuresPrefix)) {
    // a reason no episode failed with is absent from the summary: zero of them
    const nlohmann::json reasons = variant.value("failure_reasons", nlohmann::json::object());
    const std::string reason = m.substr(std::string(kFailuresPrefix).size());
    measured = reasons.contains(reason) ? NumberIn(reasons[reason]) : 0.0;
  } else if (const auto d = Distribution(m)) {
    const nlohmann::json metrics = variant.value("metrics", nlohmann::json::object());
    if (metrics.contains(d->first)) measured = Member(metrics[d->first], d->second);
  }
  result.measured = measured;
  result.pass = Holds(measured, gate.comparison, gate.threshold);
  return result;
}

std::string MeasuredText(const Gate& gate, double measured) {
  if (!std::isfinite(measured)) return "n/a";
  const std::optional<Metric> metric = Lookup(gate.metric);
  const Kind kind = metric ? metric->kind : Kind::kValue;
  return FormatNumber(measured, kind == Kind::kCount ? 0 : kind == Kind::kValue ? 3 : 4);
}

}  // namespace lander::montecarlo
