#include "autonomy/planning/landing_planner.h"

#include <octomap/OcTree.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>

#include "autonomy/planning/descent_start.h"
#include "autonomy/planning/path_pruning.h"
#include "core/validation.h"

namespace lander::planning {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// the segments whose polynomial comes within the clearance radius of an obstacle, checked
// every `spacing` metres of arc at the trajectory's peak speed
std::vector<size_t> CollidingSegments(const PolynomialTrajectory& trajectory,
                                      const CollisionChecker& checker, double spacing,
                                      double peak_speed) {
  std::vector<size_t> colliding;
  const double dt = spacing / std::max(peak_speed, 1e-3);
  for (size_t s = 0; s < trajectory.segments().size(); ++s) {
    const PolynomialSegment& segment = trajectory.segments()[s];
    const int n = std::max(1, int(std::ceil(segment.duration / dt)));
    for (int k = 0; k <= n; ++k) {
      if (!checker.IsStateValid(segment.Evaluate(segment.duration * k / n, 0))) {
        colliding.push_back(s);
        break;
      }
    }
  }
  return colliding;
}

double ArcLength(const PolynomialTrajectory& trajectory, double dt) {
  double length = 0.0;
  Eigen::Vector3d previous = trajectory.Evaluate(trajectory.start_time(), 0);
  for (double t = trajectory.start_time() + dt; t < trajectory.end_time() + dt; t += dt) {
    const Eigen::Vector3d p = trajectory.Evaluate(std::min(t, trajectory.end_time()), 0);
    length += (p - previous).norm();
    previous = p;
  }
  return length;
}

// the vertical descent as one rest-to-rest minimum-snap piece, timed so its peak speed is the
// descent speed (a rest-to-rest piece only rescales with its time: peak speed ~ 1 / T)
MinimumSnapSolution DescentSegment(const Eigen::Vector3d& hover_W,
                                   const Eigen::Vector3d& touchdown_W, double descent_speed) {
  MinimumSnapProblem problem;
  problem.waypoints_W = {hover_W, touchdown_W};
  MinimumSnapSolution unit = SolveMinimumSnap(problem, {1.0});
  if (!unit.ok) return unit;
  // the rest-to-rest profile peaks at mid-time (35/16 times length over T)
  const double peak = unit.segments[0].Evaluate(0.5, 1).norm();
  return SolveMinimumSnap(problem, {std::max(peak / descent_speed, 1e-3)});
}

LandingPlan Fail(LandingPlan plan, LandingPlanStatus status, std::string message,
                 Clock::time_point begin) {
  plan.status = status;
  plan.message = std::move(message);
  plan.summary.planning_time = Seconds(begin);
  return plan;
}

}  // namespace

std::string LandingPlannerOptions::Validate() const {
  if (!IsPositive(hover_height)) return FieldError("hover_height", hover_height, "must be > 0");
  if (!std::isfinite(max_hover_height) || max_hover_height < hover_height ||
      max_hover_height > 100.0) {
    return FieldError("max_hover_height", max_hover_height, "must be in [hover_height, 100] m");
  }
  if (!IsPositive(hover_height_step)) {
    return FieldError("hover_height_step", hover_height_step, "must be > 0 m");
  }
  if (max_approach_attempts < 1) {
    return FieldError("max_approach_attempts", max_approach_attempts, "must be >= 1");
  }
  if (!IsNonNegative(touchdown_height) || touchdown_height >= hover_height) {
    return FieldError("touchdown_height", touchdown_height, "must be >= 0 and < hover_height");
  }
  if (!IsPositive(descent_speed)) return FieldError("descent_speed", descent_speed, "must be > 0");
  if (!IsNonNegative(bounds_margin_horizontal)) {
    return FieldError("bounds_margin_horizontal", bounds_margin_horizontal, "must be >= 0");
  }
  if (!IsNonNegative(bounds_margin_up)) {
    return FieldError("bounds_margin_up", bounds_margin_up, "must be >= 0");
  }
  if (!IsNonNegative(bounds_margin_down)) {
    return FieldError("bounds_margin_down", bounds_margin_down, "must be >= 0");
  }
  if (max_collision_repairs < 0) {
    return FieldError("max_collision_repairs", max_collision_repairs, "must be >= 0");
  }
  if (!IsPositive(trajectory_check_spacing)) {
    return FieldError("trajectory_check_spacing", trajectory_check_spacing, "must be > 0");
  }
  if (std::string e = Nested("collision", collision.Validate()); !e.empty()) return e;
  if (std::string e = Nested("rrt", rrt.Validate()); !e.empty()) return e;
  if (std::string e = Nested("time_allocation", time_allocation.Validate()); !e.empty()) return e;
  if (std::string e = Nested("feasibility", feasibility.Validate()); !e.empty()) return e;
  if (std::string e = Nested("yaw", yaw.Validate()); !e.empty()) return e;
  if (descent_speed > feasibility.max_speed) {
    return FieldError("descent_speed", descent_speed, "must be <= feasibility.max_speed");
  }
  return "";
}

