#include <benchmark/benchmark.h>

#include <memory>

#include "autonomy/planning/landing_planner.h"
#include "tests/planning/polynomial_steer_rrt.h"
#include "tests/support/planning_scene.h"

namespace lander::planning {
namespace {

// a landing approach in a fully observed map
struct Scenario {
  Eigen::Vector3d start_W, site_W;
  octomap::OcTree tree;
};

// 30 m over the ground: a 12 m wide wall across the direct line, three pillars and a rubble block
// short of the site
Scenario ShortApproach() {
  std::vector<test_support::Box> boxes = test_support::GroundAndWall(8.0, 6.0, 20.0, 0.0, 0.0);
  boxes.push_back({{14.5, -3, 0}, {16, -1, 12}});
  boxes.push_back({{18, 1.5, 0}, {19.5, 4, 12}});
  boxes.push_back({{22, -4, 0}, {23.5, -1.5, 12}});
  boxes.push_back({{26, -1, 0}, {28, 1, 3}});
  return {{0, 0, 6}, {30, 2, 0}, test_support::BuildScene(boxes, {-12, -12, -1}, {42, 14, 18})};
}

// 101 m across a city block, back to the far corner: four buildings of 8 m to 16 m stand
// across or beside the direct line, the first one 14 m high right across it
Scenario CityApproach() {
  std::vector<test_support::Box> boxes = {{{-10, -10, -1}, {105, 45, 0}}};
  boxes.push_back({{20, -5, 0}, {30, 14, 14}});
  boxes.push_back({{42, 8, 0}, {54, 26, 16}});
  boxes.push_back({{62, 14, 0}, {74, 24, 12}});
  boxes.push_back({{80, 26, 0}, {88, 32, 8}});
  return {{0, 0, 10}, {95, 35, 0}, test_support::BuildScene(boxes, {-10, -10, -1}, {105, 45, 24})};
}

const Scenario& TheScenario() {
  static const Scenario scenario = ShortApproach();
  return scenario;
}

const Scenario& TheCity() {
  static const Scenario scenario = CityApproach();
  return scenario;
}

// RRT* + line-of-sight pruning + minimum snap with NLopt times + feasibility, end to end
void RunLandingPath(benchmark::State& state, const Scenario& scenario,
                    const LandingPlannerOptions& options) {
  msgs::StateEstimate start;
  start.p_W = scenario.start_W;
  LandingPlan plan;
  for (auto _ : state) {
    plan = PlanLanding(scenario.tree, start, scenario.site_W, options);
    benchmark::DoNotOptimize(plan);
  }
  if (plan.status != LandingPlanStatus::kSuccess) {
    state.SkipWithError(plan.message.c_str());
    return;
  }
  const LandingPlanSummary& s = plan.summary;
  const double approach_duration = plan.descent_start_time - plan.trajectory.start_time();
  state.counters["path_cost_m"] = s.path_cost;
  state.counters["pruned_m"] = s.pruned_length;
  state.counters["waypoints"] = s.num_waypoints;
  state.counters["rrt_iterations"] = s.iterations;
  state.counters["search_ms"] = s.search_time * 1e3;
  state.counters["duration_s"] = s.trajectory_duration;
  state.counters["length_m"] = s.trajectory_length;
  state.counters["stretch"] = s.stretch_factor;
  // the approach's snap + k_T T: the same objective as the polynomial-steer comparison
  state.counters["approach_J"] =
      s.snap_cost + options.time_allocation.time_penalty * approach_duration;
  state.counters["approach_s"] = approach_duration;
}

// the shipped options on the 30 m approach (across_m:30) and across a city block (across_m:100)
void BM_LandingPath(benchmark::State& state) {
  RunLandingPath(state, state.range(0) > 30 ? TheCity() : TheScenario(), LandingPlannerOptions{});
}
BENCHMARK(BM_LandingPath)
    ->Name("Planning/LandingPath")
    ->ArgName("across_m")
    ->Arg(30)
    ->Arg(100)
    ->Unit(benchmark::kMillisecond);

// path quality against the RRT* iteration budget (no time limit: every run ends the same way)
void BM_LandingPathIterations(benchmark::State& state) {
  LandingPlannerOptions options;
  options.rrt.max_iterations = int(state.range(0));
  options.rrt.time_limit = 60.0;
  RunLandingPath(state, TheScenario(), options);
}
BENCHMARK(BM_LandingPathIterations)
    ->Name("Planning/LandingPathIterations")
    ->Arg(250)
    ->Arg(500)
    ->Arg(1000)
    ->Arg(2000)
    ->Arg(4000)
    ->Unit(benchmark::kMillisecond);

// the paper's alternative (fig. 7): RRT* with a polynomial steer function, start to hover point
void BM_PolynomialSteerRrt(benchmark::State& state) {
  const Scenario& scenario = TheScenario();
  const LandingPlannerOptions defaults;
  const Eigen::Vector3d hover = scenario.site_W + Eigen::Vector3d(0, 0, defaults.hover_height);
  const Eigen::Vector3d lo =
      scenario.start_W.cwiseMin(hover) - Eigen::Vector3d(10, 10, defaults.bounds_margin_down);
  const Eigen::Vector3d hi =
      scenario.start_W.cwiseMax(hover) + Eigen::Vector3d(10, 10, defaults.bounds_margin_up);
  CollisionChecker checker(
      std::make_shared<OccupancyGrid>(scenario.tree, lo.array() - 2.0, hi.array() + 2.0),
      defaults.collision);
  checker.SetGoal(hover, scenario.site_W);
  testing::PolynomialSteerOptions options;
  options.rrt.max_iterations = 4000;  // in R^6 it needs far more samples than ours to connect
  options.rrt.time_limit = 10.0;
  testing::PolynomialSteerResult result;
  for (auto _ : state) {
    result = testing::PlanPolynomialSteer(checker, scenario.start_W, hover, lo, hi, options);
    benchmark::DoNotOptimize(result);
  }
  state.counters["solved"] = result.solved;
  state.counters["rrt_iterations"] = result.iterations;
  state.counters["approach_J"] = result.cost;
  state.counters["approach_s"] = result.duration;
  state.counters["length_m"] = result.length;
  state.counters["edges"] = result.edges;
}
BENCHMARK(BM_PolynomialSteerRrt)
    ->Name("Planning/PolynomialSteerRrt")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace
}  // namespace lander::planning
