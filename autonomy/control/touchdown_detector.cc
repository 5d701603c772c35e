#include "autonomy/control/touchdown_detector.h"

#include <cmath>

#include "core/validation.h"

namespace lander::control {

std::string TouchdownOptions::Validate() const {
  if (!IsPositive(min_deceleration)) {
    return FieldError("min_deceleration", min_deceleration, "must be > 0");
  }
  if (!IsPositive(max_vertical_speed)) {
    return FieldError("max_vertical_speed", max_vertical_speed, "must be > 0");
  }
  if (!IsNonNegative(confirm_time)) return FieldError("confirm_time", confirm_time, "must be >= 0");
  if (!IsNonNegative(contact_window)) {
    return FieldError("contact_window", contact_window, "must be >= 0");
  }
  if (!IsPositive(max_height_error)) {
    return FieldError("max_height_error", max_height_error, "must be > 0");
  }
  return "";
}

void TouchdownDetector::Reset() {
  contact_time_ = at_rest_since_ = touchdown_time_ = kNaN;
  touched_down_ = false;
}

bool TouchdownDetector::Update(double t, double unexplained_z, double v_z, double height) {
  if (touched_down_) return true;
  if (unexplained_z >= options_.min_deceleration && std::abs(height) <= options_.max_height_error) {
    contact_time_ = t;
  }
  if (std::abs(v_z) > options_.max_vertical_speed) {
    at_rest_since_ = kNaN;
    return false;
  }
  if (std::isnan(at_rest_since_)) at_rest_since_ = t;
  // NaN (no contact yet) fails the comparison
  const bool contact = contact_time_ >= at_rest_since_ - options_.contact_window;
  if (contact && t - at_rest_since_ >= options_.confirm_time) {
    touched_down_ = true;
    touchdown_time_ = t;
  }
  return touched_down_;
}

}  // namespace lander::control
