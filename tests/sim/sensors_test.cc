#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "core/time_window.h"
#include "sim/sensors/baro_model.h"
#include "sim/sensors/battery_model.h"
#include "sim/sensors/gps_model.h"
#include "sim/sensors/imu_model.h"
#include "sim/sensors/link_model.h"
#include "sim/sensors/mag_model.h"

namespace lander::sim {
namespace {

using ::testing::HasSubstr;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// a tolerance of this many standard errors: a correct model fails it with probability ~6e-7
constexpr double kStandardErrors = 5.0;

struct Moments {
  double mean = 0.0;
  double sigma = 0.0;  // sample standard deviation
};

Moments MomentsOf(const std::vector<double>& x) {
  Moments m;
  for (double v : x) m.mean += v;
  m.mean /= x.size();
  double sum_sq = 0.0;
  for (double v : x) sum_sq += (v - m.mean) * (v - m.mean);
  m.sigma = std::sqrt(sum_sq / (x.size() - 1));
  return m;
}

// mean of x^2 for draws whose true mean is zero: an unbiased variance estimate with n degrees
// of freedom, n * estimate / variance ~ chi-square(n), whose relative spread is sqrt(2 / n)
double ZeroMeanVariance(const std::vector<double>& x) {
  double sum_sq = 0.0;
  for (double v : x) sum_sq += v * v;
  return sum_sq / x.size();
}

double ChiSquareTolerance(std::size_t n) { return kStandardErrors * std::sqrt(2.0 / n); }

// ---------------------------------------------------------------- time windows

TEST(TimeWindowTest, IsHalfOpen) {
  const TimeWindow w{5.0, 8.0};
  EXPECT_FALSE(w.Contains(std::nextafter(5.0, 0.0)));
  EXPECT_TRUE(w.Contains(5.0));
  EXPECT_TRUE(w.Contains(std::nextafter(8.0, 0.0)));
  EXPECT_FALSE(w.Contains(8.0));
}

TEST(TimeWindowTest, ValidationNamesFieldAndIndex) {
  EXPECT_EQ(ValidateWindows("gps.dropouts", {}), "");
  EXPECT_EQ(ValidateWindows("gps.dropouts", {{0, 1}, {5, 3}}),
            "gps.dropouts[1].end = 3: must be > start (5)");
  EXPECT_THAT(ValidateWindows("w", {{1, 1}}), HasSubstr("w[0].end"));
  EXPECT_THAT(ValidateWindows("w", {{kNaN, 1}}), HasSubstr("w[0].start"));
  EXPECT_THAT(ValidateWindows("w", {{0, std::numeric_limits<double>::infinity()}}),
              HasSubstr("w[0].end"));
}

// ---------------------------------------------------------------- imu

TEST(ImuModelTest, OptionsValidation) {
  EXPECT_EQ(ImuOptions{}.Validate(), "");

  ImuOptions bad_rate;
  bad_rate.rate = -200.0;
  EXPECT_THAT(bad_rate.Validate(), HasSubstr("rate"));
  EXPECT_THROW(ImuModel(bad_rate, 1), std::invalid_argument);

  ImuOptions bad_density;
  bad_density.accel_noise_density = kNaN;
  EXPECT_THAT(bad_density.Validate(), HasSubstr("accel_noise_density"));

  ImuOptions bad_walk;
  bad_walk.gyro_bias_random_walk = -1.0;
  EXPECT_THAT(bad_walk.Validate(), HasSubstr("gyro_bias_random_walk"));
}

TEST(ImuModelTest, WhiteNoiseMatchesDensityTimesSqrtRate) {
  ImuOptions options;
  options.accel_bias_random_walk = 0.0;
  options.gyro_bias_random_walk = 0.0;
  options.accel_bias_initial_sigma = 0.0;
  options.gyro_bias_initial_sigma = 0.0;
  ImuModel imu(options, 42);
  EXPECT_DOUBLE_EQ(imu.AccelNoiseSigma(), 2.0e-3 * std::sqrt(200.0));
  EXPECT_DOUBLE_EQ(imu.GyroNoiseSigma(), 1.7e-4 * std::sqrt(200.0));

  const Eigen::Vector3d f_true(0.0, 0.0, 9.81);
  const int n = 100 * 200;  // 100 s at 200 Hz
  std::array<std::vector<double>, 3> accel, gyro;
  for (int k = 0; k < n; ++k) {
    const msgs::ImuSample s = imu.Measure(k / options.rate, f_true, Eigen::Vector3d::Zero());
    for (int i = 0; i < 3; ++i) {
      accel[i].push_back(s.specific_force_B[i]);
      gyro[i].push_back(s.angular_rate_B[i]);
    }
  }
  for (int i = 0; i < 3; ++i) {
    const Moments a = MomentsOf(accel[i]);
    const Moments g = MomentsOf(gyro[i]);
    // the sample sigma's relative standard error is 1/sqrt(2n) = 0.5%; 10% is far outside it
    EXPECT_NEAR(a.sigma, imu.AccelNoiseSigma(), 0.1 * imu.AccelNoiseSigma()) << "axis " << i;
    EXPECT_NEAR(g.sigma, imu.GyroNoiseSigma(), 0.1 * imu.GyroNoiseSigma()) << "axis " << i;
    EXPECT_NEAR(a.mean, f_true[i], 4.0 * imu.AccelNoiseSigma() / std::sqrt(n)) << "axis " << i;
    EXPECT_NEAR(g.mean, 0.0, 4.0 * imu.GyroNoiseSigma() / std::sqrt(n)) << "axis " << i;
  }
}

TEST(ImuModelTest, BiasVarianceGrowsAsRandomWalkSquaredTimesTime) {
  ImuOptions options;
  options.accel_bias_initial_sigma = 0.0;
  options.gyro_bias_initial_sigma = 0.0;
  const double duration = 10.0;  // s
  const int seeds = 400;
  std::vector<double> accel_bias, gyro_bias;
  for (int seed = 0; seed < seeds; ++seed) {
    ImuModel imu(options, seed);
    for (int k = 0; k <= duration * options.rate; ++k) {
      imu.Measure(k / options.rate, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    }
    for (int i = 0; i < 3; ++i) {
      accel_bias.push_back(imu.accel_bias()[i]);
      gyro_bias.push_back(imu.gyro_bias()[i]);
    }
  }
  // each bias is a sum of independent zero-mean gaussian steps of variance rw^2 dt, so it is
  // N(0, rw^2 T). 400 seeds x 3 independent axes = 1200 draws: the variance estimate spreads by
  // sqrt(2/1200) = 4.1% (chi-square), and the tolerance is 5 of those (20%)
  const double tolerance = ChiSquareTolerance(accel_bias.size());
  const double accel_expected = std::pow(options.accel_bias_random_walk, 2) * duration;
  const double gyro_expected = std::pow(options.gyro_bias_random_walk, 2) * duration;
  EXPECT_NEAR(ZeroMeanVariance(accel_bias), accel_expected, tolerance * accel_expected);
  EXPECT_NEAR(ZeroMeanVariance(gyro_bias), gyro_expected, tolerance * gyro_expected);
}

TEST(ImuModelTest, InitialBiasHasConfiguredSigma) {
  const ImuOptions options;
  std::vector<double> accel_bias, gyro_bias;
  for (int seed = 0; seed < 400; ++seed) {
    const ImuModel imu(options, seed);
    for (int i = 0; i < 3; ++i) {
      accel_bias.push_back(imu.accel_bias()[i]);
      gyro_bias.push_back(imu.gyro_bias()[i]);
    }
  }
  // chi-square spread of 1200 zero-mean draws, as above
  const double tolerance = ChiSquareTolerance(accel_bias.size());
  const double accel_expected = std::pow(options.accel_bias_initial_sigma, 2);
  const double gyro_expected = std::pow(options.gyro_bias_initial_sigma, 2);
  EXPECT_NEAR(ZeroMeanVariance(accel_bias), accel_expected, tolerance * accel_expected);
  EXPECT_NEAR(ZeroMeanVariance(gyro_bias), gyro_expected, tolerance * gyro_expected);
}

TEST(ImuModelTest, SameSeedSameSamplesDifferentSeedDiffers) {
  ImuModel a(ImuOptions{}, 7), b(ImuOptions{}, 7), c(ImuOptions{}, 8);
  bool any_difference = false;
  for (int k = 0; k < 100; ++k) {
    const double t = k / 200.0;
    const Eigen::Vector3d f(0.0, 0.0, 9.81), w(0.1, -0.2, 0.3);
    const msgs::ImuSample sa = a.Measure(t, f, w), sb = b.Measure(t, f, w), sc = c.Measure(t, f, w);
    EXPECT_EQ(sa.specific_force_B, sb.specific_force_B);
    EXPECT_EQ(sa.angular_rate_B, sb.angular_rate_B);
    any_difference |= sa.specific_force_B != sc.specific_force_B;
  }
  EXPECT_TRUE(any_difference);
}

// ---------------------------------------------------------------- baro

TEST(BaroModelTest, OptionsValidation) {
  EXPECT_EQ(BaroOptions{}.Validate(), "");

  BaroOptions bad_rate;
  bad_rate.rate = 0.0;
  EXPECT_THAT(bad_rate.Validate(), HasSubstr("rate"));
  EXPECT_THROW(BaroModel(bad_rate, 1), std::invalid_argument);

  BaroOptions bad_noise;
  bad_noise.noise_sigma = kNaN;
  EXPECT_THAT(bad_noise.Validate(), HasSubstr("noise_sigma"));

  BaroOptions bad_drift;
  bad_drift.drift_random_walk = -0.1;
  EXPECT_THAT(bad_drift.Validate(), HasSubstr("drift_random_walk"));
}

TEST(BaroModelTest, WhiteNoiseWithoutDrift) {
  BaroOptions options;
  options.drift_random_walk = 0.0;
  BaroModel baro(options, 3);
  const double altitude = 12.5;
  const int n = 200 * 50;  // 200 s at 50 Hz
  std::vector<double> readings;
  for (int k = 0; k < n; ++k) readings.push_back(baro.Measure(k / options.rate, altitude).altitude);
  const Moments m = MomentsOf(readings);
  // relative standard error of the sample sigma is 1/sqrt(2n) = 0.7%
  EXPECT_NEAR(m.sigma, options.noise_sigma, 0.1 * options.noise_sigma);
  EXPECT_NEAR(m.mean, altitude, 4.0 * options.noise_sigma / std::sqrt(n));
}

TEST(BaroModelTest, DriftVarianceGrowsLinearlyInTime) {
  BaroOptions options;
  options.noise_sigma = 0.0;
  const int seeds = 2000;
  const double t_short = 10.0, t_long = 40.0;  // s
  std::vector<double> drift_short, drift_long;
  for (int seed = 0; seed < seeds; ++seed) {
    BaroModel baro(options, seed);
    for (int k = 0; k <= t_long * options.rate; ++k) {
      const double t = k / options.rate;
      const double error = baro.Measure(t, 100.0).altitude - 100.0;
      if (t == t_short) drift_short.push_back(error);
      if (t == t_long) drift_long.push_back(error);
    }
  }
  ASSERT_EQ(drift_short.size(), seeds);
  ASSERT_EQ(drift_long.size(), seeds);
  // drift(t) ~ N(0, rw^2 t); one zero-mean draw per seed: chi-square spread sqrt(2/2000) = 3.2%,
  // tolerance 5 of those (16%)
  const double tolerance = ChiSquareTolerance(seeds);
  const double rw2 = options.drift_random_walk * options.drift_random_walk;
  EXPECT_NEAR(ZeroMeanVariance(drift_short), rw2 * t_short, tolerance * rw2 * t_short);
  EXPECT_NEAR(ZeroMeanVariance(drift_long), rw2 * t_long, tolerance * rw2 * t_long);
}

TEST(BaroModelTest, SameSeedSameSamplesDifferentSeedDiffers) {
  BaroModel a(BaroOptions{}, 7), b(BaroOptions{}, 7), c(BaroOptions{}, 8);
  bool any_difference = false;
  for (int k = 0; k < 100; ++k) {
    const double t = k / 50.0;
    const double za = a.Measure(t, 3.0).altitude;
    EXPECT_EQ(za, b.Measure(t, 3.0).altitude);
    any_difference |= za != c.Measure(t, 3.0).altitude;
  }
  EXPECT_TRUE(any_difference);
}

// ---------------------------------------------------------------- gps

TEST(GpsModelTest, OptionsValidation) {
  EXPECT_EQ(GpsOptions{}.Validate(), "");

  GpsOptions bad_rate;
  bad_rate.rate = -1.0;
  EXPECT_THAT(bad_rate.Validate(), HasSubstr("rate"));
  EXPECT_THROW(GpsModel(bad_rate, 1), std::invalid_argument);

  GpsOptions bad_sigma;
  bad_sigma.sigma_vertical = kNaN;
  EXPECT_THAT(bad_sigma.Validate(), HasSubstr("sigma_vertical"));

  GpsOptions bad_window;
  bad_window.dropouts = {{1.0, 2.0}, {5.0, 3.0}};
  EXPECT_THAT(bad_window.Validate(), HasSubstr("dropouts[1].end"));
}

TEST(GpsModelTest, NoiseSigmaPerAxis) {
  const GpsOptions options;
  GpsModel gps(options, 11);
  const Eigen::Vector3d p_true(10.0, -20.0, 30.0);
  const int n = 10000;
  std::array<std::vector<double>, 3> p;
  for (int k = 0; k < n; ++k) {
    const msgs::GpsFix fix = gps.Measure(k / options.rate, p_true);
    ASSERT_TRUE(fix.valid);
    for (int i = 0; i < 3; ++i) p[i].push_back(fix.p_W[i]);
  }
  const std::array<double, 3> sigma = {options.sigma_horizontal, options.sigma_horizontal,
                                       options.sigma_vertical};
  for (int i = 0; i < 3; ++i) {
    const Moments m = MomentsOf(p[i]);
    // relative standard error of the sample sigma is 1/sqrt(2n) = 0.7%
    EXPECT_NEAR(m.sigma, sigma[i], 0.1 * sigma[i]) << "axis " << i;
    EXPECT_NEAR(m.mean, p_true[i], 4.0 * sigma[i] / std::sqrt(n)) << "axis " << i;
  }
}

TEST(GpsModelTest, DropoutInvalidatesOnlyInsideAndKeepsTheNoiseSequence) {
  GpsOptions with_dropout;
  with_dropout.dropouts = {{5.0, 8.0}};
  GpsModel plain(GpsOptions{}, 5), dropped(with_dropout, 5);
  const Eigen::Vector3d p_true(1.0, 2.0, 3.0);
  for (int k = 0; k <= 200; ++k) {
    const double t = k / 10.0;
    const msgs::GpsFix a = plain.Measure(t, p_true), b = dropped.Measure(t, p_true);
    EXPECT_EQ(b.sigma_horizontal, with_dropout.sigma_horizontal);
    EXPECT_EQ(b.sigma_vertical, with_dropout.sigma_vertical);
    if (t >= 5.0 && t < 8.0) {
      EXPECT_FALSE(b.valid) << "t = " << t;
      EXPECT_EQ(b.p_W, Eigen::Vector3d::Zero()) << "t = " << t;
    } else {
      EXPECT_TRUE(b.valid) << "t = " << t;
      EXPECT_EQ(b.p_W, a.p_W) << "t = " << t;
    }
  }
}

TEST(GpsModelTest, SameSeedSameFixesDifferentSeedDiffers) {
  GpsModel a(GpsOptions{}, 7), b(GpsOptions{}, 7), c(GpsOptions{}, 8);
  bool any_difference = false;
  for (int k = 0; k < 100; ++k) {
    const double t = k / 10.0;
    const Eigen::Vector3d p(1.0, 2.0, 3.0);
    const Eigen::Vector3d pa = a.Measure(t, p).p_W;
    EXPECT_EQ(pa, b.Measure(t, p).p_W);
    any_difference |= pa != c.Measure(t, p).p_W;
  }
  EXPECT_TRUE(any_difference);
}

// ---------------------------------------------------------------- battery

constexpr double kHoverThrust = 2.4 * 9.81 / 4.0;  // N per rotor, 2.4 kg quad
constexpr std::array<double, 4> kHover = {kHoverThrust, kHoverThrust, kHoverThrust, kHoverThrust};

TEST(MagModelTest, OptionsValidation) {
  EXPECT_EQ(MagOptions{}.Validate(), "");
  MagOptions o;
  o.noise_sigma = -1.0;
  EXPECT_THAT(o.Validate(), HasSubstr("noise_sigma"));
  o = MagOptions{};
  o.rate = kNaN;
  EXPECT_THAT(o.Validate(), HasSubstr("rate"));
  o = MagOptions{};
  o.inclination_deg = 89.0;
  EXPECT_THAT(o.Validate(), HasSubstr("inclination_deg"));
  o = MagOptions{};
  o.dropouts = {{5.0, 4.0}};
  EXPECT_THAT(o.Validate(), HasSubstr("dropouts[0].end"));
  EXPECT_THROW(MagModel(o, 1), std::invalid_argument);
}

// the mean reading is the earth's field seen in B, turned by the constant heading error; a
// heading read off it (tilt-compensated) is the true one plus that error
TEST(MagModelTest, ReadsTheFieldInTheBodyWithItsHeadingErrorAndNoise) {
  MagOptions options;
  options.heading_error_deg = 3.0;
  MagModel mag(options, 5);
  const double yaw = 1.1;
  const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()));
  const int n = 20000;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum2 = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    const msgs::MagSample s = mag.Measure(0.1 * i, q);
    ASSERT_TRUE(s.valid);
    EXPECT_EQ(s.sigma, options.noise_sigma);
    sum += s.field_B;
    sum2 += s.field_B.cwiseAbs2();
  }
  const Eigen::Vector3d mean = sum / n;
  const Eigen::Vector3d sigma = (sum2 / n - mean.cwiseAbs2()).cwiseSqrt();
  const Eigen::Vector3d expected =
      q.inverse() * (Eigen::AngleAxisd(-3.0 * std::numbers::pi / 180, Eigen::Vector3d::UnitZ()) *
                     options.FieldW());
  EXPECT_LE((mean - expected).norm(),
            kStandardErrors * std::sqrt(3.0) * options.noise_sigma / std::sqrt(n));
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(sigma[i], options.noise_sigma, 0.03 * options.noise_sigma);
  // the heading the mean reading gives: the truth plus the error
  const Eigen::Vector3d m_L = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()) * mean;
  EXPECT_NEAR(std::atan2(m_L.x(), m_L.y()), yaw + 3.0 * std::numbers::pi / 180, 2e-3);
}

