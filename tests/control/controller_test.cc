// the stateful wrapper without the simulator: modes, statuses, and what it flies in each.
#include <gtest/gtest.h>

#include <cmath>

#include "autonomy/control/flatness.h"
#include "autonomy/control/position_controller.h"

namespace lander::control {
namespace {

using Mode = msgs::AttitudeThrustSetpoint::Mode;

msgs::StateEstimate At(double t, const Eigen::Vector3d& p_W) {
  msgs::StateEstimate e;
  e.t = t;
  e.p_W = p_W;
  return e;
}

TEST(PositionController, IdleUntilCommandedAndAfterCutMotors) {
  PositionController controller{ControllerOptions{}};
  EXPECT_EQ(controller.Update(At(0.0, Eigen::Vector3d(0, 0, 3))).mode, Mode::kMotorsOff);
  EXPECT_EQ(controller.mode(), ControlMode::kIdle);
  controller.Hold(Eigen::Vector3d(0, 0, 3), 0.0);
  const msgs::AttitudeThrustSetpoint hover = controller.Update(At(0.02, Eigen::Vector3d(0, 0, 3)));
  EXPECT_EQ(hover.mode, Mode::kAttitude);
  EXPECT_NEAR(hover.thrust, 2.4 * 9.81, 1e-4);  // on the reference, at rest: the weight
  controller.CutMotors();
  EXPECT_EQ(controller.Update(At(0.04, Eigen::Vector3d(0, 0, 3))).mode, Mode::kMotorsOff);
}

TEST(PositionController, HoldsYawOnDemand) {
  PositionController controller{ControllerOptions{}};
  controller.Hold(Eigen::Vector3d(0, 0, 3), 2.0);
  const msgs::AttitudeThrustSetpoint s = controller.Update(At(0.0, Eigen::Vector3d(0, 0, 3)));
  EXPECT_NEAR(Yaw(s.q_W_B), 2.0, 1e-9);
  EXPECT_NEAR(Tilt(s.q_W_B), 0.0, 1e-6);
}

TEST(PositionController, NonFiniteEstimateIsInvalidInputAndFliesLevel) {
  PositionController controller{ControllerOptions{}};
  controller.Hold(Eigen::Vector3d(0, 0, 3), 0.5);
  controller.Update(At(0.0, Eigen::Vector3d(0, 0, 3)));
  const msgs::AttitudeThrustSetpoint s = controller.Update(At(0.02, Eigen::Vector3d(NAN, 0, 3)));
  EXPECT_EQ(controller.summary().status, ControlStatus::kInvalidInput);
  EXPECT_EQ(s.mode, Mode::kAttitude);
  EXPECT_NEAR(Tilt(s.q_W_B), 0.0, 1e-12);
  EXPECT_NEAR(Yaw(s.q_W_B), 0.5, 1e-9);
  EXPECT_TRUE(std::isfinite(s.thrust));
}

TEST(PositionController, UnhealthyEstimateIsReportedWhileStillFlying) {
  PositionController controller{ControllerOptions{}};
  controller.Hold(Eigen::Vector3d(0, 0, 3), 0.0);
  msgs::StateEstimate e = At(0.0, Eigen::Vector3d(0, 0, 3));
  e.healthy = false;
  EXPECT_EQ(controller.Update(e).mode, Mode::kAttitude);
  EXPECT_EQ(controller.summary().status, ControlStatus::kEstimateUnhealthy);
}

TEST(PositionController, InfeasibleReferenceIsReportedAndTheTiltLimitHolds) {
  const ControllerOptions options;
  PositionController controller{options};
  // a 10 m jump with 6 m/s^2 sideways in the reference
  controller.Track([](double t) {
    msgs::TrajectorySample s;
    s.t = t;
    s.p_W = Eigen::Vector3d(10, 0, 3);
    s.a_W = Eigen::Vector3d(0, 6, 0);
    return s;
  });
  const msgs::AttitudeThrustSetpoint s = controller.Update(At(0.0, Eigen::Vector3d(0, 0, 3)));
  EXPECT_EQ(controller.summary().status, ControlStatus::kReferenceInfeasible);
  EXPECT_NE(controller.summary().message.find("max_horizontal_acceleration"), std::string::npos)
      << controller.summary().message;
  EXPECT_EQ(s.mode, Mode::kAttitude);
  EXPECT_LE(Tilt(s.q_W_B), options.mpc.max_tilt);
  // it does lean toward the target, as hard as the acceleration limit lets it
  EXPECT_GT(controller.summary().command_W.head<2>().norm(),
            0.9 * options.mpc.max_horizontal_acceleration);
}

TEST(PositionController, SummaryCarriesTheSolve) {
  PositionController controller{ControllerOptions{}};
  controller.Hold(Eigen::Vector3d(1, 0, 3), 0.0);
  controller.Update(At(0.0, Eigen::Vector3d(0, 0, 3)));
  const ControllerSummary& s = controller.summary();
  EXPECT_EQ(s.status, ControlStatus::kOk);
  EXPECT_EQ(s.mode, ControlMode::kHold);
  EXPECT_GE(s.mpc.iterations, 1);
  EXPECT_GE(s.mpc.rounds, 1);
  EXPECT_GT(s.mpc.cost, 0.0);
  EXPECT_GT(s.command_W.x(), 0.0);  // toward the held point
  EXPECT_EQ(controller.plan().commands_W.size(), ControllerOptions{}.mpc.block_lengths.size());
}

}  // namespace
}  // namespace lander::control