const char* ToString(LandingPlanStatus status) {
  switch (status) {
    case LandingPlanStatus::kSuccess:
      return "success";
    case LandingPlanStatus::kInvalidOptions:
      return "invalid options";
    case LandingPlanStatus::kStartInvalid:
      return "start invalid";
    case LandingPlanStatus::kGoalInvalid:
      return "goal invalid";
    case LandingPlanStatus::kDescentBlocked:
      return "descent blocked";
    case LandingPlanStatus::kNoPath:
      return "no path";
    case LandingPlanStatus::kTrajectoryInCollision:
      return "trajectory in collision";
    case LandingPlanStatus::kInfeasible:
      return "infeasible";
  }
  return "unknown";
}

std::string LandingPlanSummary::ToString() const {
  std::ostringstream out;
  out << "planning " << planning_time * 1e3 << " ms (search " << search_time * 1e3 << " ms, "
      << iterations << " iterations), path " << path_cost << " m, pruned " << pruned_length
      << " m, " << num_waypoints << " waypoints, trajectory " << trajectory_duration << " s / "
      << trajectory_length << " m, snap cost " << snap_cost << ", stretch " << stretch_factor
      << ", repairs " << collision_repairs;
  return out.str();
}

namespace {

// the approach from the start to the hover point (RRT* unless the straight line is clear,
// pruning, minimum snap with repairs) and the vertical descent onto the site, on the checker
// whose goal is this hover point
LandingPlan PlanVia(const CollisionChecker& checker, const msgs::StateEstimate& state,
                    const Eigen::Vector3d& site_W, const Eigen::Vector3d& hover_W,
                    const LandingPlannerOptions& options, Clock::time_point begin) {
  LandingPlan plan;
  const Eigen::Vector3d start_W = state.p_W;
  const Eigen::Vector3d touchdown_W = site_W + options.touchdown_height * Eigen::Vector3d::UnitZ();
  plan.hover_W = hover_W;
  if (!checker.IsStateValid(start_W)) {
    return Fail(std::move(plan), LandingPlanStatus::kStartInvalid,
                "the start is within " + std::to_string(options.collision.ClearanceRadius()) +
                    " m of an obstacle (or of unknown space where that blocks)",
                begin);
  }
  const double mh = options.bounds_margin_horizontal;
  const Eigen::Vector3d search_min =
      start_W.cwiseMin(hover_W) - Eigen::Vector3d(mh, mh, options.bounds_margin_down);
  const Eigen::Vector3d search_max =
      start_W.cwiseMax(hover_W) + Eigen::Vector3d(mh, mh, options.bounds_margin_up);

  // the path: RRT* unless the straight line is already clear (the search and the pruning would
  // end there anyway)
  if (checker.IsMotionValid(start_W, hover_W)) {
    plan.path_W = {start_W, hover_W};
  } else {
    const RrtStarResult search =
        PlanRrtStar(checker, start_W, hover_W, search_min, search_max, options.rrt);
    plan.summary.search_time = search.time;
    plan.summary.iterations = search.iterations;
    switch (search.status) {
      case RrtStarStatus::kSuccess:
        break;
      case RrtStarStatus::kStartInvalid:
        return Fail(std::move(plan), LandingPlanStatus::kStartInvalid, search.message, begin);
      case RrtStarStatus::kGoalInvalid:
        return Fail(std::move(plan), LandingPlanStatus::kGoalInvalid, search.message, begin);
      case RrtStarStatus::kTimeout:
      case RrtStarStatus::kIterationLimit:
        return Fail(std::move(plan), LandingPlanStatus::kNoPath, search.message, begin);
      case RrtStarStatus::kInvalidOptions:
        return Fail(std::move(plan), LandingPlanStatus::kInvalidOptions, search.message, begin);
    }
    plan.path_W = search.path_W;
  }
  plan.summary.path_cost = PathLength(plan.path_W);
  plan.waypoints_W = PrunePath(plan.path_W, checker);
  plan.summary.pruned_length = PathLength(plan.waypoints_W);

  // the approach: minimum snap through the waypoints, times optimised, stretched to the limits,
  // split where the polynomial cuts a corner into an obstacle
  std::vector<PolynomialSegment> segments;
  if (plan.waypoints_W.size() >= 2) {
    MinimumSnapProblem problem;
    problem.waypoints_W = plan.waypoints_W;
    if (options.use_start_velocity) problem.start.velocity = state.v_W;
    while (true) {
      const TimeAllocationResult times = OptimiseSegmentTimes(problem, options.time_allocation);
      plan.summary.time_evaluations += times.evaluations;
      if (!times.ok) {
        return Fail(std::move(plan), LandingPlanStatus::kInfeasible,
                    "segment times: " + times.message, begin);
      }
      const StretchResult stretch =
          StretchUntilFeasible(problem, times.times, state.t, options.feasibility);
      if (!stretch.ok) {
        return Fail(std::move(plan), LandingPlanStatus::kInfeasible, stretch.message, begin);
      }
      const std::vector<size_t> colliding =
          CollidingSegments(PolynomialTrajectory(stretch.solution.segments, state.t), checker,
                            options.trajectory_check_spacing, stretch.report.peak_speed);
      plan.summary.stretch_factor = stretch.factor;
      plan.summary.snap_cost = stretch.solution.snap_cost;
      if (colliding.empty()) {
        segments = stretch.solution.segments;
        break;
      }
      if (plan.summary.collision_repairs >= options.max_collision_repairs) {
        return Fail(std::move(plan), LandingPlanStatus::kTrajectoryInCollision,
                    "the polynomial still leaves the free space in " +
                        std::to_string(colliding.size()) + " segment(s) after " +
                        std::to_string(plan.summary.collision_repairs) + " repairs",
                    begin);
      }
      // the straight line between the waypoints is free, so pulling the polynomial toward
      // it with a midpoint converges (Richter, Bry and Roy 2016)
      for (auto it = colliding.rbegin(); it != colliding.rend(); ++it) {
        const Eigen::Vector3d mid = 0.5 * (problem.waypoints_W[*it] + problem.waypoints_W[*it + 1]);
        problem.waypoints_W.insert(problem.waypoints_W.begin() + long(*it) + 1, mid);
      }
      ++plan.summary.collision_repairs;
    }
    plan.waypoints_W = problem.waypoints_W;
  }
  plan.summary.num_waypoints = int(plan.waypoints_W.size());

  const MinimumSnapSolution descent = DescentSegment(hover_W, touchdown_W, options.descent_speed);
  if (!descent.ok) {
    return Fail(std::move(plan), LandingPlanStatus::kInfeasible, "descent: " + descent.message,
                begin);
  }
  segments.push_back(descent.segments[0]);
  plan.trajectory = PolynomialTrajectory(std::move(segments), state.t);
  plan.descent_start_time = plan.trajectory.SegmentStart(plan.trajectory.segments().size() - 1);

  YawOptions yaw = options.yaw;
  if (options.use_start_yaw) {
    const Eigen::Vector3d x_B = state.q_W_B * Eigen::Vector3d::UnitX();
    yaw.constant_yaw = std::atan2(x_B.y(), x_B.x());
  }
  plan.trajectory.ComputeYaw(yaw);

  plan.feasibility = CheckFeasibility(plan.trajectory, options.feasibility);
  if (!plan.feasibility.feasible) {
    return Fail(std::move(plan), LandingPlanStatus::kInfeasible,
                "descent: " + plan.feasibility.violation, begin);
  }
  plan.summary.trajectory_duration = plan.trajectory.Duration();
  plan.summary.trajectory_length = ArcLength(plan.trajectory, 0.01);
  plan.status = LandingPlanStatus::kSuccess;
  plan.summary.planning_time = Seconds(begin);
  plan.message = plan.summary.ToString();
  return plan;
}

// failures the hover point's height cannot mend
bool HeightCannotHelp(LandingPlanStatus status) {
  return status == LandingPlanStatus::kStartInvalid ||
         status == LandingPlanStatus::kInvalidOptions || status == LandingPlanStatus::kInfeasible;
}

}  // namespace