TEST(MagModelTest, DropoutInvalidatesOnlyInsideAndKeepsTheNoiseSequence) {
  MagOptions with;
  with.dropouts = {{1.0, 2.0}};
  MagModel a(MagOptions{}, 3), b(with, 3);
  for (int i = 0; i < 40; ++i) {
    const double t = 0.1 * i;
    const msgs::MagSample sa = a.Measure(t, Eigen::Quaterniond::Identity());
    const msgs::MagSample sb = b.Measure(t, Eigen::Quaterniond::Identity());
    EXPECT_EQ(sb.valid, !(t >= 1.0 && t < 2.0)) << t;
    if (sb.valid) {
      EXPECT_EQ(sa.field_B, sb.field_B);
    }
  }
}

TEST(BatteryModelTest, OptionsValidation) {
  EXPECT_EQ(BatteryOptions{}.Validate(), "");

  BatteryOptions bad_rate;
  bad_rate.rate = -10.0;
  EXPECT_THAT(bad_rate.Validate(), HasSubstr("rate"));
  EXPECT_THROW(BatteryModel{bad_rate}, std::invalid_argument);

  BatteryOptions bad_voltages;
  bad_voltages.cell_voltage_empty = bad_voltages.cell_voltage_full;
  EXPECT_THAT(bad_voltages.Validate(), HasSubstr("cell_voltage_empty"));

  BatteryOptions bad_soc;
  bad_soc.initial_state_of_charge = 1.1;
  EXPECT_THAT(bad_soc.Validate(), HasSubstr("initial_state_of_charge"));

  BatteryOptions bad_efficiency;
  bad_efficiency.propulsion_efficiency = kNaN;
  EXPECT_THAT(bad_efficiency.Validate(), HasSubstr("propulsion_efficiency"));

  BatteryOptions bad_cells;
  bad_cells.cells = 0;
  EXPECT_THAT(bad_cells.Validate(), HasSubstr("cells"));
}

