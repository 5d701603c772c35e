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

// a VO pose is fused only against the keyframe the filter cloned: one relative to a keyframe
// taken before (e.g. while VO ran ahead of the alignment) is dropped, not fused against the
// wrong clone
TEST(StateEstimator, FusesVoPosesOnlyAgainstTheClonedKeyframe) {
  StateEstimator estimator(StateEstimatorOptions{}, Eigen::Vector3d::Zero());
  estimator.Initialize(0.0, Eigen::Vector3d(0, 0, 10), Eigen::Vector3d::Zero(),
                       Eigen::Quaterniond::Identity());
  const Eigen::Isometry3d T_B_C = DownwardCameraOnBody();
  VoResult keyframe;
  keyframe.status = VoStatus::kNewKeyframe;
  keyframe.keyframe_id = 4;
  estimator.OnVo(0.05, keyframe, T_B_C);
  // keyframe 3 was never cloned
  VoResult tracking;
  tracking.status = VoStatus::kTracking;
  tracking.keyframe_id = 3;
  tracking.covariance = 1e-4 * Eigen::Matrix<double, 6, 6>::Identity();
  estimator.OnVo(0.10, tracking, T_B_C);
  EXPECT_EQ(estimator.filter().pose_counts().fused, 0);
  EXPECT_EQ(estimator.filter().pose_counts().rejected, 0);
  tracking.keyframe_id = 4;
  estimator.OnVo(0.15, tracking, T_B_C);
  EXPECT_EQ(estimator.filter().pose_counts().fused, 1);
  EXPECT_EQ(estimator.health().last_vo_fused, 0.15);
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
