#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/montecarlo/plots.h"

namespace lander::montecarlo {

// RFC 4648 base64 of bytes (for data: URIs)
std::string Base64(const std::string& bytes);

// report.html: one self-contained page (inline CSS, the plots as base64 data URIs, no scripts,
// nothing fetched) with the summary tables and plots, readable offline. reads the plots from dir
std::string ReportHtml(const nlohmann::json& summary, const std::vector<PlotFile>& plots,
                       const std::filesystem::path& dir);

}  // namespace lander::montecarlo