TEST(BatteryModelTest, RotorPowerIsIdealMomentumTheory) {
  const BatteryOptions options;
  // the same physics written as thrust times induced velocity, v_i = sqrt(T / (2 rho A))
  const double area = std::numbers::pi * 0.165 * 0.165;
  const double induced_velocity = std::sqrt(kHoverThrust / (2.0 * 1.225 * area));
  EXPECT_NEAR(BatteryModel::RotorPower(kHoverThrust, options),
              kHoverThrust * induced_velocity / 0.6, 1e-12);
  EXPECT_EQ(BatteryModel::RotorPower(0.0, options), 0.0);
  EXPECT_EQ(BatteryModel::RotorPower(-3.0, options), 0.0);
}

TEST(BatteryModelTest, ConstantPowerDrainsExactEnergy) {
  const BatteryOptions options;
  BatteryModel battery(options);
  const double power =
      4.0 * BatteryModel::RotorPower(kHoverThrust, options) + options.avionics_power;  // W
  const double dt = 0.01;                                                              // s
  double last_voltage = battery.Status(0.0).voltage;
  for (int k = 1; k <= 60000; ++k) {
    battery.Integrate(dt, kHover);
    if (k % 6000 == 0) {
      // constant load, so only the falling state of charge moves the voltage
      const double voltage = battery.Status(k * dt).voltage;
      EXPECT_LT(voltage, last_voltage) << "t = " << k * dt;
      last_voltage = voltage;
    }
  }
  const msgs::BatteryStatus status = battery.Status(600.0);
  EXPECT_NEAR(status.power, power, 1e-12);
  EXPECT_NEAR(battery.energy_used_wh(), power * 600.0 / 3600.0, 1e-9);
  EXPECT_NEAR(status.state_of_charge, 1.0 - power * 600.0 / 3600.0 / options.capacity, 1e-9);
}

