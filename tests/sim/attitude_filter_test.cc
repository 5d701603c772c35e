// the autopilot's attitude filter on synthetic imu and compass streams of known truth.
#include "sim/attitude_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sim/sensors/imu_model.h"
#include "sim/sensors/mag_model.h"
#include "sim/vehicle_options.h"

namespace lander::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kRate = 500.0;  // Hz, the autopilot's imu

void Report(const char* what, double value, const char* unit) {
  std::printf("  measured %s: %.4g %s\n", what, value, unit);
}

double Heading(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d x = q * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

// a vehicle turning at a constant body rate, with its imu and compass; the filter is aligned at
// rest on the same sensors first, as the simulator does before flight
struct Rig {
  ImuOptions imu_options;
  MagOptions mag_options;
  AttitudeFilterOptions filter_options;
  Eigen::Quaterniond q_W_B = Eigen::Quaterniond::Identity();
  double t = 0.0;

  explicit Rig(const Eigen::Quaterniond& start) : q_W_B(start) { imu_options.rate = kRate; }

  // aligns on preflight_time at rest, then runs `seconds` at body rate omega_B; returns the
  // largest attitude error after `settle` seconds of the run
  double Run(AttitudeFilter& filter, ImuModel& imu, MagModel& mag, double seconds,
             const Eigen::Vector3d& omega_B, double settle = 0.0) {
    const Eigen::Vector3d g_up(0.0, 0.0, kGravity);
    Eigen::Vector3d f = Eigen::Vector3d::Zero(), w = Eigen::Vector3d::Zero();
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    const int n = static_cast<int>(filter_options.preflight_time * kRate);
    for (int k = 0; k < n; ++k) {
      const msgs::ImuSample s = imu.Measure(-filter_options.preflight_time + k / kRate,
                                            q_W_B.inverse() * g_up, Eigen::Vector3d::Zero());
      f += s.specific_force_B;
      w += s.angular_rate_B;
      m += mag.Measure(s.t, q_W_B).field_B;
    }
    filter.Align(0.0, f / n, w / n, m / n);
    double worst = 0.0;
    const int steps = static_cast<int>(seconds * kRate);
    for (int k = 1; k <= steps; ++k) {
      // rotation at a constant body rate; at rest the specific force is up (no acceleration)
      q_W_B = (q_W_B *
               Eigen::Quaterniond(Eigen::AngleAxisd(omega_B.norm() / kRate, omega_B.normalized())))
                  .normalized();
      t = k / kRate;
      filter.Update(imu.Measure(t, q_W_B.inverse() * g_up, omega_B));
      if (k % 50 == 0) filter.OnMag(mag.Measure(t, q_W_B));  // 10 Hz
      if (t >= settle) worst = std::max(worst, filter.q_W_B().angularDistance(q_W_B));
    }
    return worst;
  }
};

TEST(AttitudeFilter, DefaultOptionsAreValidAndBadOnesAreNamed) {
  EXPECT_EQ(AttitudeFilterOptions{}.Validate(), "");
  AttitudeFilterOptions o;
  o.accel_gain = -1.0;
  EXPECT_NE(o.Validate().find("accel_gain"), std::string::npos);
  o = AttitudeFilterOptions{};
  o.preflight_time = 0.0;
  EXPECT_NE(o.Validate().find("preflight_time"), std::string::npos);
  o = AttitudeFilterOptions{};
  o.mag_gain = std::nan("");
  EXPECT_NE(o.Validate().find("mag_gain"), std::string::npos);
  EXPECT_THROW(AttitudeFilter{o}, std::invalid_argument);
}

// levelled by the accelerometer, so no better than its bias: atan(b / g) is the floor. the
// heading is the compass's, seen through that tilt (tilt errors leak into the heading by the
// field's inclination: tan 64 deg = 2)
TEST(AttitudeFilter, AlignedAtRestItIsLevelToTheAccelerometerBiasAndHeadedByTheCompass) {
  const Eigen::Quaterniond start(Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitZ()));
  for (uint64_t seed = 11; seed < 16; ++seed) {
    Rig rig(start);
    ImuModel imu(rig.imu_options, seed, "autopilot.imu");
    MagModel mag(rig.mag_options, seed);
    AttitudeFilter filter(rig.filter_options);
    rig.Run(filter, imu, mag, 0.0, Eigen::Vector3d::Zero());
    const Eigen::Vector3d up_true = rig.q_W_B.inverse() * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d up_estimated = filter.q_W_B().inverse() * Eigen::Vector3d::UnitZ();
    const double tilt_error = std::acos(std::clamp(up_true.dot(up_estimated), -1.0, 1.0));
    const double bias_floor = imu.accel_bias().head<2>().norm() / kGravity;
    const double heading_error =
        std::remainder(Heading(filter.q_W_B()) - Heading(rig.q_W_B), 2 * M_PI);
    Report("tilt error after the alignment", tilt_error / kDeg, "deg");
    Report("  accelerometer-bias floor atan(|b_xy| / g)", bias_floor / kDeg, "deg");
    Report("  heading error", heading_error / kDeg, "deg");
    EXPECT_NEAR(tilt_error, bias_floor, 0.03 * kDeg);
    EXPECT_LE(std::abs(heading_error), 3.0 * tilt_error + 0.3 * kDeg);
    // the gyro bias calibrated at rest: the mean of preflight_time of white noise
    const double sigma =
        rig.imu_options.gyro_noise_density / std::sqrt(rig.filter_options.preflight_time);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(filter.gyro_bias()[i], imu.gyro_bias()[i], 4.0 * sigma);
  }
}

