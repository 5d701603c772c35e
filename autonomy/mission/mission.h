#pragma once

#include <Eigen/Core>
#include <deque>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "autonomy/control/position_controller.h"
#include "autonomy/control/trajectory_sampler.h"
#include "autonomy/mission/leg_path.h"
#include "autonomy/mission/mission_options.h"
#include "autonomy/mission/mission_types.h"
#include "autonomy/mission/site_selection.h"
#include "autonomy/msgs/battery_status.h"
#include "autonomy/msgs/link_status.h"
#include "autonomy/msgs/state_estimate.h"
#include "autonomy/perception/site_map.h"
#include "autonomy/planning/landing_planner.h"

namespace lander::mission {

// what the mission sees each cycle (no I/O: the caller gathers it)
struct MissionInput {
  double t = 0.0;                              // s, sim time of this cycle
  msgs::StateEstimate estimate;                // the on-board estimate
  bool estimator_aligned = false;              // the estimator's at-rest alignment is done
  std::vector<perception::LandingSite> sites;  // the sparse sites detected so far
  control::ControlMode control_mode = control::ControlMode::kIdle;   // after the last cycle
  double touchdown_time = std::numeric_limits<double>::quiet_NaN();  // s, once landed
};

// what the controller should do from this cycle on
struct MissionCommand {
  enum class Kind {
    kKeep,         // nothing new: keep flying the present command
    kHoldCurrent,  // hold the position and heading of the next estimate
    kTrack,        // follow reference
    kLand,         // follow reference and land on site_W
    kCutMotors,    // stop the rotors now
  };
  Kind kind = Kind::kKeep;
  control::TrajectorySampler reference;
  Eigen::Vector3d site_W = Eigen::Vector3d::Zero();  // m, for kLand: the ground point
};

// the services the mission calls; the on-board facade binds them to the planner on the map
struct MissionServices {
  // plans a landing from the estimate onto site_W (a ground point, m)
  std::function<planning::LandingPlan(const msgs::StateEstimate& state,
                                      const Eigen::Vector3d& site_W)>
      plan;
  // s, a plan arrives this long after it was asked for (RRT* and the minimum-snap solve on the
  // vehicle's computer). the vehicle holds its hover meanwhile, so the plan starts there, at
  // rest, and is flown from its beginning when it arrives. 0: at once
  double plan_latency = 0.0;
  // m, W z of the mapped surface round a designated structure: the lower quartile of the
  // surface on the ring between r_in and r_out (m, horizontal) about centre_W; NaN where the
  // map knows none. may be empty (the lowest site near the structure is taken instead)
  std::function<double(const Eigen::Vector3d& centre_W, double r_in, double r_out)> ground_height =
      nullptr;
  // m^2, of the mapped surface within radius (m, horizontal) of site_W, how much lies below z
  // (m, W): an edge beside the site drops away there. may be empty (no edge check)
  std::function<double(const Eigen::Vector3d& site_W, double radius, double z)> area_below =
      nullptr;
};

// the mission state machine: take off, survey, then on a landing signal choose a site, plan,
// fly and land; return to launch without a site. pure logic: inputs in, controller commands out,
// every decision logged with its reason.
class Mission {
 public:
  // throws std::invalid_argument on invalid options or a missing plan service. the launch
  // point is the vehicle's own: the ground under the estimate when the alignment finishes
  Mission(const MissionOptions& options, MissionServices services);

  void OnOperator(const OperatorCommand& command);
  void OnBattery(const msgs::BatteryStatus& battery);
  void OnLink(const msgs::LinkStatus& link);

  // one cycle at input.t; the command applies from now on
  MissionCommand Step(const MissionInput& input);

  MissionState state() const { return state_; }
  LandingTrigger trigger() const { return trigger_; }
  // the site being flown to (nullopt before a choice, and while returning to launch)
  std::optional<int> chosen_site_id() const { return chosen_site_id_; }
  // m, the ground point being landed on (a site, or the launch point); nullopt before
  std::optional<Eigen::Vector3d> target_W() const { return target_W_; }
  const std::vector<DecisionLogEntry>& decisions() const { return decisions_; }
  // m, the ground point the vehicle believes it started from; nullopt before the alignment
  std::optional<Eigen::Vector3d> launch_W() const { return launch_W_; }
  // a plan asked for and not yet delivered
  bool planning() const { return pending_.has_value(); }
  // the plan being flown, once there is one
  const std::optional<planning::LandingPlan>& plan() const { return plan_; }
  const LegPath& survey_path() const { return survey_; }
  double touchdown_time() const { return touchdown_time_; }  // s, NaN until landed
  const std::set<int>& tried_sites() const { return tried_; }
  int plan_attempts() const { return attempts_; }
  const MissionOptions& options() const { return options_; }

