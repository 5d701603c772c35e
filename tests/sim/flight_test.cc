// closed-loop physical properties of the simulated vehicle over a flat world.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <vector>

#include "app/fly/demo_pilot.h"
#include "sim/simulator.h"

namespace lander::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

// roll and pitch of the z-y-x euler sequence (rad)
double Roll(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d R = q.toRotationMatrix();
  return std::atan2(R(2, 1), R(2, 2));
}
double Pitch(const Eigen::Quaterniond& q) {
  return std::asin(std::clamp(-q.toRotationMatrix()(2, 0), -1.0, 1.0));
}
double Yaw(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d R = q.toRotationMatrix();
  return std::atan2(R(1, 0), R(0, 0));
}

// prints a measured figure, so a test run shows how far inside its bound each property is
void Report(const char* what, double value, const char* unit) {
  std::printf("  measured %s: %.4g %s\n", what, value, unit);
}

SimOptions InAir(double height) {
  SimOptions options;
  options.start.p_W = Eigen::Vector3d(0, 0, height);
  return options;
}

msgs::AttitudeThrustSetpoint Attitude(const Eigen::Quaterniond& q, double thrust) {
  msgs::AttitudeThrustSetpoint setpoint;
  setpoint.mode = msgs::AttitudeThrustSetpoint::Mode::kAttitude;
  setpoint.q_W_B = q;
  setpoint.thrust = thrust;
  return setpoint;
}

// runs the simulator for the given seconds, calling observe(sim) after every step
template <typename Observe>
void RunFor(Simulator& sim, double seconds, Observe observe) {
  const int64_t steps = std::llround(seconds / sim.timestep());
  for (int64_t k = 0; k < steps; ++k) {
    sim.Step();
    ASSERT_EQ(sim.status(), SimStatus::kOk);
    observe(sim);
  }
}

TEST(Flight, HoverAtThreeMetresHoldsAltitudeAndPosition) {
  SimOptions options;
  Simulator sim(options, FlatWorld());
  fly::DemoPilot pilot(fly::DemoPilotOptions{}, options.vehicle.mass, {Eigen::Vector3d(0, 0, 3)},
                       0.0);
  auto fly = [&](Simulator& s) { s.SetSetpoint(pilot.Update(s.timestep(), s.truth())); };
  RunFor(sim, 10.0, fly);  // take off and settle
  double max_altitude_error = 0.0, max_horizontal_error = 0.0;
  RunFor(sim, 10.0, [&](Simulator& s) {
    fly(s);
    max_altitude_error = std::max(max_altitude_error, std::abs(s.truth().p_W.z() - 3.0));
    max_horizontal_error = std::max(max_horizontal_error, s.truth().p_W.head<2>().norm());
  });
  Report("max altitude error", max_altitude_error, "m");
  Report("max horizontal error", max_horizontal_error, "m");
  EXPECT_LE(max_altitude_error, 0.05);
  EXPECT_LE(max_horizontal_error, 0.1);
  EXPECT_FALSE(sim.contacts().ever_crash_contact);
}

