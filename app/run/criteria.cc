#include "app/run/criteria.h"

#include <cmath>

namespace lander::run {
namespace {

Criterion Condition(const char* name, const char* what, bool holds, FailureReason reason) {
  Criterion c;
  c.name = name;
  c.what = what;
  c.condition = true;
  c.measured = holds ? 1.0 : 0.0;
  c.passed = holds;
  c.reason = reason;
  return c;
}

// measured must not exceed threshold; NaN (not measured, or off the mapped surface) fails
Criterion AtMost(const char* name, const char* what, double measured, double threshold,
                 const char* unit, FailureReason reason) {
  Criterion c;
  c.name = name;
  c.what = what;
  c.measured = measured;
  c.threshold = threshold;
  c.unit = unit;
  c.passed = measured <= threshold;
  c.reason = reason;
  return c;
}

// measured must reach threshold; NaN (not measured) fails
Criterion AtLeast(const char* name, const char* what, double measured, double threshold,
                  const char* unit, FailureReason reason) {
  Criterion c = AtMost(name, what, measured, threshold, unit, reason);
  c.at_least = true;
  c.passed = measured >= threshold;
  return c;
}

nlohmann::ordered_json Number(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json();
}

}  // namespace

std::vector<Criterion> SuccessCriteriaTable(const LandingObservation& o, const LandingScore& score,
                                            const SuccessCriteria& limits) {
  using R = FailureReason;
  const double nan = Criterion::kNaN;
  const bool down = o.touched_down;
  std::vector<Criterion> table = {
      Condition("physics_finite", "the physics state stayed finite", !o.diverged, R::kDiverged),
      Condition("contacts_complete", "no contact was dropped (the contact buffer held them all)",
                !o.contacts_dropped, R::kContactsDropped),
      Condition("no_crash", "body, arms and rotors never touched the world", !o.crash_contact,
                R::kCrash),
      Condition("on_feet", "no gear strut touched the world (it landed on its feet)",
                !o.leg_contact, R::kNotOnFeet),
      Condition("target_chosen", "a landing target was chosen (a site, or the launch point)",
                o.target != TargetKind::kNone, R::kNoSite),
      Condition("touched_down", "the feet touched down after the landing began", down, R::kTimeout),
      AtMost("impact_speed", "vertical speed of a foot meeting the ground",
             down ? o.impact_speed : nan, limits.max_impact_speed_mps, "m/s", R::kHardImpact),
      AtMost("bounce", "lift-off of the feet after the first touchdown", down ? o.max_bounce : nan,
             limits.max_bounce_height_m, "m", R::kBounce),
      AtMost("motors_off_time", "sim time at which the motors stopped after touchdown",
             o.motors_off_time, limits.time_limit_s, "s", R::kTimeout),
      Condition("settled", "the vehicle came to rest before the run ended", o.settled, R::kTimeout),
      AtMost("tilt", "tilt of the vehicle at rest", score.tilt_deg, limits.max_tilt_deg, "deg",
             R::kTilt),
      AtMost("slope", "ground-truth slope under the footprint at rest", score.slope_deg,
             limits.max_slope_deg, "deg", R::kSlope),
      AtMost("protrusion", "highest ground-truth point above that plane", score.protrusion_m,
             limits.max_protrusion_m, "m", R::kProtrusion),
      AtMost("roughness", "largest ground-truth departure from that plane", score.roughness_m,
             limits.max_roughness_m, "m", R::kRough),
      AtMost("touchdown_error",
             o.target == TargetKind::kLaunch ? "touchdown distance from the launch point"
                                             : "touchdown distance from the chosen site",
             score.touchdown_error_m, limits.max_touchdown_error_m, "m", R::kOffTarget),
  };
  if (limits.on_target) {
    // without a designated structure (or a touchdown) neither was measured
    const bool measured = score.target_id >= 0 && down;
    Criterion in = Condition("on_structure",
                             "at rest inside the designated structure's ground-truth footprint",
                             score.inside_target, R::kOffStructure);
    if (!measured) in.measured = nan;
    table.push_back(in);
    table.push_back(AtLeast("height_above_ground",
                            "feet at rest above the street round the designated structure",
                            measured ? score.height_above_ground_m : nan,
                            limits.min_height_above_ground_m, "m", R::kOffStructure));
  }
  return table;
}

nlohmann::ordered_json CriteriaJson(const std::vector<Criterion>& table) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const Criterion& c : table) {
    list.push_back(
        {{"name", c.name},
         {"what", c.what},
         {"measured", c.condition && !std::isnan(c.measured)
                          ? nlohmann::ordered_json(c.measured == 1.0)
                          : Number(c.measured)},
         {"threshold", c.condition ? nlohmann::ordered_json() : Number(c.threshold)},
         {"comparison", c.condition ? nlohmann::ordered_json()
                                    : nlohmann::ordered_json(c.at_least ? ">=" : "<=")},
         {"unit", c.unit},
         {"passed", c.passed},
         {"reason", ToString(c.reason)}});
  }
  return list;
}

const char* ExplainReason(FailureReason reason) {
  switch (reason) {
    case FailureReason::kNone:
      return "";
    case FailureReason::kDiverged:
      return "The physics met a non-finite state: the run is void and says nothing about the "
             "landing system.";
    case FailureReason::kContactsDropped:
      return "MuJoCo's contact buffer overflowed, so contacts were lost and the vehicle may have "
             "sunk into the ground: the run is void.";
    case FailureReason::kCrash:
      return "The body, an arm or a rotor touched the world during the flight: the vehicle "
             "crashed.";
    case FailureReason::kNotOnFeet:
      return "A gear strut touched the world: the vehicle did not land on its feet.";
    case FailureReason::kNoSite:
      return "No landing target was ever chosen: the mission found no site and did not return "
             "to launch.";
    case FailureReason::kTimeout:
      return "The landing did not finish in time: no touchdown, motors still running, or not "
             "at rest when the run ended.";
    case FailureReason::kHardImpact:
      return "A foot met the ground faster than the impact-speed limit: the landing was too "
             "hard.";
    case FailureReason::kBounce:
      return "The feet lifted off again after the first touchdown, higher than the bounce "
             "limit.";
    case FailureReason::kTilt:
      return "At rest the vehicle stood tilted beyond the limit.";
    case FailureReason::kSlope:
      return "The ground under the vehicle's footprint is steeper than the slope limit (or the "
             "footprint left the mapped surface).";
    case FailureReason::kProtrusion:
      return "Something under the rotors stands higher above the ground plane than the "
             "protrusion limit.";
    case FailureReason::kRough:
      return "The ground under the footprint departs from its plane (a gap, a drop) more than "
             "the roughness limit.";
    case FailureReason::kOffTarget:
      return "The vehicle touched down farther from its landing target than the limit.";
    case FailureReason::kOffStructure:
      return "The landing was sound but not on the designated structure: at rest outside its "
             "footprint, or not high enough above the street round it.";
  }
  return "";
}

}  // namespace lander::run
