#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "app/montecarlo/batch_plan.h"
#include "worlds/map_frame.h"

namespace lander::montecarlo {

// an SVG written into the batch directory (drawn by gnuplot), for the report
struct PlotFile {
  std::string file;     // name inside the directory, e.g. "slope_hist.svg"
  std::string title;    // heading in the report
  std::string caption;  // one sentence under it
};

// the ground-truth safety map of one world, under the touchdown points of the episodes that flew
// in that world
struct SafetyBackdrop {
  cv::Mat safe;                             // CV_8U, 255 safe, 0 not (worlds::SafetyMaps::safe)
  cv::Mat height;                           // CV_32F m, for shading; may be empty
  worlds::MapFrame frame;                   // where the maps lie in W
  std::string caption;                      // which world it is
  std::optional<std::set<uint64_t>> seeds;  // the seeds that flew in it; nullopt: every seed
};

// touchdown position (x, y in W, m) of a record: landing.touchdown_W (or touchdown_p_W) [x, y, z],
// or landing.touchdown_x_m / touchdown_y_m; nullopt when the episode did not touch down
std::optional<Eigen::Vector2d> TouchdownXY(const nlohmann::json& record);

// the plots of a batch: histogram of slope at touchdown, CDF of touchdown error, success rate per
// sweep value or compared variant with Wilson intervals, and touchdown points over the safety map
// (when a backdrop is given), drawn by gnuplot in the style of the episode page (app/page).
// same records => same bytes. throws std::runtime_error on a failed write, page::GnuplotError
// when gnuplot is missing or fails
std::vector<PlotFile> WritePlots(const Manifest& manifest,
                                 const std::vector<nlohmann::json>& records,
                                 const nlohmann::json& summary,
                                 const std::optional<SafetyBackdrop>& backdrop,
                                 const std::filesystem::path& out);

}  // namespace lander::montecarlo
