#pragma once

#include <string_view>

#include "autonomy/perception/frame.h"

namespace lander::perception {

// a per-frame landing-site detector: the paper's (PaperDetector) and the PX4 safe landing planner
// baseline (Px4Detector) both implement it, so a scenario can swap them on identical inputs.
// Detect() is not const: detectors keep work buffers and, for PX4, history across frames.
class Detector {
 public:
  virtual ~Detector() = default;
  virtual std::string_view Name() const = 0;
  virtual FrameResult Detect(const FrameInput& input) = 0;
  // forget every frame seen so far
  virtual void Reset() {}
};

// the checks every detector makes on its input; "" when usable
std::string ValidateFrameInput(const FrameInput& input);

}  // namespace lander::perception
