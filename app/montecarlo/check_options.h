#pragma once

#include <string>
#include <vector>

namespace lander::montecarlo {

// the exit status of `lander mc` when the batch completed but a --gate does not hold (0 = all
// hold, 1 = an internal error, 2 = bad input)
constexpr int kGateFailedExit = 3;

// what a batch is checked against once it is complete (after a run, a --resume, a merge, or by
// `lander mc compare`): the CI side of `lander mc`
struct CheckOptions {
  // --gate expressions (see gate.h), e.g. "success_lower>=0.9"; each must hold on every variant,
  // else the exit status is kGateFailedExit. empty: no gates
  std::vector<std::string> gates;
  // --baseline DIR: an earlier batch of the same scenario and seeds whose episodes are paired
  // with this batch's by seed (baseline.h). "": none; the gates no_regression, regression_p and
  // newly_failing need one
  std::string baseline;
  // --junit FILE: JUnit XML with one testcase per episode and per gate. "": none
  std::string junit;
  // the names a failures.<reason> gate accepts: "error" (an episode process that gave no result)
  // and, filled in by the `lander` command, every failure reason of `lander run`
  std::vector<std::string> failure_reasons = {"error"};

  std::string Validate() const;  // "" or the first bad gate or option, named
};

}  // namespace lander::montecarlo
