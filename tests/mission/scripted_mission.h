#pragma once

// a kinematic stand-in for the vehicle around the mission: the estimate follows the commanded
// reference exactly, a landing reference that reaches its ground point counts as a touchdown,
// and the planner is scripted (a straight line to the hover point and down, or a failure).
#include <Eigen/Core>
#include <functional>
#include <limits>
#include <set>
#include <vector>

#include "autonomy/control/trajectory_sampler.h"
#include "autonomy/mission/mission.h"
#include "autonomy/planning/polynomial_trajectory.h"

namespace lander::mission::testing {

// a straight segment a -> b over duration s, as one polynomial piece (linear in tau)
inline planning::PolynomialSegment Line(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                        double duration) {
  planning::PolynomialSegment segment;
  segment.duration = duration;
  segment.coefficients.col(0) = a;
  segment.coefficients.col(1) = b - a;
  return segment;
}

inline perception::LandingSite Site(int id, const Eigen::Vector3d& p_W, double score = 0.8) {
  perception::LandingSite site;
  site.id = id;
  site.p_W = p_W;
  site.centroid_W = p_W;
  site.members = 5;
  site.mean_score = score;
  return site;
}

// a small survey: 10 m x 4 m at 5 m, two lanes, about a minute of flight
inline MissionOptions SmallSurvey() {
  MissionOptions options;
  options.takeoff_altitude = 2.0;
  options.survey_min_W = Eigen::Vector2d(0.0, 0.0);
  options.survey_max_W = Eigen::Vector2d(10.0, 4.0);
  options.survey_altitude = 5.0;
  options.lane_spacing = 4.0;
  options.max_acceleration = 1.0;
  return options;
}

class ScriptedMission {
 public:
  static constexpr double kDt = 0.02;    // s, the setpoint rate
  static constexpr double kHover = 2.0;  // m, the scripted planner's hover height

  // the vehicle rests on its feet at launch_W: its estimate, the body origin, stands the
  // landing gear (options.touchdown_height) above it, and the mission takes its launch point
  // from that estimate. plan_latency: s, the scripted planner's (MissionServices)
  explicit ScriptedMission(const MissionOptions& options,
                           const Eigen::Vector3d& launch_W = Eigen::Vector3d::Zero(),
                           double plan_latency = 0.0)
      : launch_W_(launch_W),
        p_W_(launch_W + options.touchdown_height * Eigen::Vector3d::UnitZ()),
        mission_(options, MissionServices{
                              [this](const msgs::StateEstimate& state,
                                     const Eigen::Vector3d& site_W) { return Plan(state, site_W); },
                              plan_latency, nullptr,
                              [this](const Eigen::Vector3d& site_W, double, double) {
                                return AreaBelow(site_W);
                              }}) {}

  Mission& mission() { return mission_; }
  double t() const { return t_; }
  const Eigen::Vector3d& p_W() const { return p_W_; }

  // scripted inputs
  std::vector<perception::LandingSite> sites;
  bool healthy = true;
  bool aligned = true;
  std::set<int> failing_sites;     // plans to these site ids fail
  bool launch_plan_fails = false;  // so does the plan back to launch
  // plans to these site ids fail on unseen space (LandingPlan::unseen), unless asked for from
  // over the site at least unseen_clear_height above it: what a look from there reveals
  std::set<int> unseen_sites;
  double unseen_clear_height = std::numeric_limits<double>::infinity();  // m
  std::vector<Eigen::Vector3d> plans_requested;  // every site the mission asked a plan for
  // beside these site ids the mapped surface drops away (1 m^2 of it below any height asked)
  std::set<int> edge_sites;

