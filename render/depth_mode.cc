#include "render/depth_mode.h"

namespace lander::render {

std::string_view DepthModeName(DepthMode mode) {
  switch (mode) {
    case DepthMode::kGroundTruth:
      return "gt";
    case DepthMode::kGroundTruthNoise:
      return "gt_noise";
    case DepthMode::kStereo:
      return "stereo";
  }
  return "gt";
}

std::optional<DepthMode> ParseDepthMode(std::string_view name) {
  for (DepthMode mode :
       {DepthMode::kGroundTruth, DepthMode::kGroundTruthNoise, DepthMode::kStereo}) {
    if (name == DepthModeName(mode)) return mode;
  }
  return std::nullopt;
}

}  // namespace lander::render