LandingPlan PlanLanding(const octomap::OcTree& map, const msgs::StateEstimate& state,
                        const Eigen::Vector3d& site_W, const LandingPlannerOptions& options,
                        std::shared_ptr<const SurfacePatch> surface) {
  const Clock::time_point begin = Clock::now();
  LandingPlan plan;
  if (std::string error = options.Validate(); !error.empty()) {
    return Fail(std::move(plan), LandingPlanStatus::kInvalidOptions, error, begin);
  }
  const Eigen::Vector3d start_W = state.p_W;
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  plan.hover_W = site_W + options.hover_height * up;

  // a grid snapshot of the map round every search box the range of hover points can give (and
  // the descent column), wide enough that a vehicle sphere anywhere in them stays inside it
  const double mh = options.bounds_margin_horizontal;
  const Eigen::Vector3d lowest_W = site_W + options.hover_height * up;
  const Eigen::Vector3d highest_W = site_W + options.max_hover_height * up;
  const Eigen::Vector3d search_min =
      start_W.cwiseMin(lowest_W) - Eigen::Vector3d(mh, mh, options.bounds_margin_down);
  const Eigen::Vector3d search_max =
      start_W.cwiseMax(highest_W) + Eigen::Vector3d(mh, mh, options.bounds_margin_up);
  const double pad = options.collision.ClearanceRadius() + 2.0 * map.getResolution();
  auto grid = std::make_shared<OccupancyGrid>(map, search_min.cwiseMin(site_W).array() - pad,
                                              search_max.array() + pad);
  CollisionChecker checker(grid, options.collision);
  checker.SetSurface(std::move(surface));

  // the lowest height from which the vertical descent is free; should its approach fail, the
  // next ones at least a metre higher (above the obstacles the approach met)
  const DescentStarts starts = FindDescentStarts(
      checker, site_W, options.hover_height, options.max_hover_height, options.hover_height_step);
  if (starts.heights.empty()) {
    checker.SetGoal(plan.hover_W, site_W);
    if (!checker.IsStateValid(start_W)) {
      return Fail(std::move(plan), LandingPlanStatus::kStartInvalid,
                  "the start is within " + std::to_string(options.collision.ClearanceRadius()) +
                      " m of an obstacle (or of unknown space where that blocks)",
                  begin);
    }
    plan.unseen = starts.unseen;
    return Fail(std::move(plan),
                starts.descent_blocked ? LandingPlanStatus::kDescentBlocked
                                       : LandingPlanStatus::kGoalInvalid,
                starts.message, begin);
  }
  int attempts = 0;
  double last_tried = -std::numeric_limits<double>::infinity();
  for (const double h : starts.heights) {
    if (h < last_tried + 1.0 - 1e-9) continue;
    last_tried = h;
    const Eigen::Vector3d hover_W = site_W + h * up;
    checker.SetGoal(hover_W, site_W);
    LandingPlan attempt = PlanVia(checker, state, site_W, hover_W, options, begin);
    ++attempts;
    if (attempt.status == LandingPlanStatus::kSuccess || HeightCannotHelp(attempt.status) ||
        attempts >= options.max_approach_attempts) {
      if (attempt.status != LandingPlanStatus::kSuccess && attempts > 1) {
        attempt.message += " (descent starts tried: " + std::to_string(attempts) + ")";
      }
      return attempt;
    }
    plan = std::move(attempt);
  }
  plan.message += " (descent starts tried: " + std::to_string(attempts) + ")";
  return plan;
}

}  // namespace lander::planning
