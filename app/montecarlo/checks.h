#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/montecarlo/baseline.h"
#include "app/montecarlo/batch_plan.h"
#include "app/montecarlo/check_options.h"
#include "app/montecarlo/gate.h"

namespace lander::montecarlo {

// the checks of one batch, ready before its first episode runs: the gates parsed and the
// baseline read and matched, so bad input stops the batch before anything runs
class Checks {
 public:
  // nullopt with *error for a bad gate or option, or a baseline that does not fit `now` (or is
  // the batch's own directory out)
  static std::optional<Checks> Prepare(const CheckOptions& options, const Manifest& now,
                                       const std::filesystem::path& out, std::string* error);

  // adds to summary.json what the checks measure, from the summary's own numbers: "baseline"
  // (the paired comparison, with --baseline) and "gates" (every gate on every variant, its
  // measured value and verdict, with --gate)
  void AddTo(const Manifest& now, const std::vector<nlohmann::json>& records,
             nlohmann::json* summary) const;

  // writes --junit, prints the paired comparison and one line per gate (expression, measured
  // value, verdict) after `prefix`; returns 0, or kGateFailedExit when a gate fails
  int Finish(const Manifest& now, const std::vector<nlohmann::json>& records,
             const nlohmann::json& summary, const std::filesystem::path& batch_dir,
             const std::string& prefix) const;

 private:
  CheckOptions options_;
  std::vector<Gate> gates_;
  std::optional<Baseline> baseline_;
};

}  // namespace lander::montecarlo
