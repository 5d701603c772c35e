#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "autonomy/perception/detector.h"
#include "autonomy/perception/paper_detector_options.h"
#include "autonomy/perception/px4_detector_options.h"
#include "autonomy/perception/site_map_options.h"

namespace lander::perception {

enum class DetectorKind { kPaper, kPx4 };
const char* ToString(DetectorKind kind);
std::optional<DetectorKind> ParseDetectorKind(std::string_view name);  // "paper" | "px4"

// everything the perception module is configured with; a preset fills it and any field can then
// be overridden before use
struct PerceptionOptions {
  DetectorKind detector = DetectorKind::kPaper;
  PaperDetectorOptions paper;
  Px4DetectorOptions px4;
  SiteMapOptions sites;

  // "" when valid; errors carry the path: "paper.threshold = -1: ..."
  std::string Validate() const;
};

// the paper's parameter table (DESIGN.md): "sim" (c = 0.05, 0.40, 0.40, 0.15, threshold 0.72,
// clustering 0.50 m / 0.01 m) and "real" (c = 0.15, 0.35, 0.40, 0.10, threshold 0.70,
// clustering 0.50 m / 0.05 m); theta_th 15 deg and depth 0.05..20 m in both. nullopt for others.
std::optional<PerceptionOptions> Preset(std::string_view name);

// the chosen detector; throws std::invalid_argument on invalid options
std::unique_ptr<Detector> MakeDetector(const PerceptionOptions& options);

}  // namespace lander::perception
