#include <benchmark/benchmark.h>

#include "autonomy/control/position_controller.h"
#include "autonomy/control/position_mpc.h"
#include "tests/control/figure_eight.h"

namespace lander::control {
namespace {

// one MPC cycle (problem build + SLSQP solve) on the figure-eight at full speed, 0.2 m off the
// reference, warm-started from the previous cycle's plan as in flight
void BM_MpcSolve(benchmark::State& state) {
  const PositionMpc mpc{MpcOptions{}};
  testing::FigureEight eight;
  eight.ramp = 1e-3;
  MpcProblem p;
  const double t = 3.0;
  const msgs::TrajectorySample now = eight(t);
  p.t = t;
  p.p_W = now.p_W + Eigen::Vector3d(0.15, -0.1, 0.08);
  p.v_W = now.v_W + Eigen::Vector3d(-0.2, 0.1, 0.0);
  p.a_W = now.a_W;
  p.disturbance_W = Eigen::Vector3d(-0.4, 0.1, 0.05);
  p.previous_command_W = now.a_W - p.disturbance_W;
  MpcPlan plan;
  mpc.Solve(p, eight, &plan);
  const std::vector<Eigen::Vector3d> warm = mpc.Shift(plan, 0.02);
  p.t += 0.02;
  int iterations = 0, working = 0;
  for (auto _ : state) {
    p.warm_start = warm;
    const MpcSummary s = mpc.Solve(p, eight, &plan);
    iterations += s.iterations;
    working += s.working_constraints;
    benchmark::DoNotOptimize(plan.commands_W.front());
  }
  state.counters["evaluations"] =
      benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
  state.counters["variables"] = 3 * mpc.blocks();
  state.counters["constraints"] = mpc.constraints();
  state.counters["working_set"] = benchmark::Counter(working, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_MpcSolve)->Name("Control/MpcSolve")->Unit(benchmark::kMicrosecond);

// one cycle with the limits active: 10 m from a held point, so tilt, acceleration and speed
// rows join the working set over several rounds
void BM_MpcSolveAtLimits(benchmark::State& state) {
  const PositionMpc mpc{MpcOptions{}};
  const TrajectorySampler hold = HoldSampler(Eigen::Vector3d(10, -4, 5), 0.0);
  MpcProblem p;
  p.p_W = Eigen::Vector3d(0, 0, 3);
  p.v_W = Eigen::Vector3d(-1, 0, 0);
  MpcPlan plan;
  mpc.Solve(p, hold, &plan);
  const std::vector<Eigen::Vector3d> warm = mpc.Shift(plan, 0.02);
  int iterations = 0, working = 0, rounds = 0;
  for (auto _ : state) {
    p.warm_start = warm;
    const MpcSummary s = mpc.Solve(p, hold, &plan);
    iterations += s.iterations;
    working += s.working_constraints;
    rounds += s.rounds;
    benchmark::DoNotOptimize(plan.commands_W.front());
  }
  state.counters["evaluations"] =
      benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
  state.counters["working_set"] = benchmark::Counter(working, benchmark::Counter::kAvgIterations);
  state.counters["rounds"] = benchmark::Counter(rounds, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_MpcSolveAtLimits)->Name("Control/MpcSolveAtLimits")->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace lander::control
