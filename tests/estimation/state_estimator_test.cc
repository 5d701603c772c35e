#include "autonomy/estimation/state_estimator.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "sim/sensors/baro_model.h"
#include "sim/sensors/imu_model.h"
#include "tests/estimation/synthetic_flight.h"
#include "tests/estimation/textured_ground.h"

namespace lander::estimation {
namespace {

using testing::DownwardCameraOnBody;
using testing::SyntheticFlight;
using testing::TexturedGround;
using testing::TruePose;
using testing::TrueSpecificForce_B;

Eigen::Isometry3d BodyPose(const TruePose& s) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = s.q_W_B.toRotationMatrix();
  T.translation() = s.p_W;
  return T;
}

TEST(StateEstimator, OptionsValidationNamesTheNestedField) {
  EXPECT_EQ(StateEstimatorOptions{}.Validate(), "");
  StateEstimatorOptions o;
  o.vo.min_inliers = 1;
  EXPECT_EQ(o.Validate().rfind("vo.min_inliers", 0), 0u) << o.Validate();
  o = StateEstimatorOptions{};
  o.vo_covariance_scale = 0.5;
  EXPECT_NE(o.Validate().find("vo_covariance_scale"), std::string::npos);
}

// without GPS, the IMU with VO and the barometer carry the estimate: over the synthetic flight
// above textured ground the position drifts by less than 2% of the distance flown. the filter
// starts from the flight's initial state, as a scenario that starts in the air does.
TEST(StateEstimator, WithoutGpsVoAndImuDriftLessThanTwoPercentOfDistance) {
  const TexturedGround ground(true);
  StateEstimatorOptions options;
  const TruePose s0 = SyntheticFlight(0.0);
  StateEstimator estimator(options, s0.p_W);
  sim::ImuModel imu(sim::ImuOptions{}, 3);
  sim::BaroModel baro(sim::BaroOptions{}, 3);
  estimator.Initialize(0.0, s0.p_W, s0.v_W, s0.q_W_B);

  double distance = 0.0;
  Eigen::Vector3d last = s0.p_W;
  constexpr double kDuration = 15.0;
  for (int k = 1; k <= kDuration * 200; ++k) {
    const double t = k / 200.0;
    const TruePose s = SyntheticFlight(t);
    estimator.OnImu(imu.Measure(t, TrueSpecificForce_B(s), s.omega_B));
    if (k % 4 == 0) estimator.OnBaro(baro.Measure(t, s.p_W.z()));
    if (k % 10 == 0) {
      const Eigen::Isometry3d T_W_C = BodyPose(s) * DownwardCameraOnBody();
      estimator.OnStereo(ground.Frame(t, T_W_C, DownwardCameraOnBody()));
    }
    distance += (s.p_W - last).norm();
    last = s.p_W;
  }
  const msgs::StateEstimate e = estimator.Estimate();
  const double drift = (e.p_W - SyntheticFlight(kDuration).p_W).norm();
  std::printf("  measured: drift %.3f m over %.1f m flown (%.2f%%), vo fused until %.2f s\n", drift,
              distance, 100.0 * drift / distance, estimator.health().last_vo_fused);
  EXPECT_GT(estimator.health().last_vo_fused, kDuration - 0.5);
  EXPECT_LT(drift, 0.02 * distance);
}

}  // namespace
}  // namespace lander::estimation
