#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/montecarlo/batch_plan.h"

namespace lander::montecarlo {

// how this invocation of the batch went on the clock (absent for a merge)
struct SessionTiming {
  int jobs = 1;         // episodes at once
  double wall_s = 0.0;  // s from the first start to the last finish
  int episodes = 0;     // episodes this session ran (resumed ones are not counted)
  double sim_s = 0.0;   // s simulated by those episodes together
};

// the metrics summarised as median/p5/p95 (and mean), as dotted paths into a record
const std::vector<std::string>& SummaryMetrics();

// summary.json from the records of a batch (any order): per variant the success rate with its
// Wilson 95% interval, failure reasons, metric distributions; paired McNemar comparisons against
// the first variant for --compare; success against value for --sweep. everything that depends on
// the clock is under "timing", so the rest is a function of the episodes alone
nlohmann::json Summarize(const Manifest& manifest, const std::vector<nlohmann::json>& records,
                         const std::optional<SessionTiming>& session);

// summary.md: the same as tables
std::string SummaryMarkdown(const nlohmann::json& summary);

// one sentence per variant for a paper or a CI log: "98.5% success over 400 seeded episodes
// (95% CI 96.8-99.3%), median slope at touchdown 3.1 deg"
std::string Headline(const nlohmann::json& variant_summary);

// "12.3" style number for tables; "–" for NaN/null
std::string FormatNumber(const nlohmann::json& value, int decimals);

}  // namespace lander::montecarlo
