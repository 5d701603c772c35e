#pragma once

#include <string>

namespace lander::render {

enum class RenderStatus {
  kOk,
  kNoSuchCamera,   // the camera id is not one of the model's
  kContextFailed,  // the gl context could not be made current
  kGlError,        // opengl reported an error while drawing or reading back
};
inline const char* ToString(RenderStatus status) {
  switch (status) {
    case RenderStatus::kOk:
      return "ok";
    case RenderStatus::kNoSuchCamera:
      return "no such camera";
    case RenderStatus::kContextFailed:
      return "context failed";
    case RenderStatus::kGlError:
      return "gl error";
  }
  return "unknown";
}

// what a per-frame call reports instead of throwing
struct RenderResult {
  RenderStatus status = RenderStatus::kOk;
  std::string message;  // why, when status is not kOk

  bool ok() const { return status == RenderStatus::kOk; }
};

}  // namespace lander::render
