#pragma once

#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/run/landing_score.h"

namespace lander::run {

// one success criterion of a run: what was measured against which threshold. the list below is
// the one place that names them: result.json's "criteria", the episode page and `lander run`'s
// summary all print it
struct Criterion {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  std::string name;  // stable key: "impact_speed", "slope", "no_crash", ...
  std::string what;  // in words, for a reader
  // a yes/no condition (the physics stayed valid, it touched down, ...): measured is 1 when it
  // holds, 0 when not, and there is no threshold
  bool condition = false;
  double measured = kNaN;   // NaN: not measured (the run never got that far)
  double threshold = kNaN;  // the limit measured must not exceed; NaN for a condition
  // the threshold is a floor, not a ceiling: measured must be at least it (the height above the
  // street on a designated structure)
  bool at_least = false;
  std::string unit;         // of measured and threshold ("" for a condition)
  bool passed = false;
  // what the run fails with when this is the first criterion that did not pass
  FailureReason reason = FailureReason::kNone;
};

// every criterion of a landing, in order: ScoreLanding's reason is the first one not passed (kNone
// when all pass); score holds the measures (ScoreLanding fills them before it calls this). with criteria.on_target two more close it: the rest point
// inside the designated structure's footprint, and high enough above the street round it
std::vector<Criterion> SuccessCriteriaTable(const LandingObservation& observation,
                                            const LandingScore& score,
                                            const SuccessCriteria& criteria);

// the table for result.json: name, what, measured (a number, a bool for a condition, null when
// not measured), threshold (null for a condition), comparison ("<=", ">=", null for a
// condition), unit, passed, reason
nlohmann::ordered_json CriteriaJson(const std::vector<Criterion>& table);

// a failure reason in words for a reader ("the vehicle landed too hard"), "" for kNone
const char* ExplainReason(FailureReason reason);

}  // namespace lander::run