TEST(BatteryModelTest, TerminalVoltageSolvesTheResistorEquation) {
  const BatteryOptions options;
  BatteryModel battery(options);
  battery.Integrate(1000.0, kHover);
  const msgs::BatteryStatus s = battery.Status(1000.0);
  const double ocv = options.cells *
                     (options.cell_voltage_empty +
                      (options.cell_voltage_full - options.cell_voltage_empty) * s.state_of_charge);
  EXPECT_NEAR(s.voltage, ocv - s.power / s.voltage * options.internal_resistance, 1e-12);
  EXPECT_LT(s.voltage, ocv);
}

TEST(BatteryModelTest, HigherLoadLowersVoltage) {
  BatteryModel light(BatteryOptions{}), heavy(BatteryOptions{});
  // dt = 0: both stay full, so the load is the only difference
  light.Integrate(0.0, kHover);
  const double t2 = 2.0 * kHoverThrust;
  heavy.Integrate(0.0, {t2, t2, t2, t2});
  EXPECT_EQ(light.Status(0.0).state_of_charge, heavy.Status(0.0).state_of_charge);
  EXPECT_LT(heavy.Status(0.0).voltage, light.Status(0.0).voltage);
}

TEST(BatteryModelTest, FullPackAtZeroLoadReadsFullOpenCircuitVoltage) {
  BatteryOptions options;
  options.avionics_power = 0.0;
  BatteryModel battery(options);
  battery.Integrate(1.0, {0.0, 0.0, 0.0, 0.0});
  const msgs::BatteryStatus s = battery.Status(1.0);
  EXPECT_EQ(s.power, 0.0);
  EXPECT_EQ(s.state_of_charge, 1.0);
  EXPECT_DOUBLE_EQ(s.voltage, 6 * 4.2);
}

