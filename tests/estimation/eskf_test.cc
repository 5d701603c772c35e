#include "autonomy/estimation/eskf.h"

#include <gtest/gtest.h>

#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cstdio>
#include <vector>

#include "autonomy/estimation/so3.h"
#include "sim/sensors/baro_model.h"
#include "sim/sensors/gps_model.h"
#include "sim/sensors/imu_model.h"
#include "tests/estimation/synthetic_flight.h"

namespace lander::estimation {
namespace {

using testing::SyntheticFlight;
using testing::TruePose;
using testing::TrueSpecificForce_B;

constexpr double kImuRate = 200.0;  // Hz

// one run of the filter over the synthetic flight with the simulator's sensor models
struct FilterRun {
  explicit FilterRun(uint64_t seed, sim::GpsOptions gps_options = {})
      : imu(sim::ImuOptions{}, seed),
        gps(gps_options, seed),
        baro(sim::BaroOptions{}, seed),
        eskf(EskfOptions{}) {
    const TruePose s0 = SyntheticFlight(0.0);
    // start from the truth perturbed by the initial sigmas, as a real initialisation would be
    RandomStream init(seed, "init");
    const EskfOptions o;
    const Eigen::Vector3d dp = o.initial_position_sigma *
                               Eigen::Vector3d(init.Gaussian(), init.Gaussian(), init.Gaussian());
    const Eigen::Vector3d dv = o.initial_velocity_sigma *
                               Eigen::Vector3d(init.Gaussian(), init.Gaussian(), init.Gaussian());
    const Eigen::Vector3d dtheta(o.initial_tilt_sigma * init.Gaussian(),
                                 o.initial_tilt_sigma * init.Gaussian(),
                                 o.initial_yaw_sigma * init.Gaussian());
    eskf.Initialize(0.0, s0.p_W + dp, s0.v_W + dv, s0.q_W_B * ExpQuat(dtheta));
  }

  // advances to time t (s), feeding every sensor that falls due
  void AdvanceTo(double t_end) {
    while (step * (1.0 / kImuRate) < t_end - 1e-9) {
      ++step;
      const double t = step / kImuRate;
      const TruePose s = SyntheticFlight(t);
      eskf.Propagate(imu.Measure(t, TrueSpecificForce_B(s), s.omega_B));
      if (step % 4 == 0) eskf.UpdateBaro(baro.Measure(t, s.p_W.z()));
      if (step % 20 == 0) eskf.UpdateGps(gps.Measure(t, s.p_W));
    }
  }

  // normalised estimation error squared over position, velocity and attitude (9 dof)
  double Nees() const {
    const TruePose s = SyntheticFlight(eskf.time());
    Eigen::Matrix<double, 9, 1> e;
    e << SyntheticFlight(eskf.time()).p_W - eskf.Estimate().p_W, s.v_W - eskf.Estimate().v_W,
        LogQuat(eskf.Estimate().q_W_B.inverse() * s.q_W_B);
    const Eigen::Matrix<double, 9, 9> P = eskf.covariance().topLeftCorner<9, 9>();
    return e.dot(P.ldlt().solve(e));
  }