TEST(Flight, TenDegreeRollStepSettlesWithinHalfASecond) {
  const SimOptions options = InAir(30.0);
  Simulator sim(options, FlatWorld());
  const double weight = options.vehicle.mass * kGravity;
  sim.SetSetpoint(Attitude(Eigen::Quaterniond::Identity(), weight));
  RunFor(sim, 1.0, [](Simulator&) {});

  const double step = 10.0 * kDeg;
  sim.SetSetpoint(Attitude(Eigen::Quaterniond(Eigen::AngleAxisd(step, Eigen::Vector3d::UnitX())),
                           weight / std::cos(step)));
  // the response is measured from the roll held before the step: the autopilot levels on its
  // own accelerometer, whose turn-on bias (0.02 m/s^2 1-sigma) tilts what it holds as level by
  // up to a few tenths of a degree. that offset is its estimate's (reported below), not the loop's
  const double roll_held = Roll(sim.truth().q_W_B);
  Report("roll held as level before the step", roll_held / kDeg, "deg");
  const double t0 = sim.time();
  double peak = 0.0, worst_after_settling = 0.0;
  RunFor(sim, 1.5, [&](Simulator& s) {
    const double roll = Roll(s.truth().q_W_B) - roll_held;
    peak = std::max(peak, roll);
    if (s.truth().t - t0 >= 0.5)
      worst_after_settling = std::max(worst_after_settling, std::abs(roll - step));
  });
  Report("roll overshoot", (peak / step - 1.0) * 100.0, "%");
  Report("worst roll error from 0.5 s on", worst_after_settling / kDeg, "deg");
  Report("autopilot attitude error, rms", sim.autopilot_attitude_error().RmsDeg(), "deg");
  Report("autopilot attitude error, max", sim.autopilot_attitude_error().MaxDeg(), "deg");
  EXPECT_LT(peak, 1.2 * step) << "overshoot " << (peak / step - 1.0) * 100 << "%";
  // settled: inside a 5% band of the step from 0.5 s on
  EXPECT_LE(worst_after_settling, 0.05 * step) << worst_after_settling / kDeg << " deg";
}

TEST(Flight, NinetyDegreeYawCouplesLessThanOneDegreeIntoRollAndPitch) {
  const SimOptions options = InAir(30.0);
  Simulator sim(options, FlatWorld());
  const double weight = options.vehicle.mass * kGravity;
  sim.SetSetpoint(Attitude(Eigen::Quaterniond::Identity(), weight));
  RunFor(sim, 1.0, [](Simulator&) {});

  sim.SetSetpoint(
      Attitude(Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ())), weight));
  double max_tilt = 0.0;
  RunFor(sim, 4.0, [&](Simulator& s) {
    const Eigen::Quaterniond& q = s.truth().q_W_B;
    max_tilt = std::max({max_tilt, std::abs(Roll(q)), std::abs(Pitch(q))});
  });
  Report("roll/pitch during the 90 deg yaw", max_tilt / kDeg, "deg");
  EXPECT_LT(max_tilt, 1.0 * kDeg) << max_tilt / kDeg << " deg";
  EXPECT_NEAR(Yaw(sim.truth().q_W_B), M_PI / 2, 1.0 * kDeg);  // and it did turn
}

TEST(Flight, NinetyDegreeYawFromATiltedAttitudeKeepsTheThrustAxis) {
  // a yaw about the body axis while tilted 8 degrees: a controller that mixes yaw error into
  // roll and pitch would swing the thrust axis away from where it points
  const SimOptions options = InAir(60.0);
  Simulator sim(options, FlatWorld());
  const double weight = options.vehicle.mass * kGravity;
  const Eigen::Quaterniond tilted(
      Eigen::AngleAxisd(8.0 * kDeg, Eigen::Vector3d(1, 1, 0).normalized()));
  sim.SetSetpoint(Attitude(tilted, weight));
  RunFor(sim, 1.0, [](Simulator&) {});
  const Eigen::Vector3d z_B_held = tilted * Eigen::Vector3d::UnitZ();
  const Eigen::Quaterniond yawed = tilted * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());
  sim.SetSetpoint(Attitude(yawed, weight));
  double max_deviation = 0.0;
  RunFor(sim, 4.0, [&](Simulator& s) {
    const Eigen::Vector3d z_B = s.truth().q_W_B * Eigen::Vector3d::UnitZ();
    max_deviation = std::max(max_deviation, std::acos(std::clamp(z_B.dot(z_B_held), -1.0, 1.0)));
  });
  Report("thrust-axis swing during the 90 deg yaw", max_deviation / kDeg, "deg");
  EXPECT_LT(max_deviation, 1.0 * kDeg);
  EXPECT_LT(sim.truth().q_W_B.angularDistance(yawed), 1.0 * kDeg);  // and it did turn
}

