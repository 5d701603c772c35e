#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app/montecarlo/batch_options.h"
#include "app/montecarlo/batch_plan.h"
#include "app/montecarlo/plots.h"

namespace lander::montecarlo {

// gives the safety map the touchdown points are drawn over (the scenario's world); nullopt, or an
// exception, leaves the map plot out
using BackdropProvider = std::function<std::optional<SafetyBackdrop>(const Manifest&)>;

// `lander mc`: runs the batch (or what --resume leaves of it) and writes DIR/results.jsonl,
// batch.json, summary.json, summary.md, the plots and report.html, then applies options.checks.
// returns the exit status: 0 done, 2 bad input (options, scenario, an existing batch, a gate or
// baseline, an episode that rejects its input), 1 an internal error, kGateFailedExit (3) done but
// a gate fails, 130 interrupted (SIGINT/SIGTERM; what finished is kept, --resume continues)
int RunBatch(const BatchOptions& options, const BackdropProvider& backdrop);

// `lander mc merge`: unites the results of shard directories of one batch into out, with a fresh
// summary, plots and report, then applies the checks. returns 0, 2 for unreadable, foreign or
// conflicting inputs (or a bad check), kGateFailedExit when a gate fails
int MergeBatches(const std::vector<std::string>& dirs, const std::string& out,
                 const BackdropProvider& backdrop, const CheckOptions& checks = {});

// a batch directory's batch.json; nullopt with *error naming the file when unreadable or no
// manifest
std::optional<Manifest> ReadManifest(const std::filesystem::path& path, std::string* error);

// the records of a batch directory's results.jsonl that belong to the manifest's episodes, sorted
// by variant then seed (one per episode, the first recorded wins)
std::vector<nlohmann::json> SortedRecords(const Manifest& manifest,
                                          const std::vector<nlohmann::json>& records);

}  // namespace lander::montecarlo
