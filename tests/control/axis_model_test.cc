#include "autonomy/control/axis_model.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lander::control {
namespace {

TEST(AxisModel, WithoutLagItIsTheExactDoubleIntegrator) {
  const double h = 0.05;
  const AxisModel m = DiscretizeAxis(0.0, h);
  // p1 = p0 + v0 h + (u + d) h^2 / 2, v1 = v0 + (u + d) h
  const Eigen::Vector3d s0(1.0, 2.0, 0.0);
  const double u = 3.0, d = -0.5;
  const Eigen::Vector3d s1 = m.A * s0 + m.B * u + m.E * d;
  EXPECT_NEAR(s1[0], 1.0 + 2.0 * h + 0.5 * (u + d) * h * h, 1e-15);
  EXPECT_NEAR(s1[1], 2.0 + (u + d) * h, 1e-15);
  EXPECT_NEAR(s1[2], u, 1e-15);
}

TEST(AxisModel, LagMatchesAFineIntegrationOfTheContinuousModel) {
  const double tau = 0.15, h = 0.05;
  const AxisModel m = DiscretizeAxis(tau, h);
  const double u = 2.0, d = 0.3;
  Eigen::Vector3d s(0.5, -1.0, -0.7);
  const Eigen::Vector3d exact = m.A * s + m.B * u + m.E * d;
  // classic Runge-Kutta on p' = v, v' = a + d, a' = (u - a) / tau
  auto f = [&](const Eigen::Vector3d& x) {
    return Eigen::Vector3d(x[1], x[2] + d, (u - x[2]) / tau);
  };
  const int n = 1000;
  const double dt = h / n;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d k1 = f(s), k2 = f(s + 0.5 * dt * k1), k3 = f(s + 0.5 * dt * k2),
                          k4 = f(s + dt * k3);
    s += dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  EXPECT_TRUE(exact.isApprox(s, 1e-12)) << exact.transpose() << " vs " << s.transpose();
}

TEST(AxisModel, CondensedPredictionEqualsTheStepByStepRollout) {
  const AxisModel m = DiscretizeAxis(0.1, 0.05);
  const std::vector<int> blocks{1, 2, 3};
  const AxisPrediction p = Condense(m, blocks);
  ASSERT_EQ(p.Phi.rows(), 18);
  ASSERT_EQ(p.Gamma.cols(), 3);
  const Eigen::Vector3d s0(1.0, -2.0, 0.5);
  const Eigen::Vector3d U(1.0, -3.0, 2.0);
  const double d = 0.4;
  const Eigen::VectorXd stacked = p.Phi * s0 + p.Gamma * U + p.Psi * d;
  Eigen::Vector3d s = s0;
  int k = 0;
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < blocks[j]; ++i, ++k) {
      s = m.A * s + m.B * U[j] + m.E * d;
      EXPECT_TRUE(stacked.segment<3>(3 * k).isApprox(s, 1e-12)) << k;
    }
  }
}

}  // namespace
}  // namespace lander::control
