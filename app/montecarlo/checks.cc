#include "app/montecarlo/checks.h"

#include <cmath>
#include <cstdio>

#include "app/montecarlo/check_report.h"
#include "app/montecarlo/junit.h"
#include "app/montecarlo/results_log.h"

namespace lander::montecarlo {

namespace fs = std::filesystem;

std::optional<Checks> Checks::Prepare(const CheckOptions& options, const Manifest& now,
                                      const fs::path& out, std::string* error) {
  if (std::string why = options.Validate(); !why.empty()) {
    *error = why;
    return std::nullopt;
  }
  Checks checks;
  checks.options_ = options;
  for (const std::string& text : options.gates)
    checks.gates_.push_back(*ParseGate(text, options.failure_reasons, error));
  if (!options.baseline.empty()) {
    std::error_code ignored;
    if (!out.empty() && fs::equivalent(options.baseline, out, ignored)) {
      *error = "--baseline " + options.baseline + ": is this batch's own directory";
      return std::nullopt;
    }
    checks.baseline_ = LoadBaseline(options.baseline, now, error);
    if (!checks.baseline_) return std::nullopt;
  }
  return checks;
}

void Checks::AddTo(const Manifest& now, const std::vector<nlohmann::json>& records,
                   nlohmann::json* summary) const {
  if (baseline_) (*summary)["baseline"] = PairWithBaseline(*baseline_, now, records);
  if (gates_.empty()) return;
  nlohmann::json results = nlohmann::json::array();
  int failed = 0;
  for (const Gate& gate : gates_) {
    const nlohmann::json& variants = (*summary)["variants"];
    for (size_t v = 0; v < variants.size(); ++v) {
      const nlohmann::json paired =
          baseline_ ? (*summary)["baseline"]["variants"][v] : nlohmann::json();
      const GateResult r = EvaluateGate(gate, variants[v], paired);
      failed += !r.pass;
      results.push_back(
          {{"expression", r.expression},
           {"variant", r.variant},
           {"metric", gate.metric},
           {"comparison", ToString(gate.comparison)},
           {"threshold", gate.threshold},
           {"measured", std::isfinite(r.measured) ? nlohmann::json(r.measured) : nlohmann::json()},
           {"measured_text", MeasuredText(gate, r.measured)},
           {"pass", r.pass}});
    }
  }
  (*summary)["gates"] = {{"pass", failed == 0}, {"failed", failed}, {"results", results}};
}

int Checks::Finish(const Manifest& now, const std::vector<nlohmann::json>& records,
                   const nlohmann::json& summary, const fs::path& batch_dir,
                   const std::string& prefix) const {
  if (!options_.junit.empty()) {
    const fs::path path(options_.junit);
    if (path.has_parent_path()) fs::create_directories(path.parent_path());
    WriteFileAtomically(path, JunitXml(now, records, summary, batch_dir));
  }
  std::fputs(BaselineLines(summary, prefix).c_str(), stdout);
  std::fputs(GateLines(summary, prefix).c_str(), stdout);
  if (!options_.junit.empty())
    std::printf("%s: wrote %s (JUnit XML)\n", prefix.c_str(), options_.junit.c_str());
  std::fflush(stdout);
  const bool failed = summary.contains("gates") && !summary["gates"]["pass"].get<bool>();
  return failed ? kGateFailedExit : 0;
}

}  // namespace lander::montecarlo
