#pragma once

#include <Eigen/Geometry>
#include <array>

#include "app/run/landing_score.h"
#include "sim/contact_monitor.h"
#include "sim/simulator.h"
#include "sim/vehicle_options.h"
#include "worlds/ground_truth.h"

namespace lander::run {

// what the vehicle is landing on now, from its telemetry: nothing, a site it chose, or the launch
// point it returns to
struct LandingTarget {
  TargetKind kind = TargetKind::kNone;
  Eigen::Vector3d p_W = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
};

// the physics' health after a step: Simulator::status() and contacts_dropped()
struct PhysicsHealth {
  bool diverged = false;
  bool contacts_dropped = false;
};

// watches ground truth every physics step and gathers what ScoreLanding needs: contacts, the
// landing touchdown (the first after the landing began), every foot contact's speed and every
// lift-off after it, the motors stopping, and the state settle_time later
class LandingMonitor {
 public:
  // vehicle: the airframe (where its feet are); terrain: the ground a lift-off is measured from.
  // both must outlive the monitor
  LandingMonitor(const SuccessCriteria& criteria, const sim::VehicleOptions& vehicle,
                 const worlds::GroundTruth& terrain);

  // call after each Simulator::Step() with its truth and contacts (both at the same time);
  // landing_begun: the mission has had its landing signal; motors_off: the setpoint the flight
  // controller holds stops the rotors; target: where the mission lands now
  void Update(const sim::VehicleTruth& truth, const sim::ContactReport& contacts,
              bool landing_begun, bool motors_off, const LandingTarget& target,
              const PhysicsHealth& health);

  // nothing more to watch: settled after the landing, crashed or void
  bool done() const { return done_; }
  const LandingObservation& observation() const { return observation_; }

 private:
  Eigen::Vector3d FeetCentre(const sim::VehicleTruth& truth) const;
  // m, height of the lowest foot's bottom above the ground truth beneath it (NaN off the map)
  double LowestFootClearance(const sim::VehicleTruth& truth) const;

  SuccessCriteria criteria_;
  const sim::VehicleOptions& vehicle_;
  const worlds::GroundTruth& terrain_;
  LandingObservation observation_;
  int touchdowns_before_landing_ = -1;  // contacts.touchdown_count when the landing began
  std::array<bool, sim::kRotorCount> feet_in_contact_{};  // at the previous step
  bool done_ = false;
};

}  // namespace lander::run
