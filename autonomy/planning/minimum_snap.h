#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "autonomy/planning/polynomial_trajectory.h"

namespace lander::planning {

// velocity, acceleration and jerk where the trajectory begins or ends (zero: at rest)
struct EndpointDerivatives {
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      // m/s
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  // m/s^2
  Eigen::Vector3d jerk = Eigen::Vector3d::Zero();          // m/s^3
};

struct MinimumSnapProblem {
  std::vector<Eigen::Vector3d> waypoints_W;  // >= 2, consecutive ones distinct
  EndpointDerivatives start;
  EndpointDerivatives end;

  std::string Validate() const;  // "" when solvable
};

struct MinimumSnapSolution {
  bool ok = false;
  std::string message;
  std::vector<PolynomialSegment> segments;
  double snap_cost = 0.0;  // m^2/s^7, integral of |snap|^2 summed over the axes
};

// the unconstrained quadratic program of Richter, Bry and Roy (2016): with the
// segment times fixed, the snap cost of each piece is a quadratic form in its endpoint
// derivatives (d = A p, J = d^T A^-T Q A^-1 d); joints share their derivatives (the mapping M),
// positions and the trajectory's endpoint derivatives are fixed (d_F), the joints' velocity,
// acceleration and jerk are free (d_P), and the optimum d_P* = -R_PP^-1 R_FP^T d_F follows
// from one Cholesky solve shared by the three axes. at the optimum, snap (and the next two
// derivatives) are continuous at every joint as well: the natural conditions of the free d_P.
MinimumSnapSolution SolveMinimumSnap(const MinimumSnapProblem& problem,
                                     const std::vector<double>& segment_times);

}  // namespace lander::planning
