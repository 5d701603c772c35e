#include "autonomy/mission/mission.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <utility>

#include "core/validation.h"

namespace lander::mission {
namespace {

std::string Format(const char* format, double a, double b = 0.0, double c = 0.0) {
  char buffer[160];
  std::snprintf(buffer, sizeof(buffer), format, a, b, c);
  return buffer;
}

std::string Point(const Eigen::Vector3d& p) {
  return Format("(%.2f, %.2f, %.2f)", p.x(), p.y(), p.z());
}

double Yaw(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d x = q.normalized() * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

control::TrajectorySampler Sampler(const planning::PolynomialTrajectory& trajectory) {
  auto shared = std::make_shared<const planning::PolynomialTrajectory>(trajectory);
  return [shared](double t) { return shared->Sample(t); };
}

control::TrajectorySampler Sampler(const LegPath& path) {
  auto shared = std::make_shared<const LegPath>(path);
  return [shared](double t) { return shared->Sample(t); };
}

MissionCommand Command(MissionCommand::Kind kind) {
  MissionCommand command;
  command.kind = kind;
  return command;
}

}  // namespace

Mission::Mission(const MissionOptions& options, MissionServices services)
    : options_(ValidOrThrow(options, "MissionOptions")), services_(std::move(services)) {
  if (!services_.plan) throw std::invalid_argument("Mission: no plan service");
  if (!std::isfinite(services_.plan_latency) || services_.plan_latency < 0.0) {
    throw std::invalid_argument("Mission: plan_latency must be finite and >= 0");
  }
}

void Mission::OnOperator(const OperatorCommand& command) { operator_commands_.push_back(command); }

void Mission::OnBattery(const msgs::BatteryStatus& battery) {
  state_of_charge_ = battery.state_of_charge;
  battery_power_ = battery.power;
}

void Mission::OnLink(const msgs::LinkStatus& link) {
  link_t_ = link.t;
  if (link.connected) {
    link_down_since_ = std::numeric_limits<double>::quiet_NaN();
  } else if (std::isnan(link_down_since_)) {
    link_down_since_ = link.t;
  }
}

void Mission::Transition(double t, MissionState to, const std::string& reason, int site_id) {
  decisions_.push_back({t, state_, to, reason, trigger_, site_id});
  // a plan asked for in a state that is left now is of no use any more
  if (to != state_) pending_.reset();
  state_ = to;
}

void Mission::Note(double t, const std::string& reason, int site_id) {
  decisions_.push_back({t, state_, state_, reason, trigger_, site_id});
}

bool Mission::Flying() const {
  switch (state_) {
    case MissionState::kTakeoff:
    case MissionState::kSurvey:
    case MissionState::kSelectSite:
    case MissionState::kApproach:
    case MissionState::kLanding:
    case MissionState::kHoldUnhealthy:
    case MissionState::kReturnToLaunch:
      return true;
    default:
      return false;
  }
}

MissionCommand Mission::Step(const MissionInput& in) {
  if (std::isnan(first_t_)) first_t_ = in.t;
  for (const perception::LandingSite& site : in.sites) seen_sites_W_[site.id] = site.p_W;

  // touchdown ends every flight that lands (the controller cut the motors already)
  if (Flying() && in.control_mode == control::ControlMode::kLanded) {
    touchdown_time_ = std::isfinite(in.touchdown_time) ? in.touchdown_time : in.t;
    const int site = chosen_site_id_.value_or(-1);
    std::string where = chosen_site_id_ ? "site " + std::to_string(*chosen_site_id_)
                                        : std::string("the launch point");
    Transition(in.t, MissionState::kLanded,
               "touchdown detected" + Format(" at t = %.2f s", touchdown_time_) + " on " + where +
                   ": motors cut",
               site);
    return Command(MissionCommand::Kind::kKeep);
  }

  // an unhealthy estimate: stop and hover (once; the landing that follows goes on regardless).
  // the vertical descent goes on too: hovering blind over the site is no safer than landing
  if (Flying() && !in.estimate.healthy && !unhealthy_handled_) {
    if (state_ == MissionState::kLanding) {
      if (!descent_unhealthy_noted_) {
        Note(in.t, "estimate unhealthy during the vertical descent: landing continues",
             chosen_site_id_.value_or(-1));
        descent_unhealthy_noted_ = true;
      }
    } else {
      unhealthy_handled_ = true;
      unhealthy_since_ = in.t;
      Transition(in.t, MissionState::kHoldUnhealthy,
                 "estimate unhealthy: stop and hover" +
                     Format(" for %.1f s, then land at the best site reachable",
                            options_.unhealthy_hover_time));
      return Command(MissionCommand::Kind::kHoldCurrent);
    }
  }

  // the operator's signal counts until a landing is under way; later ones are logged and dropped
  const bool listening = state_ == MissionState::kIdle || state_ == MissionState::kAligning ||
                         state_ == MissionState::kTakeoff || state_ == MissionState::kSurvey;
  while (!listening && !operator_commands_.empty()) {
    operator_commands_.pop_front();
    Note(in.t, std::string("operator command ignored: the mission is in ") + ToString(state_));
  }

  switch (state_) {
    case MissionState::kIdle:
      Transition(in.t, MissionState::kAligning,
                 "on the ground: waiting for the estimator's alignment");
      return StepAligning(in);
    case MissionState::kAligning:
      return StepAligning(in);
    case MissionState::kTakeoff:
      return StepTakeoff(in);
    case MissionState::kSurvey:
      return StepSurvey(in);
    case MissionState::kSelectSite:
      return StepSelect(in);
    case MissionState::kApproach:
    case MissionState::kLanding:
    case MissionState::kReturnToLaunch:
      return StepFlight(in);
    case MissionState::kHoldUnhealthy:
      return StepHoldUnhealthy(in);
    case MissionState::kLanded:
    case MissionState::kFailed:
      break;
  }
  return Command(MissionCommand::Kind::kKeep);
}

MissionCommand Mission::StepAligning(const MissionInput& in) {
  if (!in.estimator_aligned) {
    if (in.t - first_t_ > options_.alignment_timeout) {
      Transition(in.t, MissionState::kFailed,
                 Format("the estimator did not align within %.1f s", options_.alignment_timeout));
    }
    return Command(MissionCommand::Kind::kKeep);
  }
  // the launch point is where the vehicle believes it rests: the ground under its aligned
  // estimate (its origin stands the landing gear above it), GPS error and all
  const Eigen::Vector3d rest = in.estimate.p_W;
  if (!rest.allFinite()) {
    Transition(in.t, MissionState::kFailed, "the aligned estimate is not finite");
    return Command(MissionCommand::Kind::kKeep);
  }
  const Eigen::Vector3d launch = rest - options_.touchdown_height * Eigen::Vector3d::UnitZ();
  launch_W_ = launch;
  // straight up to the survey altitude (clear of what stands around the launch point), across
  // to the first corner at the transit speed, then the lanes at the survey speed
  const double z = launch.z() + options_.survey_altitude;
  const std::vector<Eigen::Vector3d> corners =
      LawnMowerCorners(options_.survey_min_W, options_.survey_max_W, z, options_.lane_spacing);
  survey_legs_.clear();
  survey_legs_.push_back({Eigen::Vector3d(launch.x(), launch.y(), z), options_.climb_speed});
  survey_legs_.push_back({corners.front(), options_.transit_speed});
  for (size_t i = 1; i < corners.size(); ++i) {
    survey_legs_.push_back({corners[i], options_.survey_speed});
  }
  // straight up from the launch point
  const Eigen::Vector3d top = launch + Eigen::Vector3d(0, 0, options_.takeoff_altitude);
  takeoff_ = LegPath(rest, in.t, {{top, options_.climb_speed}}, options_.max_acceleration,
                     Yaw(in.estimate.q_W_B));
  Transition(in.t, MissionState::kTakeoff,
             "aligned: take off to" + Format(" %.1f m above launch", options_.takeoff_altitude));
  MissionCommand command = Command(MissionCommand::Kind::kTrack);
  command.reference = Sampler(takeoff_);
  return command;
}

MissionCommand Mission::StepTakeoff(const MissionInput& in) {
  if (CheckSignals(in)) return EnterSelect(in, "");
  if (structure_survey_pending_) return StartStructureSurvey(in);
  if (in.t >= takeoff_.end_time() &&
      (in.estimate.p_W - takeoff_.end_W()).norm() <= options_.arrival_tolerance) {
    return StartSurvey(
        in, takeoff_.end_W(),
        "at takeoff altitude: survey " + std::to_string((survey_legs_.size() - 1) / 2) + " lanes");
  }
  return Command(MissionCommand::Kind::kKeep);
}

MissionCommand Mission::StartSurvey(const MissionInput& in, const Eigen::Vector3d& from_W,
                                    const std::string& why) {
  survey_ = LegPath(from_W, in.t, survey_legs_, options_.max_acceleration, Yaw(in.estimate.q_W_B));
  survey_done_ = survey_.empty();
  Transition(
      in.t, MissionState::kSurvey,
      why + Format(" (%.0f m of path at %.2f m/s)", survey_.Length(), options_.survey_speed));
  MissionCommand command = Command(MissionCommand::Kind::kTrack);
  command.reference = Sampler(survey_);
  return command;
}

void Mission::Raise(double t, LandingTrigger trigger, const std::string& why) {
  const LandingTrigger before = trigger_;
  trigger_ = trigger;
  no_site_noted_ = false;
  Note(t, std::string("landing signal ") + ToString(trigger) + ": " + why +
              (before != LandingTrigger::kNone
                   ? std::string(" (replaces the pending ") + ToString(before) + " signal)"
                   : std::string()));
}

bool Mission::CheckSignals(const MissionInput& in) {
  // the emergencies first; each replaces a planned signal still waiting for a site
  if (state_of_charge_ < options_.low_battery_threshold &&
      trigger_ != LandingTrigger::kLowBattery && trigger_ != LandingTrigger::kCommsLoss) {
    Raise(in.t, LandingTrigger::kLowBattery,
          Format("state of charge %.3f below %.3f", state_of_charge_,
                 options_.low_battery_threshold));
  }
  if (!std::isnan(link_down_since_) && in.t - link_down_since_ >= options_.comms_loss_timeout &&
      trigger_ != LandingTrigger::kLowBattery && trigger_ != LandingTrigger::kCommsLoss) {
    Raise(in.t, LandingTrigger::kCommsLoss,
          Format("link down since t = %.2f s (%.1f s, timeout %.1f s)", link_down_since_,
                 in.t - link_down_since_, options_.comms_loss_timeout));
  }
  while (!operator_commands_.empty()) {
    const OperatorCommand command = operator_commands_.front();
    operator_commands_.pop_front();
    if (trigger_ != LandingTrigger::kNone && trigger_ != LandingTrigger::kPlanned) {
      Note(in.t, "operator command ignored: already landing on the " +
                     std::string(ToString(trigger_)) + " signal");
      continue;
    }
    if (command.kind == OperatorCommand::kLandOnStructure) {
      if (!(command.radius > 0.0) || !command.point_W.allFinite()) {
        Note(in.t,
             "operator designated a structure without a finite point and a radius > 0: "
             "ignored");
        continue;
      }
      planned_site_id_.reset();
      planned_point_W_ = command.point_W;
      structure_radius_ = command.radius;
      structure_survey_pending_ = true;
      Raise(in.t, LandingTrigger::kPlanned,
            "operator designated the structure within" + Format(" %.1f m of", command.radius) +
                " " + Point(command.point_W) + ": survey it, then land on its top");
    } else if (command.kind == OperatorCommand::kLandAtSite) {
      auto seen = seen_sites_W_.find(command.site_id);
      if (seen == seen_sites_W_.end()) {
        Note(in.t,
             "operator asked for site " + std::to_string(command.site_id) +
                 ", which was never listed: ignored",
             command.site_id);
        continue;
      }
      planned_site_id_ = command.site_id;
      planned_point_W_ = seen->second;
      Raise(
          in.t, LandingTrigger::kPlanned,
          "operator picked site " + std::to_string(command.site_id) + " at " + Point(seen->second));
    } else {
      planned_site_id_.reset();
      structure_radius_.reset();
      structure_survey_pending_ = structure_survey_active_ = false;
      planned_point_W_ = command.point_W;
      Raise(in.t, LandingTrigger::kPlanned,
            "operator asked for the site nearest " + Point(command.point_W));
    }
  }
  if (trigger_ == LandingTrigger::kNone) return false;
  // a designated structure is surveyed whole before a site on it is chosen: the first site seen
  // in the circle is seldom on its top
  if (trigger_ == LandingTrigger::kPlanned &&
      (structure_survey_pending_ || structure_survey_active_)) {
    return false;
  }
  if (!Rank(in).empty()) return true;
  if (!no_site_noted_) {
    Note(in.t, survey_done_ ? "no site known yet, and the survey is over"
                            : "no site known yet: keep surveying");
    no_site_noted_ = true;
  }
  return false;
}

std::vector<RankedSite> Mission::Rank(const MissionInput& in) const {
  // not again: the sites tried, and those near a failed one; never: those too steep
  std::set<int> excluded = tried_;
  for (const perception::LandingSite& site : in.sites) {
    for (const FailedSite& failed : failed_) {
      if ((site.p_W - failed.p_W).squaredNorm() <= failed.radius * failed.radius) {
        excluded.insert(site.id);
      }
    }
    // steeper than the vehicle rests on, though the detector's theta_th let it through
    if (site.slope_deg > options_.max_site_slope_deg) excluded.insert(site.id);
    if (AtAnEdge(site.p_W)) excluded.insert(site.id);
  }
  switch (trigger_) {
    case LandingTrigger::kPlanned: {
      if (structure_radius_) {
        std::vector<RankedSite> on =
            RankOnStructure(in.sites, planned_point_W_, *structure_radius_, StructureGround(in),
                            options_.structure_height_band, excluded);
        // nothing landable inside the circle: as near to the structure as there is
        return on.empty() ? RankNearPoint(in.sites, planned_point_W_, excluded) : on;
      }
      Eigen::Vector3d point = planned_point_W_;
      if (planned_site_id_) {  // the site may have moved as its cluster grew
        if (auto seen = seen_sites_W_.find(*planned_site_id_); seen != seen_sites_W_.end()) {
          point = seen->second;
        }
      }
      return RankNearPoint(in.sites, point, excluded);
    }
    case LandingTrigger::kLowBattery: {
      const double power = std::isfinite(battery_power_) && battery_power_ > 0.0
                               ? battery_power_
                               : options_.energy.hover_power;
      if (structure_radius_) {
        // the operator's structure is still the point of the flight: its cheapest site above
        // the street, when it has one already
        const double ground = StructureGround(in);
        std::vector<perception::LandingSite> on;
        for (const perception::LandingSite& site : in.sites) {
          if ((site.p_W - planned_point_W_).head<2>().norm() <= *structure_radius_ &&
              site.p_W.z() - ground >= options_.structure_height_band) {
            on.push_back(site);
          }
        }
        std::vector<RankedSite> ranked =
            RankByEnergy(on, in.estimate.p_W, options_.energy, power, excluded);
        if (!ranked.empty()) return ranked;
      }
      return RankByEnergy(in.sites, in.estimate.p_W, options_.energy, power, excluded);
    }
    case LandingTrigger::kCommsLoss:
      return RankNearStation(in.sites, options_.remote_station_W, excluded);
    case LandingTrigger::kUnhealthy:
      return RankByScore(in.sites, in.estimate.p_W, options_.unhealthy_max_distance, excluded);
    case LandingTrigger::kSurveyComplete:
      return RankByScore(in.sites, in.estimate.p_W, std::numeric_limits<double>::infinity(),
                         excluded);
    case LandingTrigger::kNone:
      break;
  }
  return {};
}

bool Mission::AtAnEdge(const Eigen::Vector3d& site_W) const {
  if (!(options_.edge_clearance > 0.0) || !services_.area_below) return false;
  return services_.area_below(site_W, options_.edge_clearance, site_W.z() - options_.edge_drop) >=
         options_.edge_min_area;
}

double Mission::StructureGround(const MissionInput& in) const {
  const double r = structure_radius_.value_or(0.0);
  double z = std::numeric_limits<double>::quiet_NaN();
  if (services_.ground_height) {
    z = services_.ground_height(planned_point_W_, r, r + options_.structure_ground_ring);
  }
  if (std::isfinite(z)) return z;
  // no mapped street round it: the lowest site near the structure, else the launch point's
  for (const perception::LandingSite& site : in.sites) {
    if ((site.p_W - planned_point_W_).head<2>().norm() <= r + options_.structure_ground_ring &&
        !(site.p_W.z() >= z)) {
      z = site.p_W.z();
    }
  }
  return std::isfinite(z) ? z : launch_W_->z();
}

MissionCommand Mission::StartStructureSurvey(const MissionInput& in) {
  structure_survey_pending_ = false;
  structure_survey_active_ = true;
  const double z = launch_W_->z() + options_.survey_altitude;
  const double half = std::max(1.0, *structure_radius_ - options_.structure_survey_margin);
  const Eigen::Vector2d c = planned_point_W_.head<2>();
  const std::vector<Eigen::Vector3d> corners = LawnMowerCorners(
      c - Eigen::Vector2d(half, half), c + Eigen::Vector2d(half, half), z, options_.lane_spacing);
  const Eigen::Vector3d p = in.estimate.p_W.allFinite() ? in.estimate.p_W : *launch_W_;
  survey_legs_.clear();
  survey_legs_.push_back({Eigen::Vector3d(p.x(), p.y(), std::max(z, p.z())), options_.climb_speed});
  survey_legs_.push_back({corners.front(), options_.transit_speed});
  for (size_t i = 1; i < corners.size(); ++i) {
    survey_legs_.push_back({corners[i], options_.survey_speed});
  }
  return StartSurvey(in, p,
                     "survey the designated structure: " + std::to_string(corners.size() / 2) +
                         Format(" lanes over %.1f m x %.1f m", 2 * half, 2 * half));
}

MissionCommand Mission::StepSurvey(const MissionInput& in) {
  if (!survey_done_ && in.t >= survey_.end_time()) survey_done_ = true;
  if (structure_survey_active_ && survey_done_) {
    structure_survey_active_ = false;
    Note(in.t, "designated structure surveyed: choose a site on its top");
  }
  if (CheckSignals(in)) return EnterSelect(in, "");
  if (structure_survey_pending_) return StartStructureSurvey(in);
  if (!survey_done_) return Command(MissionCommand::Kind::kKeep);
  if (trigger_ != LandingTrigger::kNone) {
    return StartReturnToLaunch(
        in, std::string("survey over with no site for the ") + ToString(trigger_) + " signal");
  }
  if (options_.survey_end == SurveyEndAction::kLandAtBest) {
    Raise(in.t, LandingTrigger::kSurveyComplete, "survey over: land at the best site");
    if (!Rank(in).empty()) return EnterSelect(in, "");
    return StartReturnToLaunch(in, "survey over and no site was detected");
  }
  if (!survey_end_noted_) {
    Note(in.t, "survey over: hovering at its end, detection running, for a landing signal");
    survey_end_noted_ = true;
  }
  return Command(MissionCommand::Kind::kKeep);
}

MissionCommand Mission::EnterSelect(const MissionInput& in, const std::string& why) {
  if (state_ == MissionState::kSurvey && !survey_done_ && !survey_.empty()) {
    // what is left of the lawn mower, should every site fail
    const int leg = survey_.LegAt(in.t);
    survey_legs_.erase(survey_legs_.begin(),
                       survey_legs_.begin() + std::min<size_t>(leg, survey_legs_.size()));
  }
  Transition(in.t, MissionState::kSelectSite,
             (why.empty() ? std::string(ToString(trigger_)) + " signal" : why) +
                 ": hold and choose a site");
  MissionCommand command = StepSelect(in);
  if (command.kind == MissionCommand::Kind::kKeep)
    command.kind = MissionCommand::Kind::kHoldCurrent;
  return command;
}

msgs::StateEstimate Mission::PlanStart(const MissionInput& in) const {
  msgs::StateEstimate start = in.estimate;
  if (services_.plan_latency > 0.0) start.v_W.setZero();
  return start;
}

MissionCommand Mission::StepSelect(const MissionInput& in) {
  if (pending_) {
    if (in.t < pending_->ready_t) return Command(MissionCommand::Kind::kKeep);  // holding
    PendingPlan pending = std::move(*pending_);
    pending_.reset();
    return TakeSitePlan(in, std::move(pending));
  }
  if (in.t < look_until_) return Command(MissionCommand::Kind::kKeep);  // looking at a site
  if (attempts_ >= options_.max_site_attempts) {
    return StartReturnToLaunch(
        in, "gave up on sites after " + std::to_string(attempts_) + " failed plans");
  }
  const std::vector<RankedSite> ranked = Rank(in);
  if (ranked.empty()) {
    if (!survey_done_ && !survey_legs_.empty()) {
      no_site_noted_ = true;
      return StartSurvey(in, in.estimate.p_W, "no untried site left: resume the survey");
    }
    return StartReturnToLaunch(in, "no untried site left and the survey is over");
  }
  // one plan at a time: a failure leaves the vehicle holding and the next site for the next cycle
  PendingPlan pending;
  pending.request_t = in.t;
  pending.ready_t = in.t + services_.plan_latency;
  pending.site = ranked.front();
  pending.site.why = " (best of " + std::to_string(ranked.size()) + " by the " +
                     ToString(trigger_) + " rule: " + ranked.front().why + ")";
  ++attempts_;
  tried_.insert(pending.site.site.id);
  pending.plan = services_.plan(PlanStart(in), pending.site.site.p_W);
  if (services_.plan_latency <= 0.0) return TakeSitePlan(in, std::move(pending));
  Note(in.t,
       "planning to site " + std::to_string(pending.site.site.id) + pending.site.why +
           Format(": holding %.2f s for the plan", services_.plan_latency),
       pending.site.site.id);
  pending_ = std::move(pending);
  return Command(MissionCommand::Kind::kKeep);
}

MissionCommand Mission::TakeSitePlan(const MissionInput& in, PendingPlan pending) {
  const RankedSite& best = pending.site;
  planning::LandingPlan& plan = pending.plan;
  const std::string site = "site " + std::to_string(best.site.id);
  if (plan.status != planning::LandingPlanStatus::kSuccess) {
    const bool looked = std::any_of(looked_W_.begin(), looked_W_.end(), [&](const auto& p_W) {
      return (p_W - best.site.p_W).norm() <= options_.failed_site_radius;
    });
    // not on a dead-reckoned estimate: that landing goes to what is reachable now
    if (plan.unseen && options_.site_look_height > 0.0 && !looked &&
        trigger_ != LandingTrigger::kUnhealthy) {
      return StartLook(in, best,
                       "plan to " + site + best.why +
                           " failed: " + planning::ToString(plan.status) + " " + plan.message);
    }
    // a blocked descent is the obstacle beside this spot: a neighbour a little farther from it
    // may be clear. other failures (no path, unknown space round the goal) hold for the
    // neighbourhood
    const double radius = plan.status == planning::LandingPlanStatus::kDescentBlocked
                              ? options_.blocked_descent_radius
                              : options_.failed_site_radius;
    failed_.push_back({best.site.p_W, radius});
    Note(in.t,
         "plan to " + site + best.why + " failed: " + planning::ToString(plan.status) + " " +
             plan.message + Format("; trying the next site more than %.1f m away", radius),
         best.site.id);
    return Command(MissionCommand::Kind::kKeep);
  }
  // flown from its beginning now (a no-op without latency)
  const double delay = in.t - pending.request_t;
  plan.trajectory.Restart(plan.trajectory.start_time() + delay);
  plan.descent_start_time += delay;
  chosen_site_id_ = best.site.id;
  target_W_ = best.site.p_W;
  descent_start_ = plan.descent_start_time;
  MissionCommand command = Command(MissionCommand::Kind::kLand);
  command.reference = Sampler(plan.trajectory);
  command.site_W = best.site.p_W;
  Transition(in.t, MissionState::kApproach,
             "chose " + site + " at " + Point(best.site.p_W) + best.why +
                 Format("; planned %.1f s, %.1f m", plan.summary.trajectory_duration,
                        plan.summary.trajectory_length),
             best.site.id);
  plan_ = std::move(plan);
  return command;
}

MissionCommand Mission::StartLook(const MissionInput& in, const RankedSite& best,
                                  const std::string& why) {
  const Eigen::Vector3d p = in.estimate.p_W;
  const Eigen::Vector3d& site = best.site.p_W;
  const double z = std::max(p.z(), site.z() + options_.site_look_height);
  const Eigen::Vector3d over(site.x(), site.y(), z);
  look_ = LegPath(
      p, in.t,
      {{Eigen::Vector3d(p.x(), p.y(), z), options_.climb_speed}, {over, options_.transit_speed}},
      options_.max_acceleration, Yaw(in.estimate.q_W_B));
  look_until_ = look_.end_time() + options_.site_look_dwell;
  looked_W_.push_back(site);
  tried_.erase(best.site.id);  // chosen again once seen
  Note(in.t,
       why + ": the map has not seen round it; look at it from " + Point(over) +
           Format(" (%.1f s, then %.1f s held), then choose again", look_.end_time() - in.t,
                  options_.site_look_dwell),
       best.site.id);
  MissionCommand command = Command(MissionCommand::Kind::kTrack);
  command.reference = Sampler(look_);
  return command;
}

MissionCommand Mission::StartReturnToLaunch(const MissionInput& in, const std::string& why) {
  chosen_site_id_.reset();
  target_W_ = launch_W_;
  PendingPlan pending;
  pending.request_t = in.t;
  pending.ready_t = in.t + services_.plan_latency;
  pending.to_launch = true;
  pending.why = why;
  pending.plan = services_.plan(PlanStart(in), *launch_W_);
  if (services_.plan_latency <= 0.0) return TakeLaunchPlan(in, std::move(pending));
  Transition(
      in.t, MissionState::kReturnToLaunch,
      why + Format(": return to launch; holding %.2f s for the plan", services_.plan_latency));
  pending_ = std::move(pending);
  return Command(MissionCommand::Kind::kHoldCurrent);
}

MissionCommand Mission::TakeLaunchPlan(const MissionInput& in, PendingPlan pending) {
  // without latency the state changes here; with it, it did when the plan was asked for
  const bool late = pending.ready_t > pending.request_t;
  const auto report = [&](const std::string& what) {
    if (late) {
      Note(in.t, "return to launch: " + what);
    } else {
      Transition(in.t, MissionState::kReturnToLaunch,
                 pending.why + ": return to launch" + (what[0] == '(' ? " " : "; ") + what);
    }
  };
  const Eigen::Vector3d launch = *launch_W_;
  MissionCommand command = Command(MissionCommand::Kind::kLand);
  command.site_W = launch;
  planning::LandingPlan& plan = pending.plan;
  if (plan.status == planning::LandingPlanStatus::kSuccess) {
    const double delay = in.t - pending.request_t;
    plan.trajectory.Restart(plan.trajectory.start_time() + delay);
    plan.descent_start_time += delay;
    descent_start_ = plan.descent_start_time;
    command.reference = Sampler(plan.trajectory);
    report(Format("(planned %.1f s, %.1f m)", plan.summary.trajectory_duration,
                  plan.summary.trajectory_length));
    plan_ = std::move(plan);
    return command;
  }
  // the planner found no way: straight back over the surveyed ground at a safe height
  const double z = std::max(in.estimate.p_W.z(), launch.z() + options_.takeoff_altitude);
  const Eigen::Vector3d p = in.estimate.p_W;
  const Eigen::Vector3d above(launch.x(), launch.y(), z);
  std::vector<Leg> legs = {
      {Eigen::Vector3d(p.x(), p.y(), z), options_.climb_speed},
      {above, options_.transit_speed},
      {launch + Eigen::Vector3d(0, 0, options_.touchdown_height), options_.descent_speed}};
  fallback_ = LegPath(p, in.t, legs, options_.max_acceleration, Yaw(in.estimate.q_W_B));
  // the descent leg is the last one flown
  descent_start_ = fallback_.end_time();
  for (double t = in.t; t < fallback_.end_time(); t += 0.05) {
    if (fallback_.LegAt(t) == 2) {
      descent_start_ = t;
      break;
    }
  }
  command.reference = Sampler(fallback_);
  report("planner failed (" + std::string(planning::ToString(plan.status)) + " " + plan.message +
         "), flying the straight-line fallback");
  return command;
}

MissionCommand Mission::StepFlight(const MissionInput& in) {
  if (pending_) {  // the return to launch, waiting for its plan
    if (in.t < pending_->ready_t) return Command(MissionCommand::Kind::kKeep);
    PendingPlan pending = std::move(*pending_);
    pending_.reset();
    return TakeLaunchPlan(in, std::move(pending));
  }
  if (state_ != MissionState::kLanding && in.t >= descent_start_) {
    Transition(in.t, MissionState::kLanding,
               chosen_site_id_
                   ? "above site " + std::to_string(*chosen_site_id_) + ": vertical descent"
                   : std::string("above the launch point: vertical descent"),
               chosen_site_id_.value_or(-1));
  }
  return Command(MissionCommand::Kind::kKeep);
}

MissionCommand Mission::StepHoldUnhealthy(const MissionInput& in) {
  if (in.t - unhealthy_since_ < options_.unhealthy_hover_time) {
    return Command(MissionCommand::Kind::kKeep);
  }
  trigger_ = LandingTrigger::kUnhealthy;
  Note(in.t, Format("hovered %.1f s on an unhealthy estimate: land at the best site within "
                    "%.1f m",
                    in.t - unhealthy_since_, options_.unhealthy_max_distance));
  // the sites already tried stay tried; a site being flown to counts as reachable again
  if (chosen_site_id_) tried_.erase(*chosen_site_id_);
  chosen_site_id_.reset();
  survey_done_ = true;  // the survey does not resume on a bad estimate
  if (Rank(in).empty()) return StartReturnToLaunch(in, "no site within reach");
  return EnterSelect(in, "unhealthy estimate");
}

}  // namespace lander::mission
