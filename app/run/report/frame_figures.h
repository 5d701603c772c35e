#pragma once

#include <string>
#include <vector>

#include "autonomy/onboard/onboard.h"
#include "render/stereo_rig.h"

namespace lander::run {

// one picture of a detector frame, as PNG bytes for a data URI
struct FrameImage {
  std::string name;     // the layer's name, "left", "depth" or "sites"
  std::string caption;  // what it shows
  std::string png;
};

// the paper's figure 5 for a kept detector frame: the left image and the depth, each costmap and
// the final decision map coloured like the paper's (red high, blue low, black undefined), and the
// sites over the depth. the same frame gives the same bytes
std::vector<FrameImage> FrameImages(const onboard::ChoosingFrame& frame,
                                    const onboard::Onboard& onboard,
                                    const render::StereoRigOptions& depth);

}  // namespace lander::run
