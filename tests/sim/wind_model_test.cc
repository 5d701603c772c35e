#include "sim/sensors/wind_model.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace lander::sim {
namespace {

using ::testing::HasSubstr;

// a tolerance of this many standard errors: a correct model fails it with probability ~6e-7
constexpr double kStandardErrors = 5.0;

TEST(WindModelTest, OptionsValidation) {
  EXPECT_EQ(WindOptions{}.Validate(), "");

  WindOptions bad_steady;
  bad_steady.steady_W.y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(bad_steady.Validate(), HasSubstr("steady_W[1]"));
  EXPECT_THROW(WindModel(bad_steady, 1), std::invalid_argument);

  WindOptions bad_intensity;
  bad_intensity.gust_intensity = -0.1;
  EXPECT_THAT(bad_intensity.Validate(), HasSubstr("gust_intensity"));

  WindOptions bad_time_constant;
  bad_time_constant.gust_time_constant = 0.0;
  EXPECT_THAT(bad_time_constant.Validate(), HasSubstr("gust_time_constant"));
}

TEST(WindModelTest, CalmAirHasNoGusts) {
  WindModel wind(WindOptions{}, 9);  // steady zero, default intensity 0.15
  EXPECT_EQ(wind.velocity_W(), Eigen::Vector3d::Zero());
  for (int k = 0; k < 10000; ++k) EXPECT_EQ(wind.Step(0.002), Eigen::Vector3d::Zero());
}

TEST(WindModelTest, StartsFromTheStationaryDistribution) {
  WindOptions options;
  options.steady_W = Eigen::Vector3d(5.0, 0.0, 0.0);
  const double sigma = options.gust_intensity * 5.0;
  const int seeds = 2000;
  double sum_sq = 0.0;
  for (int seed = 0; seed < seeds; ++seed) {
    const Eigen::Vector3d gust = WindModel(options, seed).velocity_W() - options.steady_W;
    sum_sq += gust.squaredNorm();
  }
  // 3 independent zero-mean axes per seed: the chi-square(6000) variance estimate spreads by
  // sqrt(2/6000) = 1.8%
  const int n = 3 * seeds;
  EXPECT_NEAR(sum_sq / n, sigma * sigma, kStandardErrors * std::sqrt(2.0 / n) * sigma * sigma);
}

class WindStatisticsTest : public ::testing::Test {
 protected:
  // one long run of steady (5, 0, 0) wind
  void SetUp() override {
    options_.steady_W = Eigen::Vector3d(5.0, 0.0, 0.0);
    WindModel wind(options_, 2024);
    for (int k = 0; k < kSteps; ++k) samples_.push_back(wind.Step(kDt));
  }

  static constexpr double kDt = 0.02;         // s
  static constexpr double kDuration = 3.0e4;  // s
  static constexpr int kSteps = static_cast<int>(kDuration / kDt);

  // a gauss-markov process decorrelates over ~2 tau: the time average of T seconds has the
  // variance of an average of T / (2 tau) independent draws (its integrated autocorrelation)
  double EffectiveSamples() const { return kDuration / (2.0 * options_.gust_time_constant); }

  WindOptions options_;
  std::vector<Eigen::Vector3d> samples_;
};

TEST_F(WindStatisticsTest, MeanIsSteadyAndSigmaIsIntensityTimesSpeed) {
  const double sigma = options_.gust_intensity * 5.0;  // m/s
  const double n_eff = EffectiveSamples();             // 10000
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& v : samples_) mean += v;
  mean /= samples_.size();
  Eigen::Vector3d variance = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& v : samples_) variance += (v - mean).cwiseAbs2();
  variance /= samples_.size() - 1;

  for (int i = 0; i < 3; ++i) {
    // standard error of the mean: sigma / sqrt(n_eff) = 0.0075 m/s
    EXPECT_NEAR(mean[i], options_.steady_W[i], 4.0 * sigma / std::sqrt(n_eff)) << "axis " << i;
    // relative standard error of a sample sigma from n_eff draws: 1 / sqrt(2 n_eff) = 0.7%;
    // conservative, as squared gusts decorrelate twice as fast as the gusts themselves
    const double sample_sigma = std::sqrt(variance[i]);
    EXPECT_NEAR(sample_sigma, sigma, kStandardErrors / std::sqrt(2.0 * n_eff) * sigma)
        << "axis " << i;
  }
}

TEST_F(WindStatisticsTest, AutocorrelationAtLagTauIsOneOverE) {
  const int lag = static_cast<int>(std::round(options_.gust_time_constant / kDt));
  for (int i = 0; i < 3; ++i) {
    double mean = 0.0;
    for (const Eigen::Vector3d& v : samples_) mean += v[i];
    mean /= samples_.size();
    double covariance_0 = 0.0, covariance_lag = 0.0;
    for (int k = 0; k + lag < kSteps; ++k) {
      const double a = samples_[k][i] - mean, b = samples_[k + lag][i] - mean;
      covariance_0 += a * a;
      covariance_lag += a * b;
    }
    // bartlett's formula for this process gives a standard error of sqrt((1 - 3/e^2) tau / T)
    // = 0.0055 for the lag-tau autocorrelation; 1 / sqrt(n_eff) = 0.01 bounds it from above
    EXPECT_NEAR(covariance_lag / covariance_0, std::exp(-1.0),
                kStandardErrors / std::sqrt(EffectiveSamples()))
        << "axis " << i;
  }
}

TEST(WindModelTest, CoarseStepsKeepTheStationarySigma) {
  // exact discretisation: stepping by dt = 2 tau must not shrink or inflate the gusts
  WindOptions options;
  options.steady_W = Eigen::Vector3d(0.0, 8.0, 0.0);
  const double sigma = options.gust_intensity * 8.0;
  WindModel wind(options, 77);
  const int n = 20000;  // steps 2 tau apart are nearly independent (correlation e^-2)
  double sum_sq = 0.0;
  for (int k = 0; k < n; ++k) {
    sum_sq += (wind.Step(2.0 * options.gust_time_constant) - options.steady_W).squaredNorm();
  }
  // 3n zero-mean draws; the e^-2 lag-one correlation inflates the variance estimate's spread by
  // sqrt((1 + e^-4) / (1 - e^-4)) = 1.02, below the 5-standard-error margin
  const int draws = 3 * n;
  EXPECT_NEAR(sum_sq / draws, sigma * sigma,
              kStandardErrors * 1.02 * std::sqrt(2.0 / draws) * sigma * sigma);
}

TEST(WindModelTest, SameSeedSameWindDifferentSeedDiffers) {
  WindOptions options;
  options.steady_W = Eigen::Vector3d(3.0, 4.0, 0.0);
  WindModel a(options, 7), b(options, 7), c(options, 8);
  bool any_difference = false;
  for (int k = 0; k < 1000; ++k) {
    const Eigen::Vector3d va = a.Step(0.002);
    EXPECT_EQ(va, b.Step(0.002));
    any_difference |= va != c.Step(0.002);
  }
  EXPECT_TRUE(any_difference);
}

}  // namespace
}  // namespace lander::sim