  // one mission cycle at the present time, then the kinematic vehicle moves to the next
  void Step() {
    msgs::StateEstimate estimate;
    estimate.t = t_;
    estimate.p_W = p_W_;
    estimate.healthy = healthy;
    MissionInput input;
    input.t = t_;
    input.estimate = estimate;
    input.estimator_aligned = aligned;
    input.sites = sites;
    input.control_mode = mode_;
    input.touchdown_time = touchdown_time_;
    MissionCommand command = mission_.Step(input);
    using Kind = MissionCommand::Kind;
    switch (command.kind) {
      case Kind::kKeep:
        break;
      case Kind::kHoldCurrent:
        reference_ = control::HoldSampler(p_W_, 0.0);
        mode_ = control::ControlMode::kHold;
        break;
      case Kind::kTrack:
        reference_ = command.reference;
        mode_ = control::ControlMode::kTrack;
        break;
      case Kind::kLand:
        reference_ = command.reference;
        land_site_W_ = command.site_W;
        mode_ = control::ControlMode::kLand;
        break;
      case Kind::kCutMotors:
        mode_ = control::ControlMode::kIdle;
        break;
    }
    t_ += kDt;
    if (mode_ == control::ControlMode::kIdle || mode_ == control::ControlMode::kLanded) return;
    if (reference_) p_W_ = reference_(t_).p_W;
    if (mode_ == control::ControlMode::kLand &&
        (p_W_.head<2>() - land_site_W_.head<2>()).norm() < 0.05 &&
        p_W_.z() - land_site_W_.z() < 0.3) {
      mode_ = control::ControlMode::kLanded;
      touchdown_time_ = t_;
    }
  }

  // steps until done() or t_end (s); true when done() became true
  bool RunUntil(double t_end, const std::function<bool()>& done) {
    while (t_ < t_end) {
      if (done()) return true;
      Step();
    }
    return done();
  }
  void RunFor(double seconds) {
    const double end = t_ + seconds;
    while (t_ < end - 1e-9) Step();
  }
  bool RunUntilState(double t_end, MissionState state) {
    return RunUntil(t_end, [&] { return mission_.state() == state; });
  }

 private:
  planning::LandingPlan Plan(const msgs::StateEstimate& state, const Eigen::Vector3d& site_W) {
    plans_requested.push_back(site_W);
    planning::LandingPlan plan;
    const bool to_launch = (site_W - launch_W_).norm() < 1e-9;
    for (const perception::LandingSite& s : sites) {
      if ((s.p_W - site_W).norm() < 1e-9 && failing_sites.count(s.id)) {
        plan.status = planning::LandingPlanStatus::kNoPath;
        plan.message = "scripted failure";
        return plan;
      }
      const bool over = (state.p_W.head<2>() - site_W.head<2>()).norm() < 1e-6 &&
                        state.p_W.z() - site_W.z() >= unseen_clear_height - 1e-6;
      if ((s.p_W - site_W).norm() < 1e-9 && unseen_sites.count(s.id) && !over) {
        plan.status = planning::LandingPlanStatus::kGoalInvalid;
        plan.unseen = true;
        plan.message = "scripted failure: unseen space round the hover point";
        return plan;
      }
    }
    if (to_launch && launch_plan_fails) {
      plan.status = planning::LandingPlanStatus::kGoalInvalid;
      plan.message = "scripted failure";
      return plan;
    }
    plan.status = planning::LandingPlanStatus::kSuccess;
    plan.hover_W = site_W + Eigen::Vector3d(0, 0, kHover);
    const Eigen::Vector3d touchdown = site_W + Eigen::Vector3d(0, 0, 0.25);
    const double approach = std::max(1.0, (plan.hover_W - state.p_W).norm() / 1.0);
    const double descent = (plan.hover_W - touchdown).norm() / 0.5;
    plan.trajectory = planning::PolynomialTrajectory(
        {Line(state.p_W, plan.hover_W, approach), Line(plan.hover_W, touchdown, descent)}, state.t);
    plan.descent_start_time = state.t + approach;
    plan.summary.trajectory_duration = approach + descent;
    return plan;
  }

  double AreaBelow(const Eigen::Vector3d& site_W) const {
    for (const perception::LandingSite& s : sites) {
      if ((s.p_W - site_W).norm() < 1e-9 && edge_sites.count(s.id)) return 1.0;
    }
    return 0.0;
  }

  Eigen::Vector3d launch_W_;
  double t_ = 0.0;
  Eigen::Vector3d p_W_;
  control::TrajectorySampler reference_;
  control::ControlMode mode_ = control::ControlMode::kIdle;
  Eigen::Vector3d land_site_W_ = Eigen::Vector3d::Zero();
  double touchdown_time_ = std::numeric_limits<double>::quiet_NaN();
  Mission mission_;
};

}  // namespace lander::mission::testing
