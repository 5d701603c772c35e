#include "autonomy/control/control_status.h"

namespace lander::control {

const char* ToString(ControlStatus status) {
  switch (status) {
    case ControlStatus::kOk:
      return "ok";
    case ControlStatus::kReferenceInfeasible:
      return "reference infeasible";
    case ControlStatus::kSolverFailed:
      return "solver failed";
    case ControlStatus::kInvalidInput:
      return "invalid input";
    case ControlStatus::kEstimateUnhealthy:
      return "estimate unhealthy";
  }
  return "unknown";
}

}  // namespace lander::control
