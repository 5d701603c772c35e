#include "app/run/landing_score.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lander::run {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

std::string Over(const char* what, double value, double limit, const char* unit) {
  char text[160];
  std::snprintf(text, sizeof(text), "%s %.3g %s > limit %.3g %s", what, value, unit, limit, unit);
  return text;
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
  }
  return "unknown";
}

const std::vector<FailureReason>& AllFailureReasons() {
  static const std::vector<FailureReason> reasons = {
      FailureReason::kNone,    FailureReason::kDiverged,   FailureReason::kContactsDropped,
      FailureReason::kCrash,   FailureReason::kNotOnFeet,  FailureReason::kNoSite,
      FailureReason::kTimeout, FailureReason::kHardImpact, FailureReason::kBounce,
      FailureReason::kTilt,    FailureReason::kSlope,      FailureReason::kProtrusion,
      FailureReason::kRough,   FailureReason::kOffTarget};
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
                          const SuccessCriteria& criteria) {
  LandingScore score;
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
  }
  if (o.settled) score.tilt_deg = TiltDeg(o.settled_q_W_B);

  auto fail = [&](FailureReason reason, std::string detail) {
    score.success = false;
    score.error = IsError(reason);
    score.reason = reason;
    score.detail = std::move(detail);
    return score;
  };
  // a void run first: whatever else it shows was computed on broken physics
  if (o.diverged) return fail(FailureReason::kDiverged, "the physics state became non-finite");
  if (o.contacts_dropped) {
    return fail(FailureReason::kContactsDropped,
                "the contact buffer overflowed: contacts were dropped, the run is void");
  }
  if (o.crash_contact) {
    char text[160];
    std::snprintf(text, sizeof(text), "%s touched the world at t = %.2f s", o.crash_part.c_str(),
                  o.crash_time);
    return fail(FailureReason::kCrash, text);
  }
  if (o.leg_contact) return fail(FailureReason::kNotOnFeet, "a gear strut touched the world");
  if (o.target == TargetKind::kNone) {
    return fail(FailureReason::kNoSite, "no landing site was chosen");
  }
  if (!o.touched_down) return fail(FailureReason::kTimeout, "no touchdown within the time limit");
  if (!(o.impact_speed <= criteria.max_impact_speed_mps)) {
    return fail(FailureReason::kHardImpact,
                Over("impact speed", o.impact_speed, criteria.max_impact_speed_mps, "m/s"));
  }
  if (!(o.max_bounce <= criteria.max_bounce_height_m)) {
    return fail(FailureReason::kBounce,
                Over("lift-off after touchdown", o.max_bounce, criteria.max_bounce_height_m, "m"));
  }
  if (!(o.motors_off_time <= criteria.time_limit_s)) {
    return fail(FailureReason::kTimeout,
                std::isnan(o.motors_off_time)
                    ? "the motors did not stop after the touchdown"
                    : Over("motors off at", o.motors_off_time, criteria.time_limit_s, "s"));
  }
  if (!o.settled) {
    return fail(FailureReason::kTimeout, "the run ended before the vehicle settled");
  }
  if (!(score.tilt_deg <= criteria.max_tilt_deg)) {
    return fail(FailureReason::kTilt, Over("tilt", score.tilt_deg, criteria.max_tilt_deg, "deg"));
  }
  // NaN: the footprint leaves the mapped surface, which is no better than failing the limit
  if (!(score.slope_deg <= criteria.max_slope_deg)) {
    return fail(FailureReason::kSlope,
                Over("slope", score.slope_deg, criteria.max_slope_deg, "deg"));
  }
  // something standing up under the rotors first; then a surface that falls away or is uneven
  if (!(score.protrusion_m <= criteria.max_protrusion_m)) {
    return fail(FailureReason::kProtrusion,
                Over("protrusion", score.protrusion_m, criteria.max_protrusion_m, "m"));
  }
  if (!(score.roughness_m <= criteria.max_roughness_m)) {
    return fail(FailureReason::kRough,
                Over("roughness", score.roughness_m, criteria.max_roughness_m, "m"));
  }
  if (!(score.touchdown_error_m <= criteria.max_touchdown_error_m)) {
    return fail(FailureReason::kOffTarget,
                Over(o.target == TargetKind::kLaunch ? "distance to the launch point"
                                                     : "distance to the chosen site",
                     score.touchdown_error_m, criteria.max_touchdown_error_m, "m"));
  }
  score.success = true;
  score.reason = FailureReason::kNone;
  score.detail = "landed";
  return score;
}

}  // namespace lander::run
