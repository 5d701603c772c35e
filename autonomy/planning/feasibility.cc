#include "autonomy/planning/feasibility.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/validation.h"

namespace lander::planning {

std::string FeasibilityOptions::Validate() const {
  if (!IsPositive(mass)) return FieldError("mass", mass, "must be > 0");
  if (!IsPositive(max_thrust)) return FieldError("max_thrust", max_thrust, "must be > 0");
  if (!(thrust_fraction > 0.0 && thrust_fraction <= 1.0)) {
    return FieldError("thrust_fraction", thrust_fraction, "must be in (0, 1]");
  }
  if (thrust_fraction * max_thrust <= mass * kGravity) {
    return FieldError("max_thrust", max_thrust,
                      "thrust_fraction * max_thrust must exceed the weight mass * g");
  }
  if (!IsNonNegative(min_thrust) || min_thrust >= mass * kGravity) {
    return FieldError("min_thrust", min_thrust, "must be >= 0 and below the weight");
  }
  if (!IsPositive(max_speed)) return FieldError("max_speed", max_speed, "must be > 0");
  if (!IsPositive(max_acceleration)) {
    return FieldError("max_acceleration", max_acceleration, "must be > 0");
  }
  if (!(IsPositive(max_tilt) && max_tilt < M_PI / 2)) {
    return FieldError("max_tilt", max_tilt, "must be in (0, pi/2)");
  }
  if (!IsPositive(check_interval)) {
    return FieldError("check_interval", check_interval, "must be > 0");
  }
  if (!(std::isfinite(stretch_step) && stretch_step > 1.0)) {
    return FieldError("stretch_step", stretch_step, "must be > 1");
  }
  if (max_stretch_steps < 0) {
    return FieldError("max_stretch_steps", max_stretch_steps, "must be >= 0");
  }
  return "";
}

FeasibilityReport CheckFeasibility(const PolynomialTrajectory& trajectory,
                                   const FeasibilityOptions& options) {
  FeasibilityReport report;
  report.lowest_thrust = std::numeric_limits<double>::infinity();
  const double thrust_limit = options.thrust_fraction * options.max_thrust;
  const int n = int(std::ceil(trajectory.Duration() / options.check_interval));
  for (int k = 0; k <= n; ++k) {
    const double t =
        trajectory.start_time() + std::min(k * options.check_interval, trajectory.Duration());
    const Eigen::Vector3d v = trajectory.Evaluate(t, 1);
    const Eigen::Vector3d a = trajectory.Evaluate(t, 2);
    const Eigen::Vector3d f = options.mass * (a + Eigen::Vector3d(0, 0, kGravity));
    const double thrust = f.norm();
    const double tilt = std::acos(std::clamp(f.z() / std::max(thrust, 1e-12), -1.0, 1.0));
    report.peak_speed = std::max(report.peak_speed, v.norm());
    report.peak_acceleration = std::max(report.peak_acceleration, a.norm());
    report.peak_thrust = std::max(report.peak_thrust, thrust);
    report.lowest_thrust = std::min(report.lowest_thrust, thrust);
    report.peak_tilt = std::max(report.peak_tilt, tilt);
    if (!report.violation.empty()) continue;
    std::ostringstream out;
    out << " at t = " << t << " s";
    if (v.norm() > options.max_speed) {
      report.violation = FieldError("max_speed", options.max_speed, "exceeded") + out.str();
    } else if (a.norm() > options.max_acceleration) {
      report.violation =
          FieldError("max_acceleration", options.max_acceleration, "exceeded") + out.str();
    } else if (thrust > thrust_limit) {
      report.violation =
          FieldError("thrust_fraction * max_thrust", thrust_limit, "exceeded") + out.str();
    } else if (thrust < options.min_thrust) {
      report.violation = FieldError("min_thrust", options.min_thrust, "undercut") + out.str();
    } else if (tilt > options.max_tilt) {
      report.violation = FieldError("max_tilt", options.max_tilt, "exceeded") + out.str();
    }
  }
  report.feasible = report.violation.empty();
  return report;
}

StretchResult StretchUntilFeasible(const MinimumSnapProblem& problem,
                                   const std::vector<double>& times, double start_time,
                                   const FeasibilityOptions& options) {
  StretchResult result;
  if (const std::string error = options.Validate(); !error.empty()) {
    result.message = "feasibility options: " + error;
    return result;
  }
  auto attempt = [&](double factor) {
    result.factor = factor;
    result.times = times;
    for (double& t : result.times) t *= factor;
    result.solution = SolveMinimumSnap(problem, result.times);
    if (!result.solution.ok) return false;
    result.report =
        CheckFeasibility(PolynomialTrajectory(result.solution.segments, start_time), options);
    return result.report.feasible;
  };
  if (attempt(1.0)) {
    result.ok = true;
    return result;
  }
  if (!result.solution.ok) {
    result.message = result.solution.message;
    return result;
  }
  const double jump =
      std::max({1.0, result.report.peak_speed / options.max_speed,
                std::sqrt(result.report.peak_acceleration / options.max_acceleration)});
  double factor = jump > 1.0 ? jump : options.stretch_step;
  for (int step = 0; step <= options.max_stretch_steps; ++step, factor *= options.stretch_step) {
    if (attempt(factor)) {
      result.ok = true;
      return result;
    }
  }
  result.message = "still infeasible after stretching the times by " +
                   std::to_string(result.factor) + ": " + result.report.violation;
  return result;
}

}  // namespace lander::planning