TEST(BatteryModelTest, OverloadReportsHalfOpenCircuitVoltage) {
  BatteryOptions options;
  options.internal_resistance = 10.0;  // ohm: ocv^2 / 4R = 16 W, far below hover power
  BatteryModel battery(options);
  battery.Integrate(0.0, kHover);
  EXPECT_DOUBLE_EQ(battery.Status(0.0).voltage, 6 * 4.2 / 2.0);
}

TEST(BatteryModelTest, StateOfChargeClampsAtEmpty) {
  BatteryModel battery(BatteryOptions{});
  battery.Integrate(1.0e6, kHover);
  const msgs::BatteryStatus s = battery.Status(1.0e6);
  EXPECT_EQ(s.state_of_charge, 0.0);
  EXPECT_GT(battery.energy_used_wh(), BatteryOptions{}.capacity);
}

// ---------------------------------------------------------------- link

TEST(LinkModelTest, OptionsValidation) {
  EXPECT_EQ(LinkOptions{}.Validate(), "");

  LinkOptions bad_rate;
  bad_rate.rate = kNaN;
  EXPECT_THAT(bad_rate.Validate(), HasSubstr("rate"));
  EXPECT_THROW(LinkModel{bad_rate}, std::invalid_argument);

  LinkOptions bad_window;
  bad_window.losses = {{20.0, 10.0}};
  EXPECT_THAT(bad_window.Validate(), HasSubstr("losses[0].end"));
}

TEST(LinkModelTest, DisconnectedExactlyInsideHalfOpenWindows) {
  LinkOptions options;
  options.losses = {{10.0, 20.0}, {30.0, 31.0}};
  const LinkModel link(options);
  EXPECT_TRUE(link.Status(0.0).connected);
  EXPECT_TRUE(link.Status(std::nextafter(10.0, 0.0)).connected);
  EXPECT_FALSE(link.Status(10.0).connected);
  EXPECT_FALSE(link.Status(std::nextafter(20.0, 0.0)).connected);
  EXPECT_TRUE(link.Status(20.0).connected);
  EXPECT_FALSE(link.Status(30.5).connected);
  EXPECT_TRUE(link.Status(31.0).connected);
  EXPECT_EQ(link.Status(12.0).t, 12.0);
}

}  // namespace
}  // namespace lander::sim
