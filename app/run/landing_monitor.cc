#include "app/run/landing_monitor.h"

#include <cmath>

namespace lander::run {

LandingMonitor::LandingMonitor(const SuccessCriteria& criteria, double gear_height)
    : criteria_(criteria), gear_height_(gear_height) {}

Eigen::Vector3d LandingMonitor::FeetCentre(const sim::VehicleTruth& truth) const {
  return truth.p_W + truth.q_W_B * Eigen::Vector3d(0, 0, -gear_height_);
}

void LandingMonitor::Update(const sim::VehicleTruth& truth, const sim::ContactReport& contacts,
                            bool landing_begun, bool motors_off,
                            const std::optional<Eigen::Vector3d>& chosen_site_W, bool diverged) {
  LandingObservation& o = observation_;
  o.end_time = truth.t;
  if (contacts.ever_crash_contact && !o.crash_contact) {
    o.crash_contact = true;
    o.crash_time = contacts.first_crash_time;
    o.crash_part = contacts.first_crash_part;
  }
  o.leg_contact |= contacts.ever_leg_contact;
  o.diverged |= diverged;
  // the site is the one chosen when the feet met the ground; later changes do not move it
  if (!o.touched_down && chosen_site_W) o.chosen_site_W = chosen_site_W;

  if (landing_begun && touchdowns_before_landing_ < 0) {
    // a vehicle already standing on its feet at the signal has not touched down for the landing
    touchdowns_before_landing_ = contacts.touchdown_count;
  }
  if (touchdowns_before_landing_ >= 0) {
    const int after = contacts.touchdown_count - touchdowns_before_landing_;
    if (after > 0 && !o.touched_down) {
      // ContactMonitor counted it in this step, against the velocity of this step's truth
      o.touched_down = true;
      o.touchdown_time = truth.t;
      o.touchdown_p_W = FeetCentre(truth);
      o.impact_speed = std::abs(truth.v_W.z());
    }
    o.touchdowns_after_landing = after;
  }
  if (o.touched_down && motors_off && std::isnan(o.motors_off_time)) o.motors_off_time = truth.t;
  if (!std::isnan(o.motors_off_time) && !o.settled &&
      truth.t >= o.motors_off_time + criteria_.settle_time_s) {
    o.settled = true;
    o.settled_q_W_B = truth.q_W_B;
    o.settled_p_W = FeetCentre(truth);
  }
  done_ = o.settled || o.crash_contact || o.diverged;
}

}  // namespace lander::run
