#include "autonomy/perception/presets.h"

#include "autonomy/perception/paper_detector.h"
#include "autonomy/perception/px4_detector.h"
#include "core/validation.h"

namespace lander::perception {

const char* ToString(DetectorKind kind) { return kind == DetectorKind::kPx4 ? "px4" : "paper"; }

std::optional<DetectorKind> ParseDetectorKind(std::string_view name) {
  if (name == "paper") return DetectorKind::kPaper;
  if (name == "px4") return DetectorKind::kPx4;
  return std::nullopt;
}

std::string PerceptionOptions::Validate() const {
  if (std::string e = Nested("paper", paper.Validate()); !e.empty()) return e;
  if (std::string e = Nested("px4", px4.Validate()); !e.empty()) return e;
  return Nested("sites", sites.Validate());
}

std::optional<PerceptionOptions> Preset(std::string_view name) {
  PerceptionOptions options;  // the defaults are the simulation preset
  if (name == "sim") return options;
  if (name == "real") {
    options.paper.weight_depth_accuracy = 0.15;
    options.paper.weight_flatness = 0.35;
    options.paper.weight_steepness = 0.40;
    options.paper.weight_energy = 0.10;
    options.paper.threshold = 0.70;
    options.sites.cluster_distance = 0.50;
    options.sites.cluster_dz = 0.05;
    return options;
  }
  return std::nullopt;
}

std::unique_ptr<Detector> MakeDetector(const PerceptionOptions& options) {
  if (options.detector == DetectorKind::kPx4) return std::make_unique<Px4Detector>(options.px4);
  return std::make_unique<PaperDetector>(options.paper);
}

}  // namespace lander::perception
