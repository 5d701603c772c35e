#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/montecarlo/plots.h"

namespace lander::montecarlo {

// a failed episode whose folder was kept with its own report.html, for the failure table
struct EpisodePage {
  std::string variant;
  uint64_t seed = 0;
  std::string reason;  // failure_reason of its record
  std::string href;    // the page, relative to the batch directory
};

// report.html: one self-contained page (inline CSS, the plots as base64 data URIs, no scripts,
// nothing fetched) with the summary tables and plots, readable offline. reads the plots from dir.
// the failed episodes' own pages are linked (relative links into dir) below the failure reasons
std::string ReportHtml(const nlohmann::json& summary, const std::vector<PlotFile>& plots,
                       const std::filesystem::path& dir,
                       const std::vector<EpisodePage>& failed_pages = {});

}  // namespace lander::montecarlo
