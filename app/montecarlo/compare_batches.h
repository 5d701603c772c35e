#pragma once

#include <string>

#include "app/montecarlo/check_options.h"

namespace lander::montecarlo {

// `lander mc compare DIR_A DIR_B`: pairs the episodes of two finished batches of the same
// scenario and seeds by seed, A the baseline (checks.baseline is set to it), without running or
// writing anything but --junit: the paired table, McNemar's exact p and B's newly failing seeds,
// then the gates on B's summary. returns 0, 2 for bad input (a directory that is no batch, two
// batches that differ), or kGateFailedExit when a gate fails
int CompareBatches(const std::string& dir_a, const std::string& dir_b, CheckOptions checks);

}  // namespace lander::montecarlo
