// the pure MPC law against analytic cases, flown on its own (exact) model.
#include <gtest/gtest.h>

#include <cmath>

#include "autonomy/control/axis_model.h"
#include "autonomy/control/position_mpc.h"

namespace lander::control {
namespace {

constexpr double kCycle = 0.02;  // s, 50 Hz

// horizontal, climb and tilt of a commanded acceleration against the options' limits
void ExpectWithinInputLimits(const MpcOptions& o, const Eigen::Vector3d& u) {
  const double slack = 1e-6;
  EXPECT_LE(u.head<2>().norm(), o.max_horizontal_acceleration + slack) << u.transpose();
  EXPECT_LE(u.z(), o.max_climb_acceleration + slack);
  EXPECT_GE(u.z(), -o.max_descent_acceleration - slack);
  EXPECT_LE(std::atan2(u.head<2>().norm(), o.gravity + u.z()), o.max_tilt + slack);
}

// the model the MPC plans with, stepped over one control cycle
void StepModel(const MpcOptions& o, const Eigen::Vector3d& u, const Eigen::Vector3d& d,
               MpcProblem* p) {
  for (int a = 0; a < 3; ++a) {
    const AxisModel m = DiscretizeAxis(o.time_constant[a], kCycle);
    const Eigen::Vector3d s =
        m.A * Eigen::Vector3d(p->p_W[a], p->v_W[a], p->a_W[a]) + m.B * u[a] + m.E * d[a];
    p->p_W[a] = s[0];
    p->v_W[a] = s[1];
    p->a_W[a] = s[2];
  }
  p->t += kCycle;
  p->previous_command_W = u;
}

msgs::TrajectorySample Constant(double t, const Eigen::Vector3d& p, const Eigen::Vector3d& v,
                                const Eigen::Vector3d& a) {
  msgs::TrajectorySample s;
  s.t = t;
  s.p_W = p + v * t + 0.5 * a * t * t;
  s.v_W = v + a * t;
  s.a_W = a;
  return s;
}

TEST(PositionMpc, OnTheReferenceItCommandsTheFeedForward) {
  const MpcOptions o;
  const PositionMpc mpc(o);
  // a constant acceleration of 1 m/s^2 east and 0.5 up; the vehicle is on it, lag settled
  const Eigen::Vector3d a(1.0, 0.0, 0.5);
  const auto ref = [&](double t) {
    return Constant(t, Eigen::Vector3d(0, 0, 5), Eigen::Vector3d(0.5, 0, 0), a);
  };
  MpcProblem p;
  const msgs::TrajectorySample now = ref(0.0);
  p.p_W = now.p_W;
  p.v_W = now.v_W;
  p.a_W = a;
  p.previous_command_W = a;
  MpcPlan plan;
  const MpcSummary s = mpc.Solve(p, ref, &plan);
  ASSERT_EQ(s.status, ControlStatus::kOk) << s.message;
  for (const Eigen::Vector3d& u : plan.commands_W)
    EXPECT_TRUE(u.isApprox(a, 1e-5)) << u.transpose();
  EXPECT_NEAR(s.cost, 0.0, 1e-8);
  EXPECT_LE(s.max_violation, o.constraint_tolerance);
}

TEST(PositionMpc, ADisturbanceIsCancelled) {
  const PositionMpc mpc{MpcOptions{}};
  const auto hold = HoldSampler(Eigen::Vector3d(1, 2, 3), 0.0);
  MpcProblem p;
  p.p_W = Eigen::Vector3d(1, 2, 3);
  p.disturbance_W = Eigen::Vector3d(0.6, -0.3, 0.2);  // steady wind drag, say
  p.a_W = -p.disturbance_W;
  p.previous_command_W = -p.disturbance_W;
  MpcPlan plan;
  ASSERT_EQ(mpc.Solve(p, hold, &plan).status, ControlStatus::kOk);
  EXPECT_TRUE(plan.commands_W.front().isApprox(-p.disturbance_W, 1e-5));
  for (const Eigen::Vector3d& x : plan.p_W) EXPECT_LT((x - p.p_W).norm(), 1e-6);
}

TEST(PositionMpc, TenMetreStepConvergesWithinTheLimits) {
  MpcOptions o;
  o.max_horizontal_speed = 3.0;
  const PositionMpc mpc(o);
  const Eigen::Vector3d target(10, -4, 6);
  const auto hold = HoldSampler(target, 0.0);
  MpcProblem p;
  p.p_W = Eigen::Vector3d(0, 0, 2);
  MpcPlan plan;
  double max_speed = 0.0;
  for (int i = 0; i < 50 * 15; ++i) {
    const MpcSummary s = mpc.Solve(p, hold, &plan);
    ASSERT_EQ(s.status, ControlStatus::kOk) << i << ": " << s.message;
    ExpectWithinInputLimits(o, plan.commands_W.front());
    p.warm_start = mpc.Shift(plan, kCycle);
    StepModel(o, plan.commands_W.front(), Eigen::Vector3d::Zero(), &p);
    max_speed = std::max(max_speed, p.v_W.head<2>().norm());
    EXPECT_LE(p.v_W.z(), 1.01 * o.max_climb_speed);
  }
  EXPECT_LT((p.p_W - target).norm(), 1e-3);
  EXPECT_LT(p.v_W.norm(), 1e-3);
  // the bounds act on the 0.05 s prediction grid; between its points the speed drifts < 1%
  EXPECT_LE(max_speed, 1.01 * o.max_horizontal_speed);
  EXPECT_GE(max_speed, 0.9 * o.max_horizontal_speed);  // and the limit was what slowed it
}

TEST(PositionMpc, WarmStartGivesTheSameSolutionAsACold) {
  const PositionMpc mpc{MpcOptions{}};
  const auto ref = [](double t) {
    return Constant(t, Eigen::Vector3d(0, 0, 3), Eigen::Vector3d(2, 1, 0), Eigen::Vector3d::Zero());
  };
  MpcProblem p;
  p.p_W = Eigen::Vector3d(-0.5, 0.3, 2.8);
  p.v_W = Eigen::Vector3d(1.5, 0.0, 0.2);
  MpcPlan cold, warm;
  const MpcSummary s_cold = mpc.Solve(p, ref, &cold);
  p.warm_start = cold.commands_W;
  const MpcSummary s_warm = mpc.Solve(p, ref, &warm);
  ASSERT_EQ(s_cold.status, ControlStatus::kOk);
  ASSERT_EQ(s_warm.status, ControlStatus::kOk);
  for (int j = 0; j < mpc.blocks(); ++j) {
    EXPECT_TRUE(cold.commands_W[j].isApprox(warm.commands_W[j], 1e-4)) << j;
  }
  EXPECT_NEAR(s_cold.cost, s_warm.cost, 1e-6 * s_cold.cost);
  EXPECT_LE(s_warm.iterations, s_cold.iterations);
}

TEST(PositionMpc, PlanIsTheModelRolledOutUnderItsCommands) {
  const MpcOptions o;
  const PositionMpc mpc(o);
  MpcProblem p;
  p.p_W = Eigen::Vector3d(1, 1, 1);
  p.v_W = Eigen::Vector3d(0.5, -0.5, 0.0);
  p.a_W = Eigen::Vector3d(0.2, 0.0, -0.1);
  p.disturbance_W = Eigen::Vector3d(0.1, 0.2, -0.3);
  MpcPlan plan;
  ASSERT_EQ(mpc.Solve(p, HoldSampler(Eigen::Vector3d(2, 0, 2), 0.0), &plan).status,
            ControlStatus::kOk);
  for (int a = 0; a < 3; ++a) {
    const AxisModel m = DiscretizeAxis(o.time_constant[a], o.step);
    Eigen::Vector3d s(p.p_W[a], p.v_W[a], p.a_W[a]);
    int k = 0;
    for (int j = 0; j < mpc.blocks(); ++j) {
      for (int i = 0; i < o.block_lengths[j]; ++i, ++k) {
        s = m.A * s + m.B * plan.commands_W[j][a] + m.E * p.disturbance_W[a];
        EXPECT_NEAR(plan.p_W[k][a], s[0], 1e-9);
        EXPECT_NEAR(plan.v_W[k][a], s[1], 1e-9);
      }
    }
  }
}

TEST(PositionMpc, TooFastAReferenceIsReportedAndTheSpeedLimitHolds) {
  const MpcOptions o;
  const PositionMpc mpc(o);
  const auto ref = [](double t) {
    return Constant(t, Eigen::Vector3d(0, 0, 3), Eigen::Vector3d(8, 0, 0), Eigen::Vector3d::Zero());
  };
  MpcProblem p;
  p.p_W = Eigen::Vector3d(0, 0, 3);
  p.v_W = Eigen::Vector3d(4, 0, 0);
  MpcPlan plan;
  const MpcSummary s = mpc.Solve(p, ref, &plan);
  EXPECT_EQ(s.status, ControlStatus::kReferenceInfeasible);
  EXPECT_NE(s.message.find("max_horizontal_speed"), std::string::npos) << s.message;
  for (const Eigen::Vector3d& v : plan.v_W) {
    EXPECT_LE(v.head<2>().norm(), o.max_horizontal_speed + 1e-6);
  }
  for (const Eigen::Vector3d& u : plan.commands_W) ExpectWithinInputLimits(o, u);
}

TEST(PositionMpc, TooSharpAReferenceIsReportedAndTheTiltLimitHolds) {
  const MpcOptions o;
  const PositionMpc mpc(o);
  // 1 g sideways: a 45 degree tilt
  const auto ref = [](double t) {
    return Constant(t, Eigen::Vector3d(0, 0, 3), Eigen::Vector3d::Zero(),
                    Eigen::Vector3d(0, 3.0, 0));
  };
  const auto steep = [](double t) {
    msgs::TrajectorySample s;
    s.t = t;
    s.p_W = Eigen::Vector3d(0, 0, 3);
    s.a_W = Eigen::Vector3d(3.8, 0.0, -3.0);  // 3.8 east but sinking: atan(3.8 / 6.81) = 29 deg
    return s;
  };
  MpcProblem p;
  p.p_W = Eigen::Vector3d(0, 0, 3);
  MpcPlan plan;
  const MpcSummary fine = mpc.Solve(p, ref, &plan);
  EXPECT_EQ(fine.status, ControlStatus::kOk) << fine.message;  // 3 m/s^2 is within the limits
  const MpcSummary s = mpc.Solve(p, steep, &plan);
  EXPECT_EQ(s.status, ControlStatus::kReferenceInfeasible);
  EXPECT_NE(s.message.find("max_tilt"), std::string::npos) << s.message;
  for (const Eigen::Vector3d& u : plan.commands_W) ExpectWithinInputLimits(o, u);
}

TEST(PositionMpc, SinkBoundOfTheProblemHolds) {
  const MpcOptions o;
  const PositionMpc mpc(o);
  const auto ref = [](double t) {
    return Constant(t, Eigen::Vector3d(0, 0, 3), Eigen::Vector3d(0, 0, -1.0),
                    Eigen::Vector3d::Zero());
  };
  MpcProblem p;
  p.p_W = Eigen::Vector3d(0, 0, 3);
  p.v_W = Eigen::Vector3d(0, 0, -0.3);
  p.max_sink_speed.assign(mpc.steps(), 0.4);  // the landing envelope, tighter than the options
  MpcPlan plan;
  const MpcSummary s = mpc.Solve(p, ref, &plan);
  EXPECT_EQ(s.status, ControlStatus::kOk) << s.message;  // 1 m/s is within the options
  for (const Eigen::Vector3d& v : plan.v_W) EXPECT_GE(v.z(), -0.4 - 1e-6);
  EXPECT_LT(plan.v_W.back().z(), -0.39);  // it does sink, at the bound
}

TEST(PositionMpc, AVelocityBoundAlreadyBrokenClosesInInsteadOfFailing) {
  const MpcOptions o;
  const PositionMpc mpc(o);
  MpcProblem p;
  p.p_W = Eigen::Vector3d(0, 0, 3);
  p.v_W = Eigen::Vector3d(7, 0, -3);  // a gust threw it past both bounds
  MpcPlan plan;
  const MpcSummary s = mpc.Solve(p, HoldSampler(p.p_W, 0.0), &plan);
  EXPECT_EQ(s.status, ControlStatus::kOk) << s.message;
  EXPECT_LE(plan.v_W.back().head<2>().norm(), o.max_horizontal_speed);
  EXPECT_GE(plan.v_W.back().z(), -o.max_sink_speed);
}

TEST(PositionMpc, NonFiniteReferenceIsInvalidInput) {
  const PositionMpc mpc{MpcOptions{}};
  MpcProblem p;
  p.warm_start.assign(mpc.blocks(), Eigen::Vector3d(0.1, 0, 0));
  MpcPlan plan;
  const MpcSummary s = mpc.Solve(
      p,
      [](double t) {
        return Constant(t, Eigen::Vector3d(NAN, 0, 0), Eigen::Vector3d::Zero(),
                        Eigen::Vector3d::Zero());
      },
      &plan);
  EXPECT_EQ(s.status, ControlStatus::kInvalidInput);
  EXPECT_TRUE(plan.commands_W.front().isApprox(Eigen::Vector3d(0.1, 0, 0)));
}

TEST(PositionMpc, ShiftMovesThePlanForward) {
  const MpcOptions o;  // blocks of 1, 1, 2, 2, ... steps of 0.05 s
  const PositionMpc mpc(o);
  MpcPlan plan;
  for (int j = 0; j < mpc.blocks(); ++j) plan.commands_W.emplace_back(j, 0, 0);
  const std::vector<Eigen::Vector3d> shifted = mpc.Shift(plan, 0.05);
  EXPECT_EQ(shifted[0].x(), 1);                     // the old second block
  EXPECT_EQ(shifted.back().x(), mpc.blocks() - 1);  // the tail repeats
}

}  // namespace
}  // namespace lander::control
