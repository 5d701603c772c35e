#pragma once

#include <Eigen/Geometry>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "app/scenario/scenario.h"
#include "worlds/ground_truth.h"

namespace lander::run {

using scenario::SuccessCriteria;

// why a run is not a success; the first that applies, in this order. the first two void the run:
// it is an error, never a success or a failure of the landing system
enum class FailureReason {
  kNone,
  kDiverged,         // the physics met a non-finite state
  kContactsDropped,  // the contact buffer overflowed: the vehicle may have sunk into the ground
  kCrash,            // body, an arm or a rotor touched the world during the flight
  kNotOnFeet,        // a gear strut touched the world: the vehicle did not land on its feet
  kNoSite,           // no landing target was ever chosen
  kTimeout,          // the motors were not off after a landing touchdown within the time limit
  kHardImpact,       // a foot met the ground faster than the limit
  kBounce,           // the feet lifted off higher than the limit after the first touchdown
  kTilt,             // tilted beyond the limit after it settled
  kSlope,            // the ground truth plane under the footprint is steeper than the limit
  kProtrusion,       // something stands higher above that plane than the limit
  kRough,            // the ground truth strays from that plane (a gap, a drop) more than the limit
  kOffTarget,        // touched down farther from the landing target than the limit
  // success.on_target: at rest outside the designated structure's footprint, or not high enough
  // above the street round it. last: the landing itself was sound, the site was not on target
  kOffStructure,
};
const char* ToString(FailureReason reason);
// every reason, in the order of the enum (kNone first): what a gate on failures.<reason> may name
const std::vector<FailureReason>& AllFailureReasons();
// the run is void: an error of the simulation, not an outcome of the landing
bool IsError(FailureReason reason);

// where the vehicle was landing: a site it chose, or the launch point after a return to launch
enum class TargetKind { kNone, kSite, kLaunch };

// what the run saw of the flight and the landing, all from ground truth (sim::ContactReport,
// sim::VehicleTruth, worlds::GroundTruth) and the vehicle's telemetry (which target it flew to)
struct LandingObservation {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  bool crash_contact = false;     // body, an arm or a rotor touched the world
  double crash_time = kNaN;       // s, of the first such contact
  std::string crash_part;         // the vehicle geom of that contact
  bool leg_contact = false;       // a gear strut touched the world
  bool diverged = false;          // the simulator reset a non-finite state
  bool contacts_dropped = false;  // the simulator's contact buffer overflowed at some step

  // the landing target when the feet met the ground (or last, when they never did), in W (m):
  // a site's estimated position, or the true launch point after a return to launch
  TargetKind target = TargetKind::kNone;
  Eigen::Vector3d target_W = Eigen::Vector3d::Constant(kNaN);

  // the landing touchdown: the first foot contact after the landing began (a hop at takeoff
  // is a touchdown too, so earlier ones do not count)
  bool touched_down = false;
  double touchdown_time = kNaN;                                     // s
  Eigen::Vector3d touchdown_p_W = Eigen::Vector3d::Constant(kNaN);  // m, centre of the feet
  // m/s, the largest vertical speed |v_z| at which any foot met the ground after the landing began
  double impact_speed = kNaN;
  int touchdowns_after_landing = 0;  // more than one: it bounced or took off again
  // m, the highest the lowest foot rose above ground truth while no foot touched, after the first
  // touchdown; 0 when it never lifted off
  double max_bounce = 0.0;

  // s, first motors-off setpoint after the landing touchdown (the time limit applies to it)
  double motors_off_time = kNaN;
  // the state settle_time after the motors stopped; unset when the run ended before
  bool settled = false;
  Eigen::Quaterniond settled_q_W_B = Eigen::Quaterniond::Identity();
  Eigen::Vector3d settled_p_W = Eigen::Vector3d::Constant(kNaN);  // m, centre of the feet

  double end_time = 0.0;  // s, sim time when the run stopped
};

struct LandingScore {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  bool success = false;
  bool error = false;  // the run is void (IsError(reason))
  FailureReason reason = FailureReason::kTimeout;
  std::string detail;  // one line: the measured figure against its limit

  // ground truth under the vehicle's footprint at the resting point (at the touchdown point when
  // the vehicle never settled), from the maps worlds::GroundTruth computed with that footprint
  double slope_deg = kNaN;          // deg, of the fitted plane
  double roughness_m = kNaN;        // m, largest |residual| from it
  double protrusion_m = kNaN;       // m, largest residual above it
  double tilt_deg = kNaN;           // deg, of z_B from z_W after settling
  double impact_speed_mps = kNaN;   // m/s
  double max_bounce_m = kNaN;       // m, after the first touchdown
  double touchdown_error_m = kNaN;  // m, horizontal, touchdown to the landing target
  bool site_gt_safe = false;        // a chosen site is safe by the ground-truth safety map
  bool touchdown_gt_safe = false;   // the touchdown point is

  // the designated structure (mission.trigger.target), -1 without one
  int target_id = -1;
  // the rest point (touchdown when it never settled) lies inside its footprint and at least
  // success.min_height_above_ground above the street round it
  bool on_target = false;
  bool inside_target = false;  // the rest point lies inside its footprint (at any height)
  double height_above_ground_m = kNaN;  // m, of the feet at rest above that street
};

// angle (deg) between the body's z axis and the world's
double TiltDeg(const Eigen::Quaterniond& q_W_B);

// scores one landing: a success when every criterion holds. the terrain is judged on `truth`,
// whose safety maps must have been computed with the vehicle's footprint and these criteria's
// thresholds (GraderTruthOptions); with target_structure (a worlds::Structure id of truth's) the
// rest point is measured against that structure, and with criteria.on_target it must be on it.
// pure: same inputs, same score
LandingScore ScoreLanding(const LandingObservation& observation, const worlds::GroundTruth& truth,
                          const SuccessCriteria& criteria,
                          std::optional<int> target_structure = std::nullopt);

}  // namespace lander::run
