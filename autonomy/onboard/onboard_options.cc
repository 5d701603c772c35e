#include "autonomy/onboard/onboard_options.h"

#include "core/validation.h"

namespace lander::onboard {

std::string FrameRates::Validate() const {
  if (!IsNonNegative(detection_rate)) {
    return FieldError("detection_rate", detection_rate, "must be >= 0 (0: every frame)");
  }
  if (!IsNonNegative(mapping_rate)) {
    return FieldError("mapping_rate", mapping_rate, "must be >= 0 (0: every frame)");
  }
  if (!IsNonNegative(mesh_rate)) {
    return FieldError("mesh_rate", mesh_rate, "must be >= 0 (0: every frame)");
  }
  if (!IsNonNegative(min_detection_height)) {
    return FieldError("min_detection_height", min_detection_height, "must be >= 0");
  }
  return "";
}

std::string ArtifactOptions::Validate() const {
  if (frames_kept < 1) return FieldError("frames_kept", frames_kept, "must be >= 1");
  return "";
}

std::string LatencyOptions::Validate() const {
  const std::pair<const char*, double> latencies[] = {
      {"detector", detector}, {"vo", vo}, {"mapping", mapping}, {"planner", planner}, {"mpc", mpc}};
  for (const auto& [field, value] : latencies) {
    if (!IsNonNegative(value)) return FieldError(field, value, "must be >= 0 (s)");
  }
  return "";
}

std::string OnboardOptions::Validate() const {
  if (std::string e = Nested("estimation", estimation.Validate()); !e.empty()) return e;
  if (std::string e = Nested("perception", perception.Validate()); !e.empty()) return e;
  if (std::string e = Nested("octomap", octomap.Validate()); !e.empty()) return e;
  if (std::string e = Nested("surface", surface.Validate()); !e.empty()) return e;
  if (std::string e = Nested("rates", rates.Validate()); !e.empty()) return e;
  if (std::string e = Nested("mesh", mesh.Validate()); !e.empty()) return e;
  if (std::string e = Nested("planning", planning.Validate()); !e.empty()) return e;
  if (std::string e = Nested("control", control.Validate()); !e.empty()) return e;
  if (std::string e = Nested("mission", mission.Validate()); !e.empty()) return e;
  if (std::string e = Nested("artifacts", artifacts.Validate()); !e.empty()) return e;
  if (std::string e = Nested("latency", latency.Validate()); !e.empty()) return e;
  // a VO result is fused at its own time by replaying the history the estimator keeps
  if (latency.vo > estimation.replay_window) {
    return FieldError("latency.vo", latency.vo,
                      "must be <= estimation.replay_window (" +
                          std::to_string(estimation.replay_window) +
                          " s): its results would come "
                          "too late to fuse");
  }
  if (!IsPositive(footprint_radius)) {
    return FieldError("footprint_radius", footprint_radius, "must be > 0");
  }
  return "";
}

}  // namespace lander::onboard
