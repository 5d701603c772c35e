#include "autonomy/mission/mission_types.h"

namespace lander::mission {

const char* ToString(MissionState state) {
  switch (state) {
    case MissionState::kIdle:
      return "idle";
    case MissionState::kAligning:
      return "aligning";
    case MissionState::kTakeoff:
      return "takeoff";
    case MissionState::kSurvey:
      return "survey";
    case MissionState::kSelectSite:
      return "select_site";
    case MissionState::kApproach:
      return "approach";
    case MissionState::kLanding:
      return "landing";
    case MissionState::kLanded:
      return "landed";
    case MissionState::kHoldUnhealthy:
      return "hold_unhealthy";
    case MissionState::kReturnToLaunch:
      return "return_to_launch";
    case MissionState::kFailed:
      return "failed";
  }
  return "unknown";
}

const char* ToString(LandingTrigger trigger) {
  switch (trigger) {
    case LandingTrigger::kNone:
      return "none";
    case LandingTrigger::kPlanned:
      return "planned";
    case LandingTrigger::kLowBattery:
      return "low_battery";
    case LandingTrigger::kCommsLoss:
      return "comms_loss";
    case LandingTrigger::kUnhealthy:
      return "unhealthy";
    case LandingTrigger::kSurveyComplete:
      return "survey_complete";
  }
  return "unknown";
}

}  // namespace lander::mission
