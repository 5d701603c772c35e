#include "autonomy/mission/mission_options.h"

#include "core/validation.h"

namespace lander::mission {

std::string MissionOptions::Validate() const {
  if (!IsPositive(takeoff_altitude)) {
    return FieldError("takeoff_altitude", takeoff_altitude, "must be > 0");
  }
  if (!IsPositive(climb_speed)) return FieldError("climb_speed", climb_speed, "must be > 0");
  if (!IsPositive(arrival_tolerance)) {
    return FieldError("arrival_tolerance", arrival_tolerance, "must be > 0");
  }
  if (!IsPositive(alignment_timeout)) {
    return FieldError("alignment_timeout", alignment_timeout, "must be > 0");
  }
  static constexpr const char* kMin[2] = {"survey_min_W[0]", "survey_min_W[1]"};
  static constexpr const char* kMax[2] = {"survey_max_W[0]", "survey_max_W[1]"};
  for (int i = 0; i < 2; ++i) {
    if (!std::isfinite(survey_min_W[i]))
      return FieldError(kMin[i], survey_min_W[i], "must be finite");
    if (!std::isfinite(survey_max_W[i]) || survey_max_W[i] < survey_min_W[i]) {
      return FieldError(kMax[i], survey_max_W[i], "must be finite and >= survey_min_W");
    }
  }
  if (!IsPositive(survey_altitude)) {
    return FieldError("survey_altitude", survey_altitude, "must be > 0");
  }
  if (!IsPositive(survey_speed)) return FieldError("survey_speed", survey_speed, "must be > 0");
  if (!IsPositive(lane_spacing)) return FieldError("lane_spacing", lane_spacing, "must be > 0");
  if (!IsPositive(transit_speed)) {
    return FieldError("transit_speed", transit_speed, "must be > 0");
  }
  if (!IsPositive(max_acceleration)) {
    return FieldError("max_acceleration", max_acceleration, "must be > 0");
  }
  if (!IsPositive(descent_speed)) {
    return FieldError("descent_speed", descent_speed, "must be > 0");
  }
  if (!IsNonNegative(touchdown_height)) {
    return FieldError("touchdown_height", touchdown_height, "must be >= 0");
  }
  if (!IsInUnitInterval(low_battery_threshold)) {
    return FieldError("low_battery_threshold", low_battery_threshold, "must be in [0, 1]");
  }
  if (!IsPositive(comms_loss_timeout)) {
    return FieldError("comms_loss_timeout", comms_loss_timeout, "must be > 0");
  }
  if (std::string e = CheckEach(
          "remote_station_W", remote_station_W, [](double x) { return std::isfinite(x); },
          "must be finite");
      !e.empty()) {
    return e;
  }
  if (max_site_attempts < 1) {
    return FieldError("max_site_attempts", max_site_attempts, "must be >= 1");
  }
  if (!IsNonNegative(failed_site_radius)) {
    return FieldError("failed_site_radius", failed_site_radius, "must be >= 0");
  }
  if (!IsNonNegative(blocked_descent_radius)) {
    return FieldError("blocked_descent_radius", blocked_descent_radius, "must be >= 0");
  }
  if (!IsNonNegative(site_look_height)) {
    return FieldError("site_look_height", site_look_height, "must be >= 0 m");
  }
  if (!IsNonNegative(site_look_dwell)) {
    return FieldError("site_look_dwell", site_look_dwell, "must be >= 0 s");
  }
  if (std::string e = Nested("energy", energy.Validate()); !e.empty()) return e;
  if (!IsNonNegative(structure_survey_margin)) {
    return FieldError("structure_survey_margin", structure_survey_margin, "must be >= 0 m");
  }
  if (!IsPositive(structure_height_band)) {
    return FieldError("structure_height_band", structure_height_band, "must be > 0 m");
  }
  if (!(max_site_slope_deg > 0.0 && max_site_slope_deg <= 90.0)) {
    return FieldError("max_site_slope_deg", max_site_slope_deg, "must be in (0, 90] deg");
  }
  if (!IsNonNegative(edge_clearance)) {
    return FieldError("edge_clearance", edge_clearance, "must be >= 0 m");
  }
  if (!IsPositive(edge_drop)) return FieldError("edge_drop", edge_drop, "must be > 0 m");
  if (!IsPositive(edge_min_area)) {
    return FieldError("edge_min_area", edge_min_area, "must be > 0 m^2");
  }
  if (!IsPositive(structure_ground_ring)) {
    return FieldError("structure_ground_ring", structure_ground_ring, "must be > 0 m");
  }
  if (!IsNonNegative(unhealthy_hover_time)) {
    return FieldError("unhealthy_hover_time", unhealthy_hover_time, "must be >= 0");
  }
  if (!(unhealthy_max_distance > 0.0)) {  // infinity allowed: every site is reachable
    return FieldError("unhealthy_max_distance", unhealthy_max_distance, "must be > 0");
  }
  return "";
}

}  // namespace lander::mission
