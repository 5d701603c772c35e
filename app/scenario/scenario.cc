#include "app/scenario/scenario.h"

#include <algorithm>
#include <cmath>

#include "core/validation.h"

namespace lander::scenario {

std::string Diagnostic::ToString() const {
  return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + message;
}

const char* ToString(TriggerKind kind) {
  switch (kind) {
    case TriggerKind::kNone:
      return "none";
    case TriggerKind::kPlanned:
      return "planned";
    case TriggerKind::kLowBattery:
      return "low_battery";
    case TriggerKind::kCommsLoss:
      return "comms_loss";
  }
  return "?";
}

const char* ToString(TargetStructureKind kind) {
  switch (kind) {
    case TargetStructureKind::kNone:
      return "none";
    case TargetStructureKind::kBuilding:
      return "building";
    case TargetStructureKind::kPile:
      return "pile";
    case TargetStructureKind::kAnyStructure:
      return "any_structure";
  }
  return "?";
}

std::string SuccessCriteria::Validate() const {
  if (!IsPositive(max_slope_deg) || max_slope_deg >= 90.0) {
    return FieldError("max_slope_deg", max_slope_deg, "must be in (0, 90) deg");
  }
  if (!IsPositive(max_roughness_m)) {
    return FieldError("max_roughness_m", max_roughness_m, "must be > 0");
  }
  if (!IsPositive(max_protrusion_m)) {
    return FieldError("max_protrusion_m", max_protrusion_m, "must be > 0");
  }
  if (!IsPositive(max_tilt_deg) || max_tilt_deg >= 90.0) {
    return FieldError("max_tilt_deg", max_tilt_deg, "must be in (0, 90) deg");
  }
  if (!IsPositive(max_impact_speed_mps)) {
    return FieldError("max_impact_speed_mps", max_impact_speed_mps, "must be > 0");
  }
  if (!IsNonNegative(max_bounce_height_m)) {
    return FieldError("max_bounce_height_m", max_bounce_height_m, "must be >= 0");
  }
  if (!IsPositive(max_touchdown_error_m)) {
    return FieldError("max_touchdown_error_m", max_touchdown_error_m, "must be > 0");
  }
  if (!IsPositive(time_limit_s)) return FieldError("time_limit_s", time_limit_s, "must be > 0");
  if (!IsNonNegative(settle_time_s)) {
    return FieldError("settle_time_s", settle_time_s, "must be >= 0");
  }
  if (!IsNonNegative(min_height_above_ground_m) || min_height_above_ground_m > 100.0) {
    return FieldError("min_height_above_ground_m", min_height_above_ground_m,
                      "must be in [0, 100] m");
  }
  return "";
}

std::string Outputs::Validate() const {
  if (!IsPositive(telemetry_rate)) {
    return FieldError("telemetry_rate", telemetry_rate, "must be > 0");
  }
  return "";
}

namespace {

std::string CheckRange(const char* field, const UniformRange& r, double lo, double hi) {
  if (!r.enabled) return "";
  const std::string f(field);
  if (!std::isfinite(r.min) || r.min < lo) {
    return FieldError(f + ".min", r.min, "must be >= " + std::to_string(lo));
  }
  if (!std::isfinite(r.max) || r.max < r.min)
    return FieldError(f + ".max", r.max, "must be >= min");
  if (r.max > hi) return FieldError(f + ".max", r.max, "must be <= " + std::to_string(hi));
  return "";
}

}  // namespace

std::string Randomize::Validate() const {
  if (!IsNonNegative(start_position)) {
    return FieldError("start_position", start_position, "must be >= 0");
  }
  if (!IsNonNegative(start_yaw_deg) || start_yaw_deg > 180.0) {
    return FieldError("start_yaw_deg", start_yaw_deg, "must be in [0, 180] deg");
  }
  if (std::string e = CheckRange("wind_speed", wind_speed, 0.0, 1e3); !e.empty()) return e;
  if (std::string e = CheckRange("wind_direction_deg", wind_direction_deg, -1e4, 1e4); !e.empty()) {
    return e;
  }
  if (std::string e = CheckRange("initial_charge", initial_charge, 0.0, 1.0); !e.empty()) return e;
  if (!IsNonNegative(fault_time)) return FieldError("fault_time", fault_time, "must be >= 0");
  if (!IsNonNegative(trigger_time)) {
    return FieldError("trigger_time", trigger_time, "must be >= 0");
  }
  if (!IsNonNegative(mag_heading_error_deg) || mag_heading_error_deg > 180.0) {
    return FieldError("mag_heading_error_deg", mag_heading_error_deg, "must be in [0, 180] deg");
  }
  return "";
}

bool DebugFault::AppliesTo(uint64_t seed) const {
  if (kind == Kind::kNone) return false;
  return seeds.empty() || std::find(seeds.begin(), seeds.end(), seed) != seeds.end();
}

}  // namespace lander::scenario
