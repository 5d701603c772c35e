#pragma once

#include <Eigen/Geometry>
#include <limits>
#include <optional>
#include <string>

#include "app/scenario/scenario.h"
#include "worlds/ground_truth.h"

namespace lander::run {

using scenario::SuccessCriteria;

// why a run is not a success; the first that applies, in this order
enum class FailureReason {
  kNone,
  kCrash,       // body, an arm or a rotor touched the world during the flight
  kDiverged,    // the physics met a non-finite state: the run is void
  kNotOnFeet,   // a gear strut touched the world: the vehicle did not land on its feet
  kNoSite,      // no landing site was ever chosen
  kTimeout,     // the motors were not off after a landing touchdown within the time limit
  kHardImpact,  // touched down faster than the limit
  kTilt,        // tilted beyond the limit after it settled
  kSlope,       // the terrain under the footprint is steeper than the limit
  kOffTarget,   // touched down farther from the chosen site than the limit
};
const char* ToString(FailureReason reason);

// what the run saw of the flight and the landing, all from ground truth (sim::ContactReport,
// sim::VehicleTruth) and the vehicle's telemetry (which site it chose)
struct LandingObservation {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  bool crash_contact = false;  // body, an arm or a rotor touched the world
  double crash_time = kNaN;    // s, of the first such contact
  std::string crash_part;      // the vehicle geom of that contact
  bool leg_contact = false;    // a gear strut touched the world
  bool diverged = false;       // the simulator reset a non-finite state

  // the site the mission chose last, in W (m); empty when none was chosen
  std::optional<Eigen::Vector3d> chosen_site_W;

  // the landing touchdown: the first foot contact after the landing began (a hop at takeoff
  // is a touchdown too, so earlier ones do not count)
  bool touched_down = false;
  double touchdown_time = kNaN;                                     // s
  Eigen::Vector3d touchdown_p_W = Eigen::Vector3d::Constant(kNaN);  // m, centre of the feet
  double impact_speed = kNaN;        // m/s, vertical speed |v_z| at that contact
  int touchdowns_after_landing = 0;  // more than one: it bounced or took off again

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
  FailureReason reason = FailureReason::kTimeout;
  std::string detail;  // one line: the measured figure against its limit

  double slope_deg = kNaN;          // deg, plane fit to the gt surface under the resting footprint
  double tilt_deg = kNaN;           // deg, of z_B from z_W after settling
  double impact_speed_mps = kNaN;   // m/s
  double touchdown_error_m = kNaN;  // m, horizontal, touchdown to the chosen site
  bool site_gt_safe = false;        // the chosen site is safe by the ground-truth safety map
  bool touchdown_gt_safe = false;   // the touchdown point is
};

// angle (deg) between the body's z axis and the world's
double TiltDeg(const Eigen::Quaterniond& q_W_B);

// scores one landing: a success when every criterion holds (issue 7). the slope is the ground
// truth's plane fit over its footprint radius at the resting point (at the touchdown point when
// the vehicle never settled). pure: same inputs, same score
LandingScore ScoreLanding(const LandingObservation& observation, const worlds::GroundTruth& truth,
                          const SuccessCriteria& criteria);

}  // namespace lander::run
