#include <cmath>
#include <string>

#include "autonomy/perception/detector.h"
#include "core/validation.h"

namespace lander::perception {

std::string ValidateFrameInput(const FrameInput& input) {
  if (input.depth.empty()) return "depth: empty image";
  if (input.depth.type() != CV_32FC1) return "depth: must be CV_32FC1 (metres)";
  const msgs::CameraIntrinsics& k = input.intrinsics;
  if (!IsPositive(k.fx)) return FieldError("intrinsics.fx", k.fx, "must be > 0");
  if (!IsPositive(k.fy)) return FieldError("intrinsics.fy", k.fy, "must be > 0");
  if (!std::isfinite(k.cx)) return FieldError("intrinsics.cx", k.cx, "must be finite");
  if (!std::isfinite(k.cy)) return FieldError("intrinsics.cy", k.cy, "must be finite");
  if ((k.width != 0 && k.width != input.depth.cols) ||
      (k.height != 0 && k.height != input.depth.rows))
    return "intrinsics: " + std::to_string(k.width) + "x" + std::to_string(k.height) +
           " does not match the depth image " + std::to_string(input.depth.cols) + "x" +
           std::to_string(input.depth.rows);
  if (!input.T_W_C.matrix().allFinite()) return "T_W_C: must be finite";
  if (!input.vehicle_p_W.allFinite()) return "vehicle_p_W: must be finite";
  if (!IsPositive(input.footprint_radius))
    return FieldError("footprint_radius", input.footprint_radius, "must be > 0");
  return "";
}

}  // namespace lander::perception
