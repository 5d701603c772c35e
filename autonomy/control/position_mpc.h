#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "autonomy/control/control_status.h"
#include "autonomy/control/mpc_options.h"
#include "autonomy/control/trajectory_sampler.h"

namespace lander::control {

// everything one MPC cycle depends on besides the reference.
struct MpcProblem {
  double t = 0.0;                                 // s, now; the reference is sampled from here
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // m, vehicle position
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();  // m/s, vehicle velocity
  // m/s^2, acceleration the lagged vehicle achieves now (the model's lag state)
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();
  // m/s^2, constant acceleration the commands do not explain (drag, wind, thrust error)
  Eigen::Vector3d disturbance_W = Eigen::Vector3d::Zero();
  // m/s^2, the command of the last cycle; changes from it are penalised
  Eigen::Vector3d previous_command_W = Eigen::Vector3d::Zero();
  // m/s, sink bounds for this solve tighter than the options' (the landing envelope): one per
  // prediction step k = 1..N, or empty for the options' alone
  std::vector<double> max_sink_speed;
  // m/s^2 per block, a starting guess (the last plan shifted); empty: the reference feed-forward
  std::vector<Eigen::Vector3d> warm_start;
};

// the solved plan: commanded accelerations per block, and the states they are predicted to give.
struct MpcPlan {
  std::vector<Eigen::Vector3d> commands_W;  // m/s^2, one per block; the first is flown now
  std::vector<Eigen::Vector3d> p_W;         // m, predicted at t + k step, k = 1..N
  std::vector<Eigen::Vector3d> v_W;         // m/s, same instants
  double yaw = 0.0;                         // rad, reference heading now
};

// what one solve did (Ceres-style).
struct MpcSummary {
  ControlStatus status = ControlStatus::kOk;
  std::string message;          // why, when status is not kOk
  int iterations = 0;           // objective evaluations by nlopt, over all rounds
  int rounds = 0;               // nlopt solves: one, plus one per growth of the working set
  int working_constraints = 0;  // rows in the final working set (of PositionMpc::constraints())
  double cost = 0.0;            // value of the MPC cost for the returned plan
  double solve_time = 0.0;      // s, wall clock of the solve, for reports only
  int nlopt_result = 0;         // nlopt_result code of the optimisation
  double max_violation = 0.0;   // m/s or m/s^2, worst constraint violation of the plan
};

// the position MPC, a pure control law: linear lagged double integrator per axis, quadratic
// tracking cost, linear constraints on tilt, acceleration and velocity, solved by nlopt's
// SLSQP. the decision vector is whitened by the cost's constant Hessian (U = L^-T z), so the
// cost is |z - z*|^2 / 2 and SLSQP's identity start is the exact Hessian: it finishes in a
// couple of iterations. SLSQP sees only a working set of the constraints, grown until its
// solution breaks none of the rest. all matrices that do not depend on the state are built
// here, once.
class PositionMpc {
 public:
  // throws std::invalid_argument when the options are invalid
  explicit PositionMpc(const MpcOptions& options);

  // one solve; fills plan (always with a flyable, limit-respecting command: on solver failure
  // the warm start, clamped) and returns what happened
  MpcSummary Solve(const MpcProblem& problem, const TrajectorySampler& reference,
                   MpcPlan* plan) const;

  // the plan's commands as seen `elapsed` seconds later: the next solve's warm start
  std::vector<Eigen::Vector3d> Shift(const MpcPlan& plan, double elapsed) const;

  const MpcOptions& options() const { return options_; }
  int blocks() const { return blocks_; }
  int steps() const { return steps_; }
  int constraints() const { return static_cast<int>(rows_.size()); }

 private:
  struct Axis {
    Eigen::MatrixXd Phi_p, Phi_v;      // N x 3: position, velocity from the initial state
    Eigen::MatrixXd Gamma_p, Gamma_v;  // N x blocks: from the block inputs
    Eigen::VectorXd Psi_p, Psi_v;      // N: from the disturbance
    Eigen::VectorXd w_p, w_v;          // N: per-step weights
    Eigen::VectorXd r;                 // blocks: input weight times block length
    double r_rate = 0.0;
    Eigen::MatrixXd L;  // lower Cholesky factor of the Hessian
    Eigen::MatrixXd M;  // L^-T: U = M z
  };
  // one linear constraint: G.row(i) z <= bound - direction . v_free(step) (velocity rows) or
  // <= bound (input rows)
  enum class Limit {
    kTilt,
    kHorizontalAcceleration,
    kClimbAcceleration,
    kDescentAcceleration,
    kHorizontalSpeed,
    kClimbSpeed,
    kSinkSpeed
  };
  struct Row {
    Limit limit;
    int step = -1;                                        // 0-based prediction step, or -1
    Eigen::Vector3d direction = Eigen::Vector3d::Zero();  // on the velocity, for speed rows
    double reach = 0.0;  // s, velocity along the row per m/s^2 commanded along it throughout
  };

  // the quadratic programme of one solve over the whitened inputs z (U = M z per axis): the
  // cost is |z - z_star|^2 / 2 plus a constant
  struct Condensed {
    Eigen::VectorXd z_star;          // the unconstrained optimum
    Eigen::VectorXd z;               // the starting guess: the warm start, or the feed-forward
    Eigen::MatrixXd v_free;          // m/s, steps x 3: the predicted velocity at zero commands
    std::vector<Eigen::VectorXd> f;  // per axis, the cost's linear term in U
    double constant = 0.0;           // the cost at U = 0
  };

  void AddInputRow(Limit limit, int block, const Eigen::Vector3d& coefficients);
  void AddVelocityRow(Limit limit, int step, const Eigen::Vector3d& direction);

  // the phases of Solve, in order
  bool HasWarmStart(const MpcProblem& problem) const {
    return static_cast<int>(problem.warm_start.size()) == blocks_;
  }
  bool SampleReference(const MpcProblem& problem, const TrajectorySampler& reference,
                       std::vector<msgs::TrajectorySample>* samples) const;
  void HoldLastCommand(const MpcProblem& problem,
                       const std::vector<msgs::TrajectorySample>& samples, MpcPlan* plan) const;
  std::string CheckReference(const std::vector<msgs::TrajectorySample>& samples) const;
  Condensed CondenseCost(const MpcProblem& problem,
                         const std::vector<msgs::TrajectorySample>& samples) const;
  Eigen::VectorXd RightHandSides(const MpcProblem& problem, const Eigen::MatrixXd& v_free) const;
  Eigen::VectorXd SolveWithWorkingSet(const Condensed& qp, const Eigen::VectorXd& h, bool warm,
                                      MpcSummary* summary) const;
  void WritePlan(const MpcProblem& problem, const std::vector<msgs::TrajectorySample>& samples,
                 const Condensed& qp, const Eigen::VectorXd& solved, MpcPlan* plan,
                 MpcSummary* summary) const;

  MpcOptions options_;
  int blocks_;
  int steps_;
  std::vector<int> block_start_;  // first prediction step of each block
  Axis axis_[3];
  std::vector<Row> rows_;
  // constraint rows over the physical inputs U (3 blocks, axis-major), then over z
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> C_;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> G_;
  double polygon_scale_;       // cos(pi / sides): inscribed polygon of a circle of radius 1
  double relax_deceleration_;  // m/s^2, how fast a velocity bound closes in when violated now
};

}  // namespace lander::control
