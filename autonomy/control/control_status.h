#pragma once

#include <string_view>

namespace lander::control {

// what a control cycle achieved. anything but kOk still comes with a setpoint that respects
// the limits (see PositionController::Update for what is flown in each case).
enum class ControlStatus {
  kOk,
  kReferenceInfeasible,  // the reference leaves the speed, acceleration or tilt limits
  kSolverFailed,         // nlopt gave no feasible plan; the previous plan is flown
  kInvalidInput,         // a non-finite state, reference or time
  kEstimateUnhealthy,    // the estimator flags itself unhealthy; control goes on regardless
};

const char* ToString(ControlStatus status);

}  // namespace lander::control
