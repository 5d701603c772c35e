#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "worlds/generator.h"
#include "worlds/ground_truth.h"

namespace lander::worlds {

// a top-down picture of the surface: colour by height, hill-shaded from the north-west, unsafe
// cells darkened, each structure's footprint outlined with its id; CV_8UC3 (bgr), north up
cv::Mat PreviewImage(const GroundTruth& gt);

// the document of gt_structures.json: id, kind, name, footprint polygon, top and street heights,
// enclosing circle of every structure
nlohmann::ordered_json StructuresJson(const std::vector<Structure>& structures);

// writes into dir: gt_height.tiff (float metres, NaN = no surface), gt_slope.tiff (float deg),
// gt_height.json (frame: origin, cell size, axes; the safety options), gt_safety.png (255 safe,
// 0 not), gt_structures.json (StructuresJson) and preview.png. throws std::runtime_error naming
// the file that failed
void SaveGroundTruth(const GroundTruth& gt, const std::filesystem::path& dir);

// everything `lander world` writes for a world: world.xml with its assets, the ground truth
// computed from it, and the preview
GroundTruth WriteWorldDirectory(const World& world, const GroundTruthOptions& options,
                                const std::filesystem::path& dir);

}  // namespace lander::worlds
