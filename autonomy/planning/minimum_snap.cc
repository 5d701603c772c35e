#include "autonomy/planning/minimum_snap.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <sstream>

namespace lander::planning {
namespace {

using Matrix8d = Eigen::Matrix<double, kNumCoefficients, kNumCoefficients>;
constexpr int kDerivatives = 4;  // position, velocity, acceleration, jerk shared at each joint

// falling factorial i (i-1) ... (i-k+1): d^k/dtau^k of tau^i is this times tau^(i-k)
double Falling(int i, int k) {
  double f = 1.0;
  for (int m = 0; m < k; ++m) f *= i - m;
  return f;
}

// the per-piece matrices for duration 1: A maps coefficients to endpoint derivatives,
// H = A^-T Q A^-1 is the snap cost as a form in the endpoint derivatives
struct UnitPiece {
  Matrix8d a_inverse;
  Matrix8d h;
};

const UnitPiece& Unit() {
  static const UnitPiece unit = [] {
    Matrix8d a = Matrix8d::Zero();
    for (int k = 0; k < kDerivatives; ++k) {
      a(k, k) = Falling(k, k);  // at tau = 0 only the tau^k term survives
      for (int i = k; i < kNumCoefficients; ++i) a(kDerivatives + k, i) = Falling(i, k);
    }
    Matrix8d q = Matrix8d::Zero();  // integral over [0, 1] of (d^4/dtau^4 p)^2
    for (int i = 4; i < kNumCoefficients; ++i) {
      for (int j = 4; j < kNumCoefficients; ++j) {
        q(i, j) = Falling(i, 4) * Falling(j, 4) / double(i + j - 7);
      }
    }
    UnitPiece u;
    u.a_inverse = a.inverse();
    u.h = u.a_inverse.transpose() * q * u.a_inverse;
    u.h = 0.5 * (u.h + u.h.transpose()).eval();
    return u;
  }();
  return unit;
}

// endpoint derivatives in t scale to tau by duration^k
Eigen::Matrix<double, kNumCoefficients, 1> TimeScaling(double duration) {
  Eigen::Matrix<double, kNumCoefficients, 1> s;
  for (int k = 0; k < kDerivatives; ++k) {
    s[k] = s[kDerivatives + k] = std::pow(duration, k);
  }
  return s;
}

}  // namespace

std::string MinimumSnapProblem::Validate() const {
  if (waypoints_W.size() < 2) return "waypoints_W: needs at least 2 waypoints";
  for (size_t i = 0; i < waypoints_W.size(); ++i) {
    if (!waypoints_W[i].allFinite()) return "waypoints_W[" + std::to_string(i) + "]: not finite";
  }
  for (const EndpointDerivatives* e : {&start, &end}) {
    if (!e->velocity.allFinite() || !e->acceleration.allFinite() || !e->jerk.allFinite()) {
      return std::string(e == &start ? "start" : "end") + ": derivatives must be finite";
    }
  }
  return "";
}

MinimumSnapSolution SolveMinimumSnap(const MinimumSnapProblem& problem,
                                     const std::vector<double>& segment_times) {
  MinimumSnapSolution solution;
  if (const std::string error = problem.Validate(); !error.empty()) {
    solution.message = error;
    return solution;
  }
  const int segments = int(problem.waypoints_W.size()) - 1;
  if (int(segment_times.size()) != segments) {
    solution.message = "segment_times: needs one time per segment";
    return solution;
  }
  for (double t : segment_times) {
    if (!(std::isfinite(t) && t > 0.0)) {
      solution.message = "segment_times: every time must be > 0";
      return solution;
    }
  }

  // R: the snap cost as one quadratic form in all joint derivatives [p v a j] per joint; piece
  // s spans joints s and s+1, i.e. the consecutive block 4s .. 4s+7 (Richter's M is this
  // sharing of the joint derivatives between neighbouring pieces)
  const UnitPiece& unit = Unit();
  const int n = kDerivatives * (segments + 1);
  Eigen::MatrixXd r = Eigen::MatrixXd::Zero(n, n);
  for (int s = 0; s < segments; ++s) {
    const double t = segment_times[size_t(s)];
    const auto scale = TimeScaling(t).asDiagonal();
    // integral over t of snap^2 = t^-7 times the same over tau
    r.block<kNumCoefficients, kNumCoefficients>(kDerivatives * s, kDerivatives * s) +=
        std::pow(t, -7.0) * (scale * unit.h * scale);
  }

  // fixed: every position, and velocity..jerk at both ends; free: velocity..jerk at joints
  std::vector<int> fixed, free;
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n, 3);
  for (int j = 0; j <= segments; ++j) {
    const bool end_joint = j == 0 || j == segments;
    const EndpointDerivatives& e = j == 0 ? problem.start : problem.end;
    for (int k = 0; k < kDerivatives; ++k) {
      const int index = kDerivatives * j + k;
      if (k == 0) {
        d.row(index) = problem.waypoints_W[size_t(j)].transpose();
      } else if (end_joint) {
        d.row(index) = (k == 1 ? e.velocity : k == 2 ? e.acceleration : e.jerk).transpose();
      }
      (k == 0 || end_joint ? fixed : free).push_back(index);
    }
  }
  if (!free.empty()) {
    const int nf = int(fixed.size()), np = int(free.size());
    Eigen::MatrixXd r_pp(np, np), r_pf(np, nf), d_f(nf, 3);
    for (int a = 0; a < np; ++a) {
      for (int b = 0; b < np; ++b) r_pp(a, b) = r(free[a], free[b]);
      for (int b = 0; b < nf; ++b) r_pf(a, b) = r(free[a], fixed[b]);
    }
    for (int b = 0; b < nf; ++b) d_f.row(b) = d.row(fixed[b]);
    const Eigen::LLT<Eigen::MatrixXd> llt(r_pp);
    if (llt.info() != Eigen::Success) {
      solution.message = "R_PP is not positive definite (degenerate segment times)";
      return solution;
    }
    const Eigen::MatrixXd d_p = llt.solve(-r_pf * d_f);
    for (int a = 0; a < np; ++a) d.row(free[a]) = d_p.row(a);
  }
  solution.snap_cost = std::max(0.0, (d.transpose() * r * d).trace());

  for (int s = 0; s < segments; ++s) {
    PolynomialSegment segment;
    segment.duration = segment_times[size_t(s)];
    const Eigen::Matrix<double, kNumCoefficients, 3> d_tau =
        TimeScaling(segment.duration).asDiagonal() *
        d.block<kNumCoefficients, 3>(kDerivatives * s, 0);
    segment.coefficients = (unit.a_inverse * d_tau).transpose();
    solution.segments.push_back(segment);
  }
  solution.ok = true;
  return solution;
}

}  // namespace lander::planning
