#pragma once

#include <filesystem>
#include <opencv2/core/mat.hpp>
#include <string>

#include "app/run/episode.h"

namespace lander::run {

// telemetry.csv: one row per TelemetryRow, ground truth beside the on-board estimate and the
// mission's state; fixed decimals, so the same run gives the same bytes
std::string TelemetryCsv(const std::vector<TelemetryRow>& rows);

// the ground truth's hill-shaded surface with the safe cells tinted green, north up, one pixel a
// cell (the backdrop of the map and of the episode page's map)
cv::Mat SafetyBackdrop(const worlds::GroundTruth& gt);

// the top-down map (north up, the ground truth's cells): the hill-shaded surface with safe cells
// tinted green, the survey area, the flown (true) and estimated trajectories, the detected sites
// (green when gt-safe, red when not), the chosen site and the touchdown point
cv::Mat TopDownMap(const Episode& episode);

// writes what scenario.outputs asks for into dir (which must exist): choosing_frame/ (costmaps,
// decision map, sites overlay, left image and depth of the frame that chose the site),
// map.png, octomap.bt, mesh.glb, telemetry.csv. throws std::runtime_error naming a file it cannot
// write
void WriteArtifacts(const Episode& episode, const std::filesystem::path& dir);

}  // namespace lander::run
