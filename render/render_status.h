#pragma once

#include <string>

namespace lander::render {

enum class RenderStatus {
  kOk,
  kNoSuchCamera,   // the camera id is not one of the model's
  kContextFailed,  // the gl context could not be made current
  kGlError,        // opengl reported an error while drawing or reading back
};

// what a per-frame call reports instead of throwing
struct RenderResult {
  RenderStatus status = RenderStatus::kOk;
  std::string message;  // why, when status is not kOk

  bool ok() const { return status == RenderStatus::kOk; }
};

}  // namespace lander::render