// left at rest for four minutes with a wandering gyro bias (its random walk), the filter stays
// within a degree of level (the accelerometer holds it, the integral term follows the bias) and
// two of heading (the compass holds it; a tilt error leaks into the heading twice over at the
// field's 64 deg inclination)
TEST(AttitudeFilter, AtRestForFourMinutesItStaysWithinADegree) {
  double worst = 0.0;
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    Rig rig(Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ())));
    ImuModel imu(rig.imu_options, seed, "autopilot.imu");
    MagModel mag(rig.mag_options, seed);
    AttitudeFilter filter(rig.filter_options);
    worst = std::max(worst, rig.Run(filter, imu, mag, 240.0, Eigen::Vector3d::Zero()));
    const Eigen::Vector3d up = filter.q_W_B().inverse() * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d up_true = rig.q_W_B.inverse() * Eigen::Vector3d::UnitZ();
    EXPECT_LE(std::acos(std::clamp(up.dot(up_true), -1.0, 1.0)), 1.0 * kDeg);
  }
  Report("largest attitude error at rest over 4 min, 4 seeds", worst / kDeg, "deg");
  EXPECT_LE(worst, 2.0 * kDeg);
}

TEST(AttitudeFilter, FollowsATurnOnTheGyroAndHoldsTheCompassHeadingWithItsError) {
  // rolled 5 deg: the compass is read through the tilt
  Rig rig(Eigen::Quaterniond(Eigen::AngleAxisd(5.0 * kDeg, Eigen::Vector3d::UnitX())));
  rig.mag_options.heading_error_deg = 4.0;  // the compass is off by 4 deg: so is the autopilot
  ImuModel imu(rig.imu_options, 12, "autopilot.imu");
  MagModel mag(rig.mag_options, 12);
  AttitudeFilter filter(rig.filter_options);
  // a turn about the body's z at 0.3 rad/s: the gyro carries the attitude through it
  const double worst = rig.Run(filter, imu, mag, 20.0, Eigen::Vector3d(0.0, 0.0, 0.3), 10.0);
  const double heading_error =
      std::remainder(Heading(filter.q_W_B()) - Heading(rig.q_W_B), 2 * M_PI);
  Report("heading error with a 4 deg compass error", heading_error / kDeg, "deg");
  Report("largest attitude error in the turn's last 10 s", worst / kDeg, "deg");
  EXPECT_NEAR(heading_error, 4.0 * kDeg, 1.0 * kDeg);
  EXPECT_LE(worst, 5.0 * kDeg);
}

