#include "autonomy/perception/frame.h"

namespace lander::perception {

const char* ToString(FrameStatus status) {
  switch (status) {
    case FrameStatus::kOk:
      return "ok";
    case FrameStatus::kNoValidDepth:
      return "no_valid_depth";
    case FrameStatus::kImageTooSmall:
      return "image_too_small";
    case FrameStatus::kInvalidInput:
      return "invalid_input";
  }
  return "unknown";
}

const Layer* FrameResult::FindLayer(const std::string& name) const {
  for (const Layer& layer : layers)
    if (layer.name == name) return &layer;
  return nullptr;
}

}  // namespace lander::perception
