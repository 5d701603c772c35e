// the position controller flying the MuJoCo vehicle on ground truth: tracking, wind, hover.
#include <gtest/gtest.h>

#include <cmath>

#include "autonomy/control/flatness.h"
#include "autonomy/control/position_controller.h"
#include "sim/simulator.h"
#include "tests/control/figure_eight.h"
#include "tests/control/sim_harness.h"

namespace lander::control::testing {
namespace {

struct TrackingResult {
  double rms = 0.0;                // m, position error against the reference
  double max_error = 0.0;          // m
  double max_setpoint_tilt = 0.0;  // rad
  double max_vehicle_tilt = 0.0;   // rad
  double mean_speed = 0.0;         // m/s, of the reference after its ramp
  int not_ok = 0;                  // cycles whose status was not kOk
};

// hover at the figure-eight's start, then fly it for two periods
TrackingResult FlyFigureEight(const sim::SimOptions& sim_options) {
  sim::Simulator sim(sim_options, sim::FlatWorld());
  PositionController controller(OptionsFor(sim_options));
  FigureEight eight;
  controller.Hold(eight.centre, 0.0);
  EXPECT_TRUE(Fly(sim, controller, 6.0));
  eight.t0 = sim.time();
  controller.Track(eight);

  TrackingResult r;
  double sum_squared = 0.0, speed_sum = 0.0;
  int n = 0, n_speed = 0;
  EXPECT_TRUE(Fly(
      sim, controller, eight.ramp + 2.0 * eight.Period(),
      [&](const sim::Simulator& s) {
        r.max_vehicle_tilt = std::max(r.max_vehicle_tilt, TiltOf(s.truth().q_W_B));
      },
      [&](const sim::Simulator& s, const msgs::AttitudeThrustSetpoint& setpoint) {
        const msgs::TrajectorySample ref = eight(s.truth().t);
        const double e = (s.truth().p_W - ref.p_W).norm();
        sum_squared += e * e;
        ++n;
        r.max_error = std::max(r.max_error, e);
        r.max_setpoint_tilt = std::max(r.max_setpoint_tilt, TiltOf(setpoint.q_W_B));
        if (controller.summary().status != ControlStatus::kOk) ++r.not_ok;
        if (s.truth().t > eight.t0 + eight.ramp) {
          speed_sum += ref.v_W.norm();
          ++n_speed;
        }
      }));
  r.rms = std::sqrt(sum_squared / n);
  r.mean_speed = speed_sum / n_speed;
  EXPECT_FALSE(sim.contacts().ever_crash_contact);
  return r;
}

TEST(ClosedLoop, TracksAFigureEightAtTwoMetresPerSecond) {
  sim::SimOptions options;
  options.start.p_W = Eigen::Vector3d(0, 0, 3);
  const TrackingResult r = FlyFigureEight(options);
  const double max_tilt = ControllerOptions{}.mpc.max_tilt;
  std::cout << "figure-eight at " << r.mean_speed << " m/s: rms " << r.rms << " m, max "
            << r.max_error << " m, tilt setpoint " << r.max_setpoint_tilt * 180 / M_PI
            << " deg, vehicle " << r.max_vehicle_tilt * 180 / M_PI << " deg\n";
  EXPECT_GE(r.mean_speed, 2.0);
  EXPECT_LE(r.rms, 0.15);
  EXPECT_LE(r.max_setpoint_tilt, max_tilt);
  EXPECT_LE(r.max_vehicle_tilt, max_tilt);
  EXPECT_EQ(r.not_ok, 0);
}

TEST(ClosedLoop, TracksAFigureEightInThreeMetrePerSecondWindWithGusts) {
  sim::SimOptions options;
  options.start.p_W = Eigen::Vector3d(0, 0, 3);
  options.seed = 7;
  options.wind.steady_W = Eigen::Vector3d(3.0, 0.0, 0.0);  // default gust intensity
  const TrackingResult r = FlyFigureEight(options);
  const double max_tilt = ControllerOptions{}.mpc.max_tilt;
  std::cout << "figure-eight in wind: rms " << r.rms << " m, max " << r.max_error
            << " m, tilt setpoint " << r.max_setpoint_tilt * 180 / M_PI << " deg, vehicle "
            << r.max_vehicle_tilt * 180 / M_PI << " deg\n";
  EXPECT_LE(r.rms, 0.3);
  EXPECT_LE(r.max_setpoint_tilt, max_tilt);
  EXPECT_LE(r.max_vehicle_tilt, max_tilt);
}

TEST(ClosedLoop, HoverHoldsPositionAndYaw) {
  sim::SimOptions options;
  options.start.p_W = Eigen::Vector3d(1, -2, 4);
  options.start.yaw = 0.3;
  sim::Simulator sim(options, sim::FlatWorld());
  PositionController controller(OptionsFor(options));
  const Eigen::Vector3d target(1, -2, 4.5);
  const double yaw = 1.0;
  controller.Hold(target, yaw);
  ASSERT_TRUE(Fly(sim, controller, 8.0));  // climb, turn and settle
  double max_error = 0.0, max_yaw_error = 0.0;
  ASSERT_TRUE(Fly(
      sim, controller, 10.0,
      [&](const sim::Simulator& s) {
        max_error = std::max(max_error, (s.truth().p_W - target).norm());
        max_yaw_error = std::max(max_yaw_error, std::abs(Yaw(s.truth().q_W_B) - yaw));
      },
      [](const sim::Simulator&, const msgs::AttitudeThrustSetpoint&) {}));
  std::cout << "hover: max position error " << max_error << " m, yaw error " << max_yaw_error
            << " rad\n";
  EXPECT_LE(max_error, 0.05);
  EXPECT_LE(max_yaw_error, 0.01);
  EXPECT_EQ(controller.mode(), ControlMode::kHold);
  EXPECT_EQ(controller.summary().status, ControlStatus::kOk);
}

TEST(ClosedLoop, HoldCurrentKeepsWhereTheVehicleIs) {
  sim::SimOptions options;
  options.start.p_W = Eigen::Vector3d(0, 0, 3);
  sim::Simulator sim(options, sim::FlatWorld());
  PositionController controller(OptionsFor(options));
  FigureEight eight;
  eight.t0 = 0.0;
  controller.Track(eight);
  ASSERT_TRUE(Fly(sim, controller, 6.0));
  controller.HoldCurrent();
  Eigen::Vector3d held = Eigen::Vector3d::Zero();
  ASSERT_TRUE(Fly(
      sim, controller, 0.02, [](const sim::Simulator&) {},
      [&](const sim::Simulator& s, const msgs::AttitudeThrustSetpoint&) { held = s.truth().p_W; }));
  ASSERT_TRUE(Fly(sim, controller, 8.0));
  // it was moving at about 2 m/s: it stops within a couple of metres and comes back
  EXPECT_LE((sim.truth().p_W - held).norm(), 0.05);
  EXPECT_LT(sim.truth().v_W.norm(), 0.05);
}

TEST(ClosedLoop, TooFastAReferenceIsReportedAndFlownWithinTheLimits) {
  sim::SimOptions options;
  options.start.p_W = Eigen::Vector3d(0, 0, 3);
  sim::Simulator sim(options, sim::FlatWorld());
  const ControllerOptions controller_options = OptionsFor(options);
  PositionController controller(controller_options);
  // east at 8 m/s from the start, over the 5 m/s limit
  controller.Track([](double t) {
    msgs::TrajectorySample s;
    s.t = t;
    s.p_W = Eigen::Vector3d(8.0 * t, 0, 3);
    s.v_W = Eigen::Vector3d(8.0, 0, 0);
    return s;
  });
  int infeasible = 0, cycles = 0;
  double max_tilt = 0.0, max_speed = 0.0;
  ASSERT_TRUE(Fly(
      sim, controller, 6.0,
      [&](const sim::Simulator& s) {
        max_tilt = std::max(max_tilt, TiltOf(s.truth().q_W_B));
        max_speed = std::max(max_speed, s.truth().v_W.head<2>().norm());
      },
      [&](const sim::Simulator&, const msgs::AttitudeThrustSetpoint&) {
        ++cycles;
        if (controller.summary().status == ControlStatus::kReferenceInfeasible) ++infeasible;
      }));
  std::cout << "8 m/s reference: max speed " << max_speed << " m/s, max tilt "
            << max_tilt * 180 / M_PI << " deg\n";
  EXPECT_EQ(infeasible, cycles);
  EXPECT_NE(controller.summary().message.find("max_horizontal_speed"), std::string::npos);
  EXPECT_LE(max_tilt, controller_options.mpc.max_tilt);
  // the bound is on the model's velocity on its 0.05 s grid; the vehicle stays within 1%
  EXPECT_LE(max_speed, 1.01 * controller_options.mpc.max_horizontal_speed);
  EXPECT_GE(max_speed, 0.95 * controller_options.mpc.max_horizontal_speed);
}

}  // namespace
}  // namespace lander::control::testing