TEST(Flight, BodyRateSetpointIsTracked) {
  const SimOptions options = InAir(30.0);
  Simulator sim(options, FlatWorld());
  const double weight = options.vehicle.mass * kGravity;
  sim.SetSetpoint(Attitude(Eigen::Quaterniond::Identity(), weight));
  RunFor(sim, 1.0, [](Simulator&) {});
  msgs::AttitudeThrustSetpoint rates;
  rates.mode = msgs::AttitudeThrustSetpoint::Mode::kBodyRates;
  rates.body_rates_B = Eigen::Vector3d(0.0, 0.0, 1.0);  // a pure yaw rate of 1 rad/s
  rates.thrust = weight;
  sim.SetSetpoint(rates);
  RunFor(sim, 2.0, [](Simulator&) {});
  EXPECT_NEAR(sim.truth().omega_B.z(), 1.0, 0.02);
  EXPECT_LT(sim.truth().omega_B.head<2>().norm(), 0.02);
}

TEST(Flight, WithMotorsOffItFallsAtG) {
  SimOptions options = InAir(50.0);
  options.vehicle.drag_linear = 0.0;  // a vacuum: gravity alone
  options.vehicle.drag_quadratic = 0.0;
  Simulator sim(options, FlatWorld());
  RunFor(sim, 0.1, [](Simulator&) {});
  const double t0 = sim.truth().t;
  const double v0 = sim.truth().v_W.z();
  RunFor(sim, 1.0, [](Simulator&) {});
  const double acceleration = (sim.truth().v_W.z() - v0) / (sim.truth().t - t0);
  Report("free-fall acceleration", -acceleration, "m/s^2");
  EXPECT_NEAR(-acceleration, kGravity, 0.01 * kGravity);
  EXPECT_TRUE(sim.truth().v_W.head<2>().isZero(1e-9));
}

TEST(Flight, FreeFallImuReadsNoSpecificForce) {
  SimOptions options = InAir(50.0);
  options.vehicle.drag_linear = 0.0;
  options.vehicle.drag_quadratic = 0.0;
  options.imu.accel_bias_initial_sigma = 0.0;
  options.imu.accel_bias_random_walk = 0.0;
  Simulator sim(options, FlatWorld());
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (int k = 0; k < 500; ++k) {
    const StepEvents events = sim.Step();
    if (events.imu) {
      sum += events.imu->specific_force_B;
      ++n;
    }
  }
  const double sigma = ImuModel(options.imu, 0).AccelNoiseSigma();
  EXPECT_LT((sum / n).norm(), 5.0 * sigma / std::sqrt(n));
}

TEST(Flight, LandingAtHalfAMetrePerSecondRestsOnFourFeet) {
  SimOptions options = InAir(1.75);  // body origin about 2 m up
  Simulator sim(options, FlatWorld());
  fly::DemoPilotOptions descent;
  descent.cruise_speed = 0.5;
  // a target below the ground keeps the reference descending at 0.5 m/s until touchdown
  fly::DemoPilot pilot(descent, options.vehicle.mass,
                       {Eigen::Vector3d(0, 0, 2.0), Eigen::Vector3d(0, 0, -1.0)}, 0.0);
  bool motors_cut = false;
  RunFor(sim, 12.0, [&](Simulator& s) {
    if (s.contacts().touchdown_count > 0) motors_cut = true;
    msgs::AttitudeThrustSetpoint off;  // default: motors off
    s.SetSetpoint(motors_cut ? off : pilot.Update(s.timestep(), s.truth()));
  });
  const ContactReport& contacts = sim.contacts();
  ASSERT_GE(contacts.touchdown_count, 1);
  Report("impact speed", -contacts.impact_velocity_W.z(), "m/s");
  EXPECT_NEAR(-contacts.impact_velocity_W.z(), 0.5, 0.1);
  EXPECT_EQ(contacts.FeetInContact(), 4);
  EXPECT_FALSE(contacts.ever_crash_contact) << contacts.first_crash_part;
  EXPECT_FALSE(contacts.ever_leg_contact);
  EXPECT_LT(sim.truth().v_W.norm(), 0.01);  // at rest
  const double tilt = std::acos((sim.truth().q_W_B * Eigen::Vector3d::UnitZ()).z());
  EXPECT_LT(tilt, 0.5 * kDeg);
}

