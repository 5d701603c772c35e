#pragma once

#include <Eigen/Core>
#include <string>

namespace lander::mission {

// the mission's states, in the order a normal flight passes them
enum class MissionState {
  kIdle,            // on the ground, before the first Step
  kAligning,        // on the ground, waiting for the estimator's at-rest alignment
  kTakeoff,         // climbing straight up to the takeoff altitude
  kSurvey,          // flying the lawn-mower path with detection and mapping running
  kSelectSite,      // a landing signal came: choosing a site and planning to it (holding, or
                    // flying up to look at a site whose plan failed on unseen space)
  kApproach,        // flying the planned trajectory to the hover point above the site
  kLanding,         // the vertical descent, final descent and touchdown
  kLanded,          // touched down, motors cut
  kHoldUnhealthy,   // the estimate went unhealthy: hovering before landing at the best site
  kReturnToLaunch,  // no site: flying back to the launch point to land there
  kFailed,          // no way forward (see the last decision's reason); motors held as they are
};
const char* ToString(MissionState state);

// why the vehicle is landing (the paper's landing signals, plus the mission's own reasons)
enum class LandingTrigger {
  kNone,
  kPlanned,         // the operator picked a site (by id or by a point)
  kLowBattery,      // state of charge below the threshold: the site cheapest to reach
  kCommsLoss,       // link down longer than the timeout: the site closest to the remote station
  kUnhealthy,       // the estimate went unhealthy: the best site reachable (additive)
  kSurveyComplete,  // the survey ended and options ask to land then: the best site (additive)
};
const char* ToString(LandingTrigger trigger);

// the planned landing signal, from the remote station
struct OperatorCommand {
  enum Kind {
    kLandAtSite,     // land at the site with id site_id
    kLandNearPoint,  // land at the listed site nearest point_W (horizontally)
    // land on the structure the operator points at: it stands within radius of point_W (what an
    // operator knows of it: a centre and a size, never its outline). the vehicle surveys that
    // circle, then lands on the structure's top
    kLandOnStructure,
  };
  double t = 0.0;  // s, sim time the command was sent
  Kind kind = kLandAtSite;
  int site_id = 0;                                    // for kLandAtSite
  Eigen::Vector3d point_W = Eigen::Vector3d::Zero();  // m, for kLandNearPoint, kLandOnStructure
  double radius = 0.0;                                // m, for kLandOnStructure, > 0
};

// one decision of the mission: a state change, or a choice made within a state (from == to)
struct DecisionLogEntry {
  double t = 0.0;  // s, sim time of the decision
  MissionState from = MissionState::kIdle;
  MissionState to = MissionState::kIdle;
  std::string reason;
  LandingTrigger trigger = LandingTrigger::kNone;  // the trigger in force at the time
  int site_id = -1;                                // the site concerned, -1 for none
};

}  // namespace lander::mission
