#include "app/run/landing_score.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/run/criteria.h"

namespace lander::run {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

std::string Over(const char* what, double value, double limit, const char* unit) {
  char text[160];
  std::snprintf(text, sizeof(text), "%s %.3g %s > limit %.3g %s", what, value, unit, limit, unit);
  return text;
}

// the one line a failed criterion leaves in result.json's "detail": its figure against its limit
std::string Detail(const Criterion& c, const LandingObservation& o, const LandingScore& score,
                   const worlds::Structure* structure, const SuccessCriteria& criteria) {
  char text[200];
  switch (c.reason) {
    case FailureReason::kDiverged:
      return "the physics state became non-finite";
    case FailureReason::kContactsDropped:
      return "the contact buffer overflowed: contacts were dropped, the run is void";
    case FailureReason::kCrash:
      std::snprintf(text, sizeof(text), "%s touched the world at t = %.2f s", o.crash_part.c_str(),
                    o.crash_time);
      return text;
    case FailureReason::kNotOnFeet:
      return "a gear strut touched the world";
    case FailureReason::kNoSite:
      return "no landing site was chosen";
    case FailureReason::kTimeout:
      if (c.name == "touched_down") return "no touchdown within the time limit";
      if (c.name == "settled") return "the run ended before the vehicle settled";
      return std::isnan(o.motors_off_time) ? "the motors did not stop after the touchdown"
                                           : Over("motors off at", c.measured, c.threshold, "s");
    case FailureReason::kHardImpact:
      return Over("impact speed", c.measured, c.threshold, "m/s");
    case FailureReason::kBounce:
      return Over("lift-off after touchdown", c.measured, c.threshold, "m");
    case FailureReason::kTilt:
    case FailureReason::kSlope:
    case FailureReason::kProtrusion:
    case FailureReason::kRough:
      return Over(c.name.c_str(), c.measured, c.threshold, c.unit.c_str());
    case FailureReason::kOffTarget:
      return Over(o.target == TargetKind::kLaunch ? "distance to the launch point"
                                                  : "distance to the chosen site",
                  c.measured, c.threshold, "m");
    case FailureReason::kOffStructure:
      if (!structure) {
        std::snprintf(text, sizeof(text), "no designated structure to land on");
      } else if (!score.inside_target) {
        std::snprintf(text, sizeof(text), "at rest outside the footprint of structure %d (%s)",
                      structure->id, worlds::ToString(structure->kind));
      } else {
        std::snprintf(text, sizeof(text),
                      "at rest %.2f m above the street round structure %d < %.2f m",
                      score.height_above_ground_m, structure->id,
                      criteria.min_height_above_ground_m);
      }
      return text;
    case FailureReason::kNone:
      break;
  }
  return "";
}

}  // namespace

const char* ToString(FailureReason reason) {
  switch (reason) {
    case FailureReason::kNone:
      return "none";
    case FailureReason::kDiverged:
      return "diverged";
    case FailureReason::kContactsDropped:
      return "contacts_dropped";
    case FailureReason::kCrash:
      return "crash";
    case FailureReason::kNotOnFeet:
      return "not_on_feet";
    case FailureReason::kNoSite:
      return "no_site";
    case FailureReason::kTimeout:
      return "timeout";
    case FailureReason::kHardImpact:
      return "hard_impact";
    case FailureReason::kBounce:
      return "bounce";
    case FailureReason::kTilt:
      return "tilt";
    case FailureReason::kSlope:
      return "slope";
    case FailureReason::kRough:
      return "rough";
    case FailureReason::kProtrusion:
      return "protrusion";
    case FailureReason::kOffTarget:
      return "off_target";
    case FailureReason::kOffStructure:
      return "off_structure";
  }
  return "unknown";
}

const std::vector<FailureReason>& AllFailureReasons() {
  static const std::vector<FailureReason> reasons = {
      FailureReason::kNone,    FailureReason::kDiverged,   FailureReason::kContactsDropped,
      FailureReason::kCrash,   FailureReason::kNotOnFeet,  FailureReason::kNoSite,
      FailureReason::kTimeout, FailureReason::kHardImpact, FailureReason::kBounce,
      FailureReason::kTilt,    FailureReason::kSlope,      FailureReason::kProtrusion,
      FailureReason::kRough,   FailureReason::kOffTarget,  FailureReason::kOffStructure};
  return reasons;
}

bool IsError(FailureReason reason) {
  return reason == FailureReason::kDiverged || reason == FailureReason::kContactsDropped;
}

double TiltDeg(const Eigen::Quaterniond& q_W_B) {
  const double cos_tilt = std::clamp((q_W_B * Eigen::Vector3d::UnitZ()).z(), -1.0, 1.0);
  return std::acos(cos_tilt) * kRadToDeg;
}

LandingScore ScoreLanding(const LandingObservation& o, const worlds::GroundTruth& truth,
                          const SuccessCriteria& criteria, std::optional<int> target_structure) {
  LandingScore score;
  const worlds::Structure* structure =
      target_structure ? truth.FindStructure(*target_structure) : nullptr;
  if (structure) score.target_id = structure->id;
  if (o.target == TargetKind::kSite)
    score.site_gt_safe = truth.SafeAt(o.target_W.x(), o.target_W.y());
  if (o.touched_down) {
    score.impact_speed_mps = o.impact_speed;
    score.max_bounce_m = o.max_bounce;
    score.touchdown_gt_safe = truth.SafeAt(o.touchdown_p_W.x(), o.touchdown_p_W.y());
    if (o.target != TargetKind::kNone) {
      score.touchdown_error_m = (o.touchdown_p_W.head<2>() - o.target_W.head<2>()).norm();
    }
    const Eigen::Vector3d& rest = o.settled ? o.settled_p_W : o.touchdown_p_W;
    score.slope_deg = truth.SlopeAt(rest.x(), rest.y());
    score.roughness_m = truth.RoughnessAt(rest.x(), rest.y());
    score.protrusion_m = truth.ProtrusionAt(rest.x(), rest.y());
    if (structure) {
      score.height_above_ground_m = rest.z() - structure->ground_height;
      score.inside_target = structure->Contains(rest.head<2>());
      score.on_target = score.inside_target &&
                        score.height_above_ground_m >= criteria.min_height_above_ground_m;
    }
  }
  if (o.settled) score.tilt_deg = TiltDeg(o.settled_q_W_B);

  // the criteria are one list (criteria.cc, also result.json's and the page's table): the first
  // that does not hold is the reason
  for (const Criterion& c : SuccessCriteriaTable(o, score, criteria)) {
    if (c.passed) continue;
    score.success = false;
    score.error = IsError(c.reason);
    score.reason = c.reason;
    score.detail = Detail(c, o, score, structure, criteria);
    return score;
  }
  score.success = true;
  score.reason = FailureReason::kNone;
  score.detail = "landed";
  return score;
}

}  // namespace lander::run