TEST(Flight, ImuAtRestReadsGravityOnBodyZ) {
  SimOptions options;  // on the ground, motors off
  options.imu.accel_bias_initial_sigma = 0.0;
  options.imu.accel_bias_random_walk = 0.0;
  options.imu.gyro_bias_initial_sigma = 0.0;
  options.imu.gyro_bias_random_walk = 0.0;
  Simulator sim(options, FlatWorld());
  RunFor(sim, 1.0, [](Simulator&) {});  // settle onto the feet
  std::vector<Eigen::Vector3d> f, w;
  for (int k = 0; k < 500 * 20; ++k) {
    const StepEvents events = sim.Step();
    if (events.imu) {
      f.push_back(events.imu->specific_force_B);
      w.push_back(events.imu->angular_rate_B);
    }
  }
  const ImuModel model(options.imu, 0);
  auto mean_and_sigma = [](const std::vector<Eigen::Vector3d>& x) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& s : x) mean += s;
    mean /= x.size();
    Eigen::Vector3d var = Eigen::Vector3d::Zero();
    for (const auto& s : x) var += (s - mean).cwiseAbs2();
    return std::pair(mean, (var / (x.size() - 1)).cwiseSqrt().eval());
  };
  const auto [f_mean, f_sigma] = mean_and_sigma(f);
  const auto [w_mean, w_sigma] = mean_and_sigma(w);
  const double n = f.size();
  Report("mean specific force z", f_mean.z(), "m/s^2");
  Report("accel noise sigma x / option", f_sigma.x() / model.AccelNoiseSigma(), "");
  Report("gyro noise sigma x / option", w_sigma.x() / model.GyroNoiseSigma(), "");
  EXPECT_NEAR(f_mean.z(), kGravity, 4.0 * model.AccelNoiseSigma() / std::sqrt(n));
  EXPECT_NEAR(f_mean.head<2>().norm(), 0.0, 6.0 * model.AccelNoiseSigma() / std::sqrt(n));
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(f_sigma[i], model.AccelNoiseSigma(), 0.1 * model.AccelNoiseSigma()) << i;
    EXPECT_NEAR(w_sigma[i], model.GyroNoiseSigma(), 0.1 * model.GyroNoiseSigma()) << i;
  }
  EXPECT_LT(w_mean.norm(), 6.0 * model.GyroNoiseSigma() / std::sqrt(n));
}

TEST(Flight, StereoSitesAreADownwardPairWithTheConfiguredBaseline) {
  SimOptions options;
  Simulator sim(options, FlatWorld());
  const mjModel* m = sim.model();
  const mjData* d = sim.data();
  const int left = RequireId(m, mjOBJ_SITE, mjcf_names::kStereoLeft);
  const int right = RequireId(m, mjOBJ_SITE, mjcf_names::kStereoRight);
  const Eigen::Map<const Eigen::Vector3d> p_left(d->site_xpos + 3 * left);
  const Eigen::Map<const Eigen::Vector3d> p_right(d->site_xpos + 3 * right);
  EXPECT_NEAR((p_right - p_left).norm(), options.camera.baseline, 1e-12);
  // site frames are the optical frame: z_C down, and the right camera at +x_C of the left
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_W_C(d->site_xmat +
                                                                             9 * left);
  EXPECT_TRUE(R_W_C.col(2).isApprox(-Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_TRUE(((p_right - p_left).normalized()).isApprox(R_W_C.col(0), 1e-12));
}

}  // namespace
}  // namespace lander::sim
