#pragma once

#include <limits>
#include <string>

namespace lander::control {

struct TouchdownOptions {
  // m/s^2, upward acceleration beyond what the commands explain that counts as ground contact
  double min_deceleration = 3.0;
  double max_vertical_speed = 0.1;  // m/s, "at rest" after the contact
  double confirm_time = 0.2;        // s, at rest this long after a contact is a touchdown
  // s, a contact counts for a rest period that begins at most this long after it
  double contact_window = 0.3;
  // m, the feet must be within this of the expected ground (no touchdown declared mid-air)
  double max_height_error = 0.5;

  std::string Validate() const;
};

// touchdown from the estimate alone: a contact-like deceleration the commands do not explain,
// then a vertical speed that stays low. a bounce (moving again) needs a new contact.
class TouchdownDetector {
 public:
  explicit TouchdownDetector(const TouchdownOptions& options) : options_(options) {}

  void Reset();

  // one cycle at time t (s): unexplained vertical acceleration (m/s^2, DisturbanceObserver),
  // vertical velocity (m/s) and feet height above the expected ground (m). true once touched down
  bool Update(double t, double unexplained_z, double v_z, double height);

  bool touched_down() const { return touched_down_; }
  double touchdown_time() const { return touchdown_time_; }  // s, NaN until touched down
  double contact_time() const { return contact_time_; }      // s, of the last contact, or NaN

 private:
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  TouchdownOptions options_;
  double contact_time_ = kNaN;
  double at_rest_since_ = kNaN;
  bool touched_down_ = false;
  double touchdown_time_ = kNaN;
};

}  // namespace lander::control
