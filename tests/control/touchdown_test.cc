#include <gtest/gtest.h>

#include <cmath>

#include "autonomy/control/disturbance_observer.h"
#include "autonomy/control/touchdown_detector.h"

namespace lander::control {
namespace {

constexpr double kDt = 0.02;  // s, 50 Hz

// feeds (unexplained z, v_z, height) for `seconds` from t; returns the time of touchdown or NaN
struct Feed {
  TouchdownDetector detector{TouchdownOptions{}};
  double t = 0.0;
  double Run(double seconds, double unexplained, double v_z, double height) {
    double at = NAN;
    for (int i = 0; i < std::lround(seconds / kDt); ++i, t += kDt) {
      if (detector.Update(t, unexplained, v_z, height) && std::isnan(at)) at = t;
    }
    return at;
  }
};

TEST(Touchdown, SteadyDescentIsNoTouchdown) {
  Feed f;
  EXPECT_TRUE(std::isnan(f.Run(5.0, 0.0, -0.4, 0.2)));
}

TEST(Touchdown, HoveringStillWithoutAContactIsNoTouchdown) {
  Feed f;
  EXPECT_TRUE(std::isnan(f.Run(5.0, 0.0, 0.0, 0.1)));
}

TEST(Touchdown, ContactThenRestForTheConfirmTimeIsATouchdown) {
  Feed f;
  f.Run(1.0, 0.0, -0.4, 0.05);
  const double contact = f.t;
  f.Run(kDt, 20.0, -0.05, 0.0);  // 0.4 m/s stopped within one cycle
  const double at = f.Run(1.0, 0.5, 0.0, 0.0);
  // the first 50 Hz sample at or after the confirm time
  EXPECT_GE(at, contact + TouchdownOptions{}.confirm_time - 1e-9);
  EXPECT_LT(at, contact + TouchdownOptions{}.confirm_time + kDt);
  EXPECT_TRUE(f.detector.touched_down());
}

TEST(Touchdown, DecelerationFarAboveTheExpectedGroundIsIgnored) {
  Feed f;
  f.Run(kDt, 20.0, 0.0, 2.0);  // a gust, 2 m up
  EXPECT_TRUE(std::isnan(f.Run(2.0, 0.0, 0.0, 2.0)));
}

TEST(Touchdown, ABounceNeedsANewContact) {
  Feed f;
  f.Run(kDt, 20.0, 0.0, 0.0);
  f.Run(0.1, 0.0, 0.0, 0.0);                           // at rest, not yet confirmed
  f.Run(0.6, 0.0, 0.3, 0.05);                          // bounced up, longer than the contact window
  EXPECT_TRUE(std::isnan(f.Run(1.0, 0.0, 0.0, 0.1)));  // resting in the air: no contact
  f.Run(kDt, 15.0, 0.0, 0.0);                          // the second contact
  EXPECT_FALSE(std::isnan(f.Run(1.0, 0.0, 0.0, 0.0)));
}

TEST(DisturbanceObserver, ConvergesToAConstantUnmodelledAcceleration) {
  const Eigen::Vector3d tau(0.15, 0.15, 0.05);
  DisturbanceObserver observer(DisturbanceObserverOptions{}, tau);
  const Eigen::Vector3d d(0.8, -0.5, 0.3), u(1.0, 0.0, -0.5);
  // the truth: the same lag model plus d, in closed form per cycle
  Eigen::Vector3d v = Eigen::Vector3d::Zero(), a = Eigen::Vector3d::Zero();
  observer.Update(kDt, v, u);
  for (int i = 0; i < 600; ++i) {  // 30 time constants
    for (int k = 0; k < 3; ++k) {
      const double e = std::exp(-kDt / tau[k]);
      v[k] += (u[k] + d[k]) * kDt + (a[k] - u[k]) * tau[k] * (1 - e);
      a[k] = u[k] + (a[k] - u[k]) * e;
    }
    observer.Update(kDt, v, u);
  }
  EXPECT_TRUE(observer.disturbance_W().isApprox(d, 1e-6)) << observer.disturbance_W().transpose();
  EXPECT_TRUE(observer.achieved_W().isApprox(a, 1e-12));
}

TEST(DisturbanceObserver, EstimateIsBounded) {
  DisturbanceObserverOptions options;
  options.max_disturbance = 2.0;
  DisturbanceObserver observer(options, Eigen::Vector3d::Zero());
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (int i = 0; i < 200; ++i) {
    observer.Update(kDt, v, Eigen::Vector3d::Zero());
    v.z() += 9.0 * kDt;  // something pushes hard upward
  }
  EXPECT_NEAR(observer.disturbance_W().norm(), 2.0, 1e-12);
}

}  // namespace
}  // namespace lander::control
