#pragma once

#include <Eigen/Geometry>
#include <optional>

#include "app/run/landing_score.h"
#include "sim/contact_monitor.h"
#include "sim/simulator.h"

namespace lander::run {

// watches ground truth every physics step and gathers what ScoreLanding needs: contacts, the
// landing touchdown (the first after the landing began), the motors stopping, and the state
// settle_time later
class LandingMonitor {
 public:
  // gear_height: m, body origin above the bottom of the feet (sim::VehicleOptions)
  LandingMonitor(const SuccessCriteria& criteria, double gear_height);

  // call after each Simulator::Step() with its truth and contacts (both at the same time);
  // landing_begun: the mission has had its landing signal; motors_off: the setpoint the flight
  // controller holds stops the rotors; chosen_site_W: the mission's current site, if any
  void Update(const sim::VehicleTruth& truth, const sim::ContactReport& contacts,
              bool landing_begun, bool motors_off,
              const std::optional<Eigen::Vector3d>& chosen_site_W, bool diverged);

  // nothing more to watch: settled after the landing, crashed or diverged
  bool done() const { return done_; }
  const LandingObservation& observation() const { return observation_; }

 private:
  Eigen::Vector3d FeetCentre(const sim::VehicleTruth& truth) const;

  SuccessCriteria criteria_;
  double gear_height_;
  LandingObservation observation_;
  int touchdowns_before_landing_ = -1;  // contacts.touchdown_count when the landing began
  bool done_ = false;
};

}  // namespace lander::run
