#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace lander::montecarlo {

// the summary's "baseline" and "gates" (checks.h) as text, for every place that shows them; each
// is "" when the summary has no such part

// the console: per variant the paired table ("both succeed 7, only baseline 2, only now 0, both
// fail 1"), McNemar's p and the newly failing seeds with their reasons, each line after prefix
std::string BaselineLines(const nlohmann::json& summary, const std::string& prefix);
// the console: one line per gate and variant (expression, measured value, PASS/FAIL), then the
// verdict of all
std::string GateLines(const nlohmann::json& summary, const std::string& prefix);

// summary.md: the same as tables
std::string ChecksMarkdown(const nlohmann::json& summary);
// report.html: the same as tables (no scripts, nothing fetched)
std::string ChecksHtml(const nlohmann::json& summary);

}  // namespace lander::montecarlo
