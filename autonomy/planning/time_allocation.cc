#include "autonomy/planning/time_allocation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlopt.hpp>

#include "core/validation.h"

namespace lander::planning {

std::string TimeAllocationOptions::Validate() const {
  if (!IsPositive(time_penalty)) return FieldError("time_penalty", time_penalty, "must be > 0");
  if (!IsPositive(min_segment_time)) {
    return FieldError("min_segment_time", min_segment_time, "must be > 0");
  }
  if (!IsPositive(max_segment_time) || max_segment_time <= min_segment_time) {
    return FieldError("max_segment_time", max_segment_time, "must be > min_segment_time");
  }
  if (!IsPositive(initial_speed)) return FieldError("initial_speed", initial_speed, "must be > 0");
  if (!IsPositive(initial_acceleration)) {
    return FieldError("initial_acceleration", initial_acceleration, "must be > 0");
  }
  if (max_evaluations < 1) return FieldError("max_evaluations", max_evaluations, "must be >= 1");
  if (!IsPositive(relative_tolerance)) {
    return FieldError("relative_tolerance", relative_tolerance, "must be > 0");
  }
  return "";
}

double TimeAllocationCost(const MinimumSnapProblem& problem, const std::vector<double>& times,
                          double time_penalty) {
  const MinimumSnapSolution solution = SolveMinimumSnap(problem, times);
  if (!solution.ok) return std::numeric_limits<double>::infinity();
  double total = 0.0;
  for (double t : times) total += t;
  return solution.snap_cost + time_penalty * total;
}

std::vector<double> InitialSegmentTimes(const MinimumSnapProblem& problem,
                                        const TimeAllocationOptions& options) {
  std::vector<double> times;
  const double v = options.initial_speed, a = options.initial_acceleration;
  for (size_t i = 1; i < problem.waypoints_W.size(); ++i) {
    const double length = (problem.waypoints_W[i] - problem.waypoints_W[i - 1]).norm();
    // accelerate, cruise, brake; a triangle when too short to reach the cruise speed
    const double t = length > v * v / a ? length / v + v / a : 2.0 * std::sqrt(length / a);
    times.push_back(std::clamp(t, options.min_segment_time, options.max_segment_time));
  }
  return times;
}

TimeAllocationResult OptimiseSegmentTimes(const MinimumSnapProblem& problem,
                                          const TimeAllocationOptions& options) {
  TimeAllocationResult result;
  if (const std::string error = options.Validate(); !error.empty()) {
    result.message = "time allocation options: " + error;
    return result;
  }
  if (const std::string error = problem.Validate(); !error.empty()) {
    result.message = error;
    return result;
  }
  result.initial_times = InitialSegmentTimes(problem, options);
  result.initial_cost = TimeAllocationCost(problem, result.initial_times, options.time_penalty);
  result.times = result.initial_times;
  result.cost = result.initial_cost;
  const size_t n = result.times.size();

  struct Context {
    const MinimumSnapProblem* problem;
    double time_penalty;
    int evaluations;
    std::vector<double> times;
  } context{&problem, options.time_penalty, 0, std::vector<double>(n)};
  auto objective = [](const std::vector<double>& x, std::vector<double>& /*gradient*/, void* data) {
    auto* c = static_cast<Context*>(data);
    ++c->evaluations;
    for (size_t i = 0; i < x.size(); ++i) c->times[i] = std::exp(x[i]);
    return TimeAllocationCost(*c->problem, c->times, c->time_penalty);
  };

  nlopt::opt opt(nlopt::LN_SBPLX, unsigned(n));
  opt.set_min_objective(objective, &context);
  opt.set_lower_bounds(std::log(options.min_segment_time));
  opt.set_upper_bounds(std::log(options.max_segment_time));
  opt.set_ftol_rel(options.relative_tolerance);
  opt.set_xtol_rel(1e-6);
  opt.set_maxeval(options.max_evaluations);
  opt.set_initial_step(0.2);  // log scale: first probes change a time by ~20 %
  std::vector<double> x(n);
  for (size_t i = 0; i < n; ++i) x[i] = std::log(result.times[i]);
  double best = result.initial_cost;
  try {
    opt.optimize(x, best);
  } catch (const std::exception& e) {
    // a stop by roundoff still leaves the best point in x; anything else keeps the guess
    if (!std::isfinite(best) || best > result.initial_cost) {
      result.message = std::string("nlopt: ") + e.what();
      result.evaluations = context.evaluations;
      result.ok = std::isfinite(result.initial_cost);
      return result;
    }
  }
  result.evaluations = context.evaluations;
  if (std::isfinite(best) && best <= result.initial_cost) {
    for (size_t i = 0; i < n; ++i) result.times[i] = std::exp(x[i]);
    result.cost = best;
  }
  result.ok = std::isfinite(result.cost);
  result.message = result.ok ? "" : "the minimum-snap problem has no solution";
  return result;
}

}  // namespace lander::planning
