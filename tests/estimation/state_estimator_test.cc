#include "autonomy/estimation/state_estimator.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <deque>

#include "sim/sensors/baro_model.h"
#include "sim/sensors/gps_model.h"
#include "sim/sensors/imu_model.h"
#include "sim/sensors/mag_model.h"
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
  StateEstimator estimator(StateEstimatorOptions{});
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
  StateEstimator estimator(options);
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

// the vehicle at rest on the ground for `seconds`, its sensors feeding the estimator as the
// simulator's do (imu 200 Hz, baro 50 Hz, gps and compass 10 Hz)
struct AtRest {
  Eigen::Vector3d p_W;  // m, body origin
  double yaw = 0.0;     // rad
  sim::GpsOptions gps;
  sim::MagOptions mag;
  bool with_gps = true;
  bool with_mag = true;

  void Feed(StateEstimator& estimator, double seconds, uint64_t seed) const {
    sim::ImuModel imu(sim::ImuOptions{}, seed);
    sim::BaroModel baro(sim::BaroOptions{}, seed);
    sim::GpsModel gps_model(gps, seed);
    sim::MagModel mag_model(mag, seed);
    const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    for (int k = 0; k <= seconds * 200; ++k) {
      const double t = k / 200.0;
      estimator.OnImu(
          imu.Measure(t, q.inverse() * Eigen::Vector3d(0, 0, 9.81), Eigen::Vector3d::Zero()));
      if (k % 4 == 0) estimator.OnBaro(baro.Measure(t, p_W.z()));
      if (k % 20 == 0 && with_gps) estimator.OnGps(gps_model.Measure(t, p_W));
      if (k % 20 == 0 && with_mag) estimator.OnMag(mag_model.Measure(t, q));
    }
  }
};

