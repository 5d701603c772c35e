#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/run/episode.h"
#include "app/run/result_json.h"

namespace lander::run {

// writes the run's directory: result.json and the artifacts. everything goes to DIR.partial
// first and is moved into DIR only when complete, result.json last, so a reader (Monte Carlo)
// that sees DIR/result.json sees the whole run. DIR itself is kept (a caller may have created
// it and keep its own files there, e.g. a log); only the entries the run writes are replaced.
// returns the names written; throws std::runtime_error naming a file that cannot be written
std::vector<std::string> WriteRunDirectory(const Episode& episode,
                                           const scoring::DetectionScore& detection,
                                           const std::filesystem::path& dir);

// removes a result.json left in dir by an earlier run, so a run that dies leaves none
void RemoveStaleResult(const std::filesystem::path& dir);

}  // namespace lander::run