  sim::ImuModel imu;
  sim::GpsModel gps;
  sim::BaroModel baro;
  Eskf eskf;
  int64_t step = 0;
};

TEST(Eskf, DefaultOptionsAreValid) { EXPECT_EQ(EskfOptions{}.Validate(), ""); }

TEST(Eskf, InvalidOptionsAreRejectedByName) {
  EskfOptions o;
  o.accel_noise_density = -1.0;
  EXPECT_NE(o.Validate().find("accel_noise_density"), std::string::npos);
  o = EskfOptions{};
  o.gate_probability = 1.5;
  EXPECT_NE(o.Validate().find("gate_probability"), std::string::npos);
  EXPECT_THROW(Eskf{o}, std::invalid_argument);
}

// consistency over 100 s (bar-shalom's nees test) on independent seeded runs. two checks:
// - at each 1 s epoch the run-averaged nees of a consistent filter is chi-square(runs * 9) / runs,
//   so it lies inside that distribution's 95% interval 95% of the time. errors stay correlated
//   over several seconds, so 100 epochs hold only ~15-20 independent draws and the fraction of a
//   consistent filter scatters by about +-5%: demand 90%.
// - each run's time-averaged nees has mean 9; a two-sided t-test (95%) on the runs, which are
//   independent, catches a systematically over- or under-confident filter.
TEST(Eskf, NeesStaysInsideItsNinetyFivePercentBoundsOverOneHundredSeconds) {
  constexpr int kRuns = 24;
  constexpr int kEpochs = 100;  // one per second
  std::vector<FilterRun> runs;
  for (int r = 0; r < kRuns; ++r) runs.emplace_back(100 + r);
  const boost::math::chi_squared_distribution<double> chi2(kRuns * 9);
  const double lower = boost::math::quantile(chi2, 0.025) / kRuns;
  const double upper = boost::math::quantile(chi2, 0.975) / kRuns;
  std::vector<double> run_mean(kRuns, 0.0);
  int inside = 0;
  for (int k = 1; k <= kEpochs; ++k) {
    double average = 0.0;
    for (int r = 0; r < kRuns; ++r) {
      runs[r].AdvanceTo(k);
      const double nees = runs[r].Nees();
      average += nees / kRuns;
      run_mean[r] += nees / kEpochs;
    }
    inside += average >= lower && average <= upper;
  }
  double mean = 0.0, var = 0.0;
  for (double m : run_mean) mean += m / kRuns;
  for (double m : run_mean) var += (m - mean) * (m - mean) / (kRuns - 1);
  const double t_critical = boost::math::quantile(
      boost::math::complement(boost::math::students_t_distribution<double>(kRuns - 1), 0.025));
  const double half_width = t_critical * std::sqrt(var / kRuns);
  std::printf("  measured: run-averaged nees inside [%.2f, %.2f] at %d of %d epochs\n", lower,
              upper, inside, kEpochs);
  std::printf("  measured: mean nees %.2f +- %.2f (95%%), consistent value 9\n", mean, half_width);
  EXPECT_GE(inside, 0.90 * kEpochs);
  EXPECT_LT(std::abs(mean - 9.0), half_width);
}

TEST(Eskf, BiasesConverge) {
  FilterRun run(7);
  run.AdvanceTo(100.0);
  const Eskf& f = run.eskf;
  const Eigen::Vector3d accel_error = f.accel_bias() - run.imu.accel_bias();
  const Eigen::Vector3d gyro_error = f.gyro_bias() - run.imu.gyro_bias();
  const Eigen::Vector3d accel_sigma = f.covariance().diagonal().segment<3>(9).cwiseSqrt();
  const Eigen::Vector3d gyro_sigma = f.covariance().diagonal().segment<3>(12).cwiseSqrt();
  const EskfOptions o;
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(std::abs(accel_error[i]), 3.0 * accel_sigma[i]) << i;
    EXPECT_LT(std::abs(gyro_error[i]), 3.0 * gyro_sigma[i]) << i;
    // converged: the filter learned the biases well beyond its prior
    EXPECT_LT(accel_sigma[i], 0.3 * o.initial_accel_bias_sigma) << i;
    EXPECT_LT(gyro_sigma[i], 0.3 * o.initial_gyro_bias_sigma) << i;
  }
  std::printf(
      "  measured: accel bias error %.4f m/s^2 (sigma %.4f), gyro bias error %.2e rad/s (sigma "
      "%.2e)\n",
      accel_error.norm(), accel_sigma.norm(), gyro_error.norm(), gyro_sigma.norm());
}

TEST(Eskf, AGpsOutlierIsRejectedAndCounted) {
  FilterRun run(3);
  run.AdvanceTo(20.0);
  const msgs::StateEstimate before = run.eskf.Estimate();
  msgs::GpsFix outlier;
  outlier.t = run.eskf.time();
  outlier.valid = true;
  outlier.p_W = before.p_W + Eigen::Vector3d(40.0, 0.0, 0.0);
  outlier.sigma_horizontal = 0.5;
  outlier.sigma_vertical = 1.0;
  const int rejected = run.eskf.gps_counts().rejected;
  EXPECT_EQ(run.eskf.UpdateGps(outlier), UpdateStatus::kRejected);
  EXPECT_EQ(run.eskf.gps_counts().rejected, rejected + 1);
  EXPECT_EQ(run.eskf.Estimate().p_W, before.p_W);  // not fused
}

TEST(Eskf, DuringAGpsDropoutTheCovarianceGrowsHonestly) {
  sim::GpsOptions gps;
  gps.dropouts = {{30.0, 60.0}};
  FilterRun run(11, gps);
  run.AdvanceTo(30.0);
  double last_sigma = run.eskf.Estimate().sigma_p_W.head<2>().norm();
  const double sigma_at_start = last_sigma;
  for (double t = 31.0; t < 60.0; t += 1.0) {  // the window is [30, 60)
    run.AdvanceTo(t);
    const msgs::StateEstimate e = run.eskf.Estimate();
    const double sigma = e.sigma_p_W.head<2>().norm();
    EXPECT_GE(sigma, last_sigma);  // only the IMU and the barometer: horizontal sigma grows
    last_sigma = sigma;
    const Eigen::Vector3d error = SyntheticFlight(e.t).p_W - e.p_W;
    for (int i = 0; i < 3; ++i)
      EXPECT_LT(std::abs(error[i]), 4.0 * e.sigma_p_W[i]) << t << " " << i;
  }
  EXPECT_GT(last_sigma, 2.0 * sigma_at_start);
  run.AdvanceTo(70.0);  // gps back: the sigma collapses again
  EXPECT_LT(run.eskf.Estimate().sigma_p_W.head<2>().norm(), 0.5 * last_sigma);
}

TEST(Eskf, AtRestInitialisationLevelsTheAttitude) {
  Eskf eskf{EskfOptions{}};
  const Eigen::Quaterniond q_true = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(-0.03, Eigen::Vector3d::UnitX());
  const Eigen::Vector3d f_B = q_true.inverse() * Eigen::Vector3d(0, 0, 9.81);
  eskf.InitializeAtRest(0.0, Eigen::Vector3d::Zero(), f_B, 0.4);
  const Eigen::Quaterniond q = eskf.Estimate().q_W_B;
  // the world's up seen in B is exact; the heading within the small twist of the minimal rotation
  const Eigen::Vector3d up_B = q.inverse() * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR((up_B - q_true.inverse() * Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
  EXPECT_LT(q.angularDistance(q_true), 0.01);
}

TEST(Eskf, AnImuGapMakesTheEstimateUnhealthyUntilAPositionFix) {
  FilterRun run(5);
  run.AdvanceTo(5.0);
  EXPECT_TRUE(run.eskf.Estimate().healthy);
  msgs::ImuSample late;
  late.t = run.eskf.time() + 1.0;
  late.specific_force_B = Eigen::Vector3d(0, 0, 9.81);
  run.eskf.Propagate(late);
  EXPECT_FALSE(run.eskf.Estimate().healthy);
  msgs::GpsFix fix;
  fix.t = late.t;
  fix.valid = true;
  fix.p_W = run.eskf.Estimate().p_W;
  fix.sigma_horizontal = 0.5;
  fix.sigma_vertical = 1.0;
  EXPECT_EQ(run.eskf.UpdateGps(fix), UpdateStatus::kFused);
  EXPECT_TRUE(run.eskf.Estimate().healthy);
}

}  // namespace
}  // namespace lander::estimation
