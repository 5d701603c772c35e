#include "autonomy/control/mpc_options.h"

#include <cmath>
#include <numeric>

#include "core/validation.h"

namespace lander::control {

std::string MpcOptions::Validate() const {
  if (!IsPositive(step)) return FieldError("step", step, "must be > 0");
  if (block_lengths.empty()) return "block_lengths: must name at least one block";
  for (size_t j = 0; j < block_lengths.size(); ++j) {
    if (block_lengths[j] < 1) {
      return FieldError("block_lengths[" + std::to_string(j) + "]", block_lengths[j],
                        "must be >= 1");
    }
  }
  auto positive = [](double x) { return IsPositive(x); };
  auto non_negative = [](double x) { return IsNonNegative(x); };
  for (const std::string& error : {
           CheckEach("time_constant", time_constant, non_negative, "must be >= 0"),
           CheckEach("position_weight", position_weight, positive, "must be > 0"),
           CheckEach("velocity_weight", velocity_weight, non_negative, "must be >= 0"),
           CheckEach("terminal_position_weight", terminal_position_weight, non_negative,
                     "must be >= 0"),
           CheckEach("acceleration_weight", acceleration_weight, positive, "must be > 0"),
           CheckEach("acceleration_rate_weight", acceleration_rate_weight, non_negative,
                     "must be >= 0"),
       }) {
    if (!error.empty()) return error;
  }
  if (!IsPositive(max_tilt) || max_tilt >= M_PI / 2) {
    return FieldError("max_tilt", max_tilt, "must be in (0, pi/2)");
  }
  if (!IsPositive(max_horizontal_acceleration)) {
    return FieldError("max_horizontal_acceleration", max_horizontal_acceleration, "must be > 0");
  }
  if (!IsPositive(max_climb_acceleration)) {
    return FieldError("max_climb_acceleration", max_climb_acceleration, "must be > 0");
  }
  if (!IsPositive(gravity)) return FieldError("gravity", gravity, "must be > 0");
  // the thrust must stay positive, so the commanded downward acceleration is below g
  if (!IsPositive(max_descent_acceleration) || max_descent_acceleration >= gravity) {
    return FieldError("max_descent_acceleration", max_descent_acceleration,
                      "must be in (0, gravity)");
  }
  if (!IsPositive(max_horizontal_speed)) {
    return FieldError("max_horizontal_speed", max_horizontal_speed, "must be > 0");
  }
  if (!IsPositive(max_climb_speed)) {
    return FieldError("max_climb_speed", max_climb_speed, "must be > 0");
  }
  if (!IsPositive(max_sink_speed))
    return FieldError("max_sink_speed", max_sink_speed, "must be > 0");
  if (polygon_sides < 4) return FieldError("polygon_sides", polygon_sides, "must be >= 4");
  if (max_evaluations < 2) return FieldError("max_evaluations", max_evaluations, "must be >= 2");
  if (!IsPositive(tolerance)) return FieldError("tolerance", tolerance, "must be > 0");
  if (!IsPositive(constraint_tolerance)) {
    return FieldError("constraint_tolerance", constraint_tolerance, "must be > 0");
  }
  return "";
}

int MpcOptions::HorizonSteps() const {
  return std::accumulate(block_lengths.begin(), block_lengths.end(), 0);
}

}  // namespace lander::control