TEST(AttitudeFilter, LearnsAGyroBiasTheCalibrationMissed) {
  Rig rig(Eigen::Quaterniond::Identity());
  // a perfect calibration and no random walk: the step below is all there is to learn
  rig.imu_options.gyro_bias_random_walk = 0.0;
  rig.imu_options.accel_bias_initial_sigma = 0.0;
  rig.imu_options.accel_bias_random_walk = 0.0;
  ImuModel imu(rig.imu_options, 13, "autopilot.imu");
  MagModel mag(rig.mag_options, 13);
  AttitudeFilter filter(rig.filter_options);
  rig.Run(filter, imu, mag, 1.0, Eigen::Vector3d::Zero());
  // the gyro bias moves by 0.02 deg/s on every axis after the calibration (some ten minutes of
  // its random walk): the integral terms learn it (the compass's within a minute, the
  // accelerometer's in minutes), and the attitude error stays bounded where the gyro alone
  // would be 6 deg off after the 300 s
  msgs::ImuSample s;
  const Eigen::Vector3d jump = Eigen::Vector3d::Constant(0.02 * kDeg);
  double worst = 0.0;
  for (int k = 1; k <= static_cast<int>(300 * kRate); ++k) {
    const double t = 1.0 + k / kRate;
    s = imu.Measure(t, Eigen::Vector3d(0, 0, kGravity), Eigen::Vector3d::Zero());
    s.angular_rate_B += jump;
    filter.Update(s);
    if (k % 50 == 0) filter.OnMag(mag.Measure(t, rig.q_W_B));
    worst = std::max(worst, filter.q_W_B().angularDistance(rig.q_W_B));
  }
  Report("largest error after a 0.02 deg/s bias step, over 300 s", worst / kDeg, "deg");
  Report("error at the end", filter.q_W_B().angularDistance(rig.q_W_B) / kDeg, "deg");
  Report("z bias learnt", (filter.gyro_bias() - imu.gyro_bias()).z() / kDeg, "deg/s");
  EXPECT_LE(worst, 2.5 * kDeg);
  EXPECT_LE(filter.q_W_B().angularDistance(rig.q_W_B), 0.5 * kDeg);
  EXPECT_NEAR((filter.gyro_bias() - imu.gyro_bias()).z(), jump.z(), 0.005 * kDeg);
  EXPECT_LE(filter.q_W_B().angularDistance(rig.q_W_B), 0.5 * kDeg);
}

// the compass turns the heading alone: a disturbed field (a steel beam below) never tilts it
TEST(AttitudeFilter, ACompassDisturbanceTurnsTheHeadingButNeverTilts) {
  Rig rig(Eigen::Quaterniond::Identity());
  rig.filter_options.accel_gain = 0.0;  // nothing else corrects the tilt
  rig.filter_options.accel_bias_gain = 0.0;
  rig.imu_options.gyro_bias_initial_sigma = 0.0;
  rig.imu_options.gyro_bias_random_walk = 0.0;
  rig.imu_options.gyro_noise_density = 0.0;
  ImuModel imu(rig.imu_options, 14, "autopilot.imu");
  MagModel mag(rig.mag_options, 14);
  AttitudeFilter filter(rig.filter_options);
  rig.Run(filter, imu, mag, 1.0, Eigen::Vector3d::Zero());
  const Eigen::Vector3d up_before = filter.q_W_B().inverse() * Eigen::Vector3d::UnitZ();
  msgs::MagSample disturbed;
  disturbed.valid = true;
  disturbed.field_B = Eigen::Vector3d(15.0, 5.0, -20.0);  // far from the earth's field
  for (int k = 0; k < 10 * kRate; ++k) {
    disturbed.t = 1.0 + k / kRate;
    if (k % 50 == 0) filter.OnMag(disturbed);
    filter.Update(
        imu.Measure(1.0 + k / kRate, Eigen::Vector3d(0, 0, kGravity), Eigen::Vector3d::Zero()));
  }
  const Eigen::Vector3d up_after = filter.q_W_B().inverse() * Eigen::Vector3d::UnitZ();
  Report("tilt change from 10 s of a disturbed compass", std::acos(up_before.dot(up_after)) / kDeg,
         "deg");
  EXPECT_LE(std::acos(std::clamp(up_before.dot(up_after), -1.0, 1.0)), 1e-3 * kDeg);
  EXPECT_GT(std::abs(Heading(filter.q_W_B())), 5.0 * kDeg);  // it did turn
}

// in free fall the accelerometer says nothing about up: it is not listened to
TEST(AttitudeFilter, IgnoresTheAccelerometerFarFromOneG) {
  AttitudeFilterOptions options;
  options.accel_gain = 1.0;  // strong, so that listening would show
  AttitudeFilter filter(options);
  filter.Align(0.0, Eigen::Vector3d(0, 0, kGravity), Eigen::Vector3d::Zero(),
               Eigen::Vector3d::Zero());
  msgs::ImuSample s;
  for (int k = 1; k <= 500; ++k) {
    s.t = k / kRate;
    s.specific_force_B = Eigen::Vector3d(0.5, 0.0, 0.2);  // a tumbling, falling vehicle
    filter.Update(s);
  }
  EXPECT_LE(filter.q_W_B().angularDistance(Eigen::Quaterniond::Identity()), 1e-9);
}

}  // namespace
}  // namespace lander::sim