double Yaw(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d x = q * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

// the start is what the sensors say: the mean of the GPS fixes (with their error), the
// barometer's height, the compass's heading (with its error), never where the vehicle was put
TEST(StateEstimator, AlignsAtRestFromGpsBarometerAndCompass) {
  AtRest rest;
  rest.p_W = Eigen::Vector3d(3.0, -2.0, 0.25);
  rest.yaw = 2.5;
  rest.mag.heading_error_deg = 3.0;
  double worst_horizontal = 0.0, sum_sq = 0.0;
  const int seeds = 40;
  for (uint64_t seed = 1; seed <= seeds; ++seed) {
    StateEstimator estimator(StateEstimatorOptions{});
    rest.Feed(estimator, 1.5, seed);
    ASSERT_TRUE(estimator.health().aligned);
    const AlignmentReport& a = estimator.alignment();
    EXPECT_FALSE(a.gps_prior);
    EXPECT_GE(a.gps_fixes, 10);
    const msgs::StateEstimate e = estimator.Estimate();
    const double horizontal = (e.p_W - rest.p_W).head<2>().norm();
    worst_horizontal = std::max(worst_horizontal, horizontal);
    sum_sq += horizontal * horizontal;
    EXPECT_NEAR(e.p_W.z(), rest.p_W.z(), 0.1);  // the barometer's
    // the compass's heading, error and all
    EXPECT_NEAR(std::remainder(Yaw(e.q_W_B) - rest.yaw, 2 * M_PI), 3.0 * M_PI / 180,
                1.5 * M_PI / 180);
    EXPECT_NEAR(a.position_sigma.x(), rest.gps.sigma_horizontal / std::sqrt(a.gps_fixes), 1e-12);
  }
  // the mean of n fixes of sigma s: horizontal error rms s sqrt(2 / n)
  const double rms = std::sqrt(sum_sq / seeds);
  std::printf("  measured: initial horizontal error rms %.3f m, worst %.3f m over %d seeds\n", rms,
              worst_horizontal, seeds);
  EXPECT_GT(rms, 0.3 * rest.gps.sigma_horizontal * std::sqrt(2.0 / 11));
  EXPECT_LT(rms, 2.0 * rest.gps.sigma_horizontal * std::sqrt(2.0 / 11));
}

TEST(StateEstimator, NoHeadingWithoutACompassSoNoAlignment) {
  AtRest rest;
  rest.p_W = Eigen::Vector3d(0, 0, 0.25);
  rest.with_mag = false;
  StateEstimator estimator(StateEstimatorOptions{});
  rest.Feed(estimator, 20.0, 2);
  EXPECT_FALSE(estimator.health().aligned);
  EXPECT_FALSE(estimator.Estimate().healthy);
}

TEST(StateEstimator, WithoutGpsItStartsAtThePriorAfterTheTimeout) {
  AtRest rest;
  rest.p_W = Eigen::Vector3d(0.4, 0.3, 0.25);
  rest.with_gps = false;
  StateEstimatorOptions options;
  StateEstimator estimator(options);
  rest.Feed(estimator, options.alignment.time + options.alignment.gps_timeout - 0.1, 3);
  EXPECT_FALSE(estimator.health().aligned);
  StateEstimator late(options);
  rest.Feed(late, options.alignment.time + options.alignment.gps_timeout + 0.1, 3);
  ASSERT_TRUE(late.health().aligned);
  EXPECT_TRUE(late.alignment().gps_prior);
  EXPECT_NEAR(late.Estimate().p_W.x(), options.alignment.prior_p_W.x(), 1e-3);
  EXPECT_NEAR(late.Estimate().sigma_p_W.x(), options.alignment.prior_sigma, 0.05);
}

// a VO result delivered 30 ms after its frame (onboard.latency.vo) is fused at the frame's time
// by going back and replaying the sensor messages since: the estimate is the one a result on
// time gives, to the last bit
TEST(StateEstimator, ALateVoResultIsFusedAtItsOwnTime) {
  const TexturedGround ground(true);
  const TruePose s0 = SyntheticFlight(0.0);
  StateEstimator on_time(StateEstimatorOptions{}), late(StateEstimatorOptions{});
  on_time.Initialize(0.0, s0.p_W, s0.v_W, s0.q_W_B);
  late.Initialize(0.0, s0.p_W, s0.v_W, s0.q_W_B);
  sim::ImuModel imu(sim::ImuOptions{}, 5);
  sim::BaroModel baro(sim::BaroOptions{}, 5);
  sim::GpsModel gps(sim::GpsOptions{}, 5);
  struct Pending {
    double due, t;
    VoResult vo;
  };
  std::deque<Pending> pending;
  const Eigen::Isometry3d T_B_C = DownwardCameraOnBody();
  for (int k = 1; k <= 5 * 200; ++k) {
    const double t = k / 200.0;
    const TruePose s = SyntheticFlight(t);
    while (!pending.empty() && pending.front().due <= t) {
      late.OnVo(pending.front().t, pending.front().vo, T_B_C);
      pending.pop_front();
    }
    const msgs::ImuSample sample = imu.Measure(t, TrueSpecificForce_B(s), s.omega_B);
    on_time.OnImu(sample);
    late.OnImu(sample);
    if (k % 4 == 0) {
      const msgs::BaroSample b = baro.Measure(t, s.p_W.z());
      on_time.OnBaro(b);
      late.OnBaro(b);
    }
    if (k % 20 == 0) {
      const msgs::GpsFix fix = gps.Measure(t, s.p_W);
      on_time.OnGps(fix);
      late.OnGps(fix);
    }
    if (k % 10 == 0) {
      const msgs::StereoFrame frame = ground.Frame(t, BodyPose(s) * T_B_C, T_B_C);
      const VoResult vo = on_time.Track(frame);
      on_time.OnVo(t, vo, T_B_C);
      pending.push_back({t + 0.03, t, late.Track(frame)});
    }
  }
  while (!pending.empty()) {  // what is still under way arrives before the comparison
    late.OnVo(pending.front().t, pending.front().vo, T_B_C);
    pending.pop_front();
  }
  EXPECT_GT(late.health().vo_replays, 40);
  EXPECT_EQ(late.health().vo_too_late, 0);
  EXPECT_EQ(late.filter().pose_counts().fused, on_time.filter().pose_counts().fused);
  EXPECT_EQ(late.Estimate().p_W, on_time.Estimate().p_W);
  EXPECT_EQ(late.Estimate().q_W_B.coeffs(), on_time.Estimate().q_W_B.coeffs());
}

TEST(StateEstimator, AResultOlderThanTheReplayWindowIsDropped) {
  StateEstimatorOptions options;
  options.replay_window = 0.1;
  StateEstimator estimator(options);
  estimator.Initialize(0.0, Eigen::Vector3d(0, 0, 10), Eigen::Vector3d::Zero(),
                       Eigen::Quaterniond::Identity());
  sim::ImuModel imu(sim::ImuOptions{}, 6);
  for (int k = 1; k <= 100; ++k) {
    estimator.OnImu(imu.Measure(k / 200.0, Eigen::Vector3d(0, 0, 9.81), Eigen::Vector3d::Zero()));
  }
  VoResult keyframe;
  keyframe.status = VoStatus::kNewKeyframe;
  keyframe.keyframe_id = 1;
  estimator.OnVo(0.2, keyframe, DownwardCameraOnBody());  // 0.3 s old: beyond the window
  EXPECT_EQ(estimator.health().vo_too_late, 1);
  EXPECT_FALSE(estimator.filter().has_keyframe());
}

}  // namespace
}  // namespace lander::estimation