 private:
  void Transition(double t, MissionState to, const std::string& reason, int site_id = -1);
  void Note(double t, const std::string& reason, int site_id = -1);
  MissionCommand StepAligning(const MissionInput& in);
  MissionCommand StepTakeoff(const MissionInput& in);
  MissionCommand StepSurvey(const MissionInput& in);
  MissionCommand StepSelect(const MissionInput& in);
  MissionCommand StepFlight(const MissionInput& in);
  MissionCommand StepHoldUnhealthy(const MissionInput& in);
  MissionCommand StartSurvey(const MissionInput& in, const Eigen::Vector3d& from_W,
                             const std::string& why);
  MissionCommand EnterSelect(const MissionInput& in, const std::string& why);
  MissionCommand StartReturnToLaunch(const MissionInput& in, const std::string& why);
  // a plan that was asked for at request_t, as it arrives at in.t
  struct PendingPlan {
    double request_t = 0.0;  // s
    double ready_t = 0.0;    // s
    bool to_launch = false;  // the return to launch, else a site
    RankedSite site;         // a site's, with why it ranked first
    std::string why;         // the return to launch's reason
    planning::LandingPlan plan;
  };
  // the estimate to plan from: with a planner latency the vehicle holds where it is until the
  // plan arrives, so the plan starts there at rest
  msgs::StateEstimate PlanStart(const MissionInput& in) const;
  MissionCommand TakeSitePlan(const MissionInput& in, PendingPlan pending);
  // flies up and over a site whose plan failed on unseen space, to look at it (site_look_height)
  MissionCommand StartLook(const MissionInput& in, const RankedSite& site, const std::string& why);
  MissionCommand TakeLaunchPlan(const MissionInput& in, PendingPlan pending);
  // takes in the landing signals; true when a trigger is in force and a site can be tried
  bool CheckSignals(const MissionInput& in);
  void Raise(double t, LandingTrigger trigger, const std::string& why);
  std::vector<RankedSite> Rank(const MissionInput& in) const;
  // the lawn mower over the designated structure's circle, replacing what is left of the survey
  MissionCommand StartStructureSurvey(const MissionInput& in);
  // a drop beside the site (edge_clearance): it is never chosen
  bool AtAnEdge(const Eigen::Vector3d& site_W) const;
  // m, W z of the street round the designated structure (the map's, else the lowest site near)
  double StructureGround(const MissionInput& in) const;
  bool Flying() const;

  MissionOptions options_;
  std::optional<Eigen::Vector3d> launch_W_;  // m, set at the alignment
  MissionServices services_;
  std::optional<PendingPlan> pending_;

  MissionState state_ = MissionState::kIdle;
  LandingTrigger trigger_ = LandingTrigger::kNone;
  double first_t_ = std::numeric_limits<double>::quiet_NaN();

  LegPath takeoff_;
  LegPath survey_;
  std::vector<Leg> survey_legs_;  // the legs of survey_ (what is left of the lawn mower)
  bool survey_done_ = false;
  bool survey_end_noted_ = false;
  bool no_site_noted_ = false;

  // inputs of the landing signals
  std::deque<OperatorCommand> operator_commands_;
  std::optional<int> planned_site_id_;  // kLandAtSite
  Eigen::Vector3d planned_point_W_ = Eigen::Vector3d::Zero();
  // kLandOnStructure: the circle the structure stands in, and its survey
  std::optional<double> structure_radius_;  // m, about planned_point_W_
  bool structure_survey_pending_ = false;   // designated, its survey not begun
  bool structure_survey_active_ = false;    // its survey being flown
  double state_of_charge_ = 1.0;
  double battery_power_ = std::numeric_limits<double>::quiet_NaN();    // W, last report
  double link_down_since_ = std::numeric_limits<double>::quiet_NaN();  // s, NaN while connected
  double link_t_ = std::numeric_limits<double>::quiet_NaN();           // s, of the last report

  // unhealthy estimate
  bool unhealthy_handled_ = false;
  double unhealthy_since_ = 0.0;  // s
  bool descent_unhealthy_noted_ = false;

  // every site ever listed, by id (an id may vanish when clusters merge)
  std::map<int, Eigen::Vector3d> seen_sites_W_;
  std::set<int> tried_;
  struct FailedSite {
    Eigen::Vector3d p_W;  // m
    double radius = 0.0;  // m, the sites this close are not tried
  };
  std::vector<FailedSite> failed_;         // the sites whose plans failed
  std::vector<Eigen::Vector3d> looked_W_;  // m, the sites looked at from above
  LegPath look_;                           // the flight up and over the one being looked at
  double look_until_ = -std::numeric_limits<double>::infinity();  // s, its end plus the dwell
  int attempts_ = 0;
  std::optional<int> chosen_site_id_;
  std::optional<Eigen::Vector3d> target_W_;
  std::optional<planning::LandingPlan> plan_;
  LegPath fallback_;            // the straight-line return to launch when the planner fails
  double descent_start_ = 0.0;  // s, sim time the vertical descent of the flight begins
  double touchdown_time_ = std::numeric_limits<double>::quiet_NaN();

  std::vector<DecisionLogEntry> decisions_;
};

}  // namespace lander::mission
