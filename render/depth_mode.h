#pragma once

#include <optional>
#include <string_view>

namespace lander::render {

// where the depth image of a stereo frame comes from
enum class DepthMode {
  kGroundTruth,       // "gt": the renderer's depth buffer, metric and exact
  kGroundTruthNoise,  // "gt_noise": gt plus axial noise growing with depth^2
  kStereo,            // "stereo": semi-global matching of the rendered pair
};

std::string_view DepthModeName(DepthMode mode);
// the mode of a name as above, or nothing for an unknown name
std::optional<DepthMode> ParseDepthMode(std::string_view name);

}  // namespace lander::render
