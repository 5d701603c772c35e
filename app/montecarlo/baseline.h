#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/montecarlo/batch_plan.h"

namespace lander::montecarlo {

// an earlier batch of the same scenario and seeds (e.g. the main branch's), whose episodes the
// batch's are paired with seed by seed
struct Baseline {
  std::string dir;
  Manifest manifest;
  std::vector<nlohmann::json> records;  // sorted by variant then seed
};

// reads DIR/batch.json and DIR/results.jsonl and checks that the baseline holds the episodes of
// `now`: the same scenario, seed0, runs and variants, and every seed of now's shard (its own
// overrides may differ: that is what a comparison is for). nullopt with *error naming the
// difference ("--baseline mc/main: runs differ: the baseline has 20, this batch 10")
std::optional<Baseline> LoadBaseline(const std::string& dir, const Manifest& now,
                                     std::string* error);

// summary.json's "baseline": the baseline's directory and overrides, and per variant of now the
// pairs on the seeds both recorded: both succeed / only the baseline / only now / both fail,
// McNemar's exact p (two-sided), regression_p (that p when now lost more pairs than it won, else
// 1) and the seeds that newly fail, each with its failure reason and detail
nlohmann::json PairWithBaseline(const Baseline& baseline, const Manifest& now,
                                const std::vector<nlohmann::json>& records);

}  // namespace lander::montecarlo
