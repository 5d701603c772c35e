#include "app/run/landing_monitor.h"

#include <algorithm>
#include <cmath>

namespace lander::run {

LandingMonitor::LandingMonitor(const SuccessCriteria& criteria, const sim::VehicleOptions& vehicle,
                               const worlds::GroundTruth& terrain)
    : criteria_(criteria), vehicle_(vehicle), terrain_(terrain) {}

Eigen::Vector3d LandingMonitor::FeetCentre(const sim::VehicleTruth& truth) const {
  return truth.p_W + truth.q_W_B * Eigen::Vector3d(0, 0, -vehicle_.gear_height);
}

double LandingMonitor::LowestFootClearance(const sim::VehicleTruth& truth) const {
  const double s = vehicle_.gear_half_span;
  double lowest = std::numeric_limits<double>::quiet_NaN();
  for (const Eigen::Vector2d& corner : {Eigen::Vector2d(s, s), Eigen::Vector2d(s, -s),
                                        Eigen::Vector2d(-s, s), Eigen::Vector2d(-s, -s)}) {
    const Eigen::Vector3d foot_W =
        truth.p_W + truth.q_W_B * Eigen::Vector3d(corner.x(), corner.y(), -vehicle_.gear_height);
    const double clearance = foot_W.z() - terrain_.HeightAt(foot_W.x(), foot_W.y());
    if (std::isfinite(clearance) && !(clearance >= lowest)) lowest = clearance;
  }
  return lowest;
}

void LandingMonitor::Update(const sim::VehicleTruth& truth, const sim::ContactReport& contacts,
                            bool landing_begun, bool motors_off, const LandingTarget& target,
                            const PhysicsHealth& health) {
  LandingObservation& o = observation_;
  o.end_time = truth.t;
  if (contacts.ever_crash_contact && !o.crash_contact) {
    o.crash_contact = true;
    o.crash_time = contacts.first_crash_time;
    o.crash_part = contacts.first_crash_part;
  }
  o.leg_contact |= contacts.ever_leg_contact;
  o.diverged |= health.diverged;
  o.contacts_dropped |= health.contacts_dropped;
  // the target is the one flown to when the feet met the ground; later changes do not move it.
  // a return to launch replaces an abandoned site
  if (!o.touched_down && target.kind != TargetKind::kNone) {
    o.target = target.kind;
    o.target_W = target.p_W;
  }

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
    // every foot that meets the ground counts: a second, harder impact fails like the first
    for (int i = 0; i < sim::kRotorCount; ++i) {
      if (o.touched_down && contacts.foot_in_contact[i] && !feet_in_contact_[i]) {
        o.impact_speed = std::max(o.impact_speed, std::abs(truth.v_W.z()));
      }
    }
    if (o.touched_down && contacts.FeetInContact() == 0 && !contacts.leg_contact &&
        !contacts.crash_contact) {
      const double clearance = LowestFootClearance(truth);
      if (std::isfinite(clearance)) o.max_bounce = std::max(o.max_bounce, clearance);
    }
  }
  feet_in_contact_ = contacts.foot_in_contact;

  if (o.touched_down && motors_off && std::isnan(o.motors_off_time)) o.motors_off_time = truth.t;
  if (!std::isnan(o.motors_off_time) && !o.settled &&
      truth.t >= o.motors_off_time + criteria_.settle_time_s) {
    o.settled = true;
    o.settled_q_W_B = truth.q_W_B;
    o.settled_p_W = FeetCentre(truth);
  }
  done_ = o.settled || o.crash_contact || o.diverged || o.contacts_dropped;
}

}  // namespace lander::run
