#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/run/episode.h"
#include "app/run/result_json.h"

namespace lander::run {

// what the run directory gets besides result.json and the scenario's outputs
struct RunOutputOptions {
  bool report_html = true;    // report.html, the episode page (`lander run --report html`)
  std::string scenario_yaml;  // the scenario as run, for the page
};

struct RunOutput {
  std::vector<std::string> names;  // the entries written, sorted
  nlohmann::ordered_json result;   // result.json as written
  double report_s = 0.0;           // s of wall time to build report.html (0 without one)
  double report_cpu_s = 0.0;       // s of cpu time for it, gnuplot's included
};

// writes the run's directory: result.json, the artifacts and the episode page. everything goes
// to DIR.partial first and is moved into DIR only when complete, result.json last, so a reader
// (Monte Carlo) that sees DIR/result.json sees the whole run. DIR itself is kept (a caller may
// have created it and keep its own files there, e.g. a log); only the entries the run writes
// are replaced. the page's build time goes into result.json's timing.report_s (wall) and
// report_cpu_s. throws
// std::runtime_error naming a file that cannot be written, page::GnuplotError when the page's
// plots cannot be drawn
RunOutput WriteRunDirectory(const Episode& episode, const scoring::DetectionScore& detection,
                            const std::filesystem::path& dir, const RunOutputOptions& options = {});

// removes a result.json left in dir by an earlier run, so a run that dies leaves none
void RemoveStaleResult(const std::filesystem::path& dir);

}  // namespace lander::run
