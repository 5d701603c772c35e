#include "autonomy/control/position_mpc.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlopt.hpp>
#include <sstream>
#include <stdexcept>

#include "autonomy/control/axis_model.h"
#include "core/validation.h"

namespace lander::control {
namespace {

// relative slack when checking the reference against the limits, so a reference planned right
// at a limit is not called infeasible for rounding
constexpr double kReferenceSlack = 1e-6;

// m/s or m/s^2: rows this close to their bound at the unconstrained optimum or the starting
// guess start in the working set
constexpr double kWorkingSetMargin = 0.05;
// rounds of constraint generation before every remaining row is added
constexpr int kMaxRounds = 5;

template <typename Rows>
Eigen::MatrixXd EveryThirdRow(const Rows& m, int offset) {
  Eigen::MatrixXd out(m.rows() / 3, m.cols());
  for (int k = 0; k < out.rows(); ++k) out.row(k) = m.row(3 * k + offset);
  return out;
}

bool IsFinite(const msgs::TrajectorySample& s) {
  return std::isfinite(s.t) && s.p_W.allFinite() && s.v_W.allFinite() && s.a_W.allFinite() &&
         s.j_W.allFinite() && std::isfinite(s.yaw);
}

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// the data nlopt's callbacks need
struct Callback {
  const Eigen::VectorXd* z_star;
  const RowMajorMatrix* G;
  const Eigen::VectorXd* h;
  int evaluations = 0;
};

double Objective(unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<Callback*>(data);
  ++c->evaluations;
  const Eigen::Map<const Eigen::VectorXd> z(x, n);
  const Eigen::VectorXd e = z - *c->z_star;
  if (grad != nullptr) Eigen::Map<Eigen::VectorXd>(grad, n) = e;
  return 0.5 * e.squaredNorm();
}

// all inequality constraints at once: G z - h <= 0, with the constant gradient G
void Constraints(unsigned m, double* result, unsigned n, const double* x, double* grad,
                 void* data) {
  auto* c = static_cast<Callback*>(data);
  const Eigen::Map<const Eigen::VectorXd> z(x, n);
  Eigen::Map<Eigen::VectorXd>(result, m) = (*c->G) * z - *c->h;
  if (grad != nullptr) {
    Eigen::Map<RowMajorMatrix>(grad, m, n) = *c->G;
  }
}

struct SlsqpResult {
  nlopt::result result = nlopt::FAILURE;
  int evaluations = 0;  // of the objective
  std::string failure;  // what nlopt threw, if it did
};

// one SLSQP solve of min |z - z_star|^2 / 2 subject to G z <= h, started from z, which it leaves
// at the solution (or at nlopt's last iterate when it throws, judged by the caller like any other)
SlsqpResult SolveSlsqp(const MpcOptions& o, const Eigen::VectorXd& z_star, const RowMajorMatrix& G,
                       const Eigen::VectorXd& h, Eigen::VectorXd& z) {
  const int n = static_cast<int>(z.size());
  Callback callback{&z_star, &G, &h};
  nlopt::opt opt(nlopt::LD_SLSQP, n);
  opt.set_min_objective(Objective, &callback);
  if (G.rows() > 0) {
    opt.add_inequality_mconstraint(Constraints, &callback,
                                   std::vector<double>(G.rows(), o.constraint_tolerance));
  }
  opt.set_xtol_rel(o.tolerance);
  opt.set_xtol_abs(o.tolerance);
  opt.set_maxeval(o.max_evaluations);
  std::vector<double> x(z.data(), z.data() + n);
  double value = 0.0;
  SlsqpResult out;
  try {
    out.result = opt.optimize(x, value);
  } catch (const std::exception& e) {
    out.failure = e.what();
    out.result = opt.last_optimize_result();
  }
  out.evaluations = callback.evaluations;
  z = Eigen::Map<const Eigen::VectorXd>(x.data(), n);
  return out;
}

}  // namespace

PositionMpc::PositionMpc(const MpcOptions& options)
    : options_(options),
      blocks_(static_cast<int>(options.block_lengths.size())),
      steps_(options.HorizonSteps()) {
  ValidOrThrow(options, "MpcOptions");
  block_start_.resize(blocks_);
  for (int j = 0, k = 0; j < blocks_; k += options.block_lengths[j], ++j) block_start_[j] = k;

  // the cost per axis: sum_k w_p (p_k - p_ref)^2 + w_v (v_k - v_ref)^2 over the steps,
  // + sum_j r len_j (U_j - u_ref_j)^2 + r_rate (U_j - U_{j-1})^2 over the blocks (U_{-1} the
  // last command): Hessian 2 (Gp' Wp Gp + Gv' Wv Gv + R + r_rate D'D)
  for (int a = 0; a < 3; ++a) {
    Axis& x = axis_[a];
    const AxisPrediction pred =
        Condense(DiscretizeAxis(options.time_constant[a], options.step), options.block_lengths);
    x.Phi_p = EveryThirdRow(pred.Phi, 0);
    x.Phi_v = EveryThirdRow(pred.Phi, 1);
    x.Gamma_p = EveryThirdRow(pred.Gamma, 0);
    x.Gamma_v = EveryThirdRow(pred.Gamma, 1);
    x.Psi_p = EveryThirdRow(pred.Psi, 0);
    x.Psi_v = EveryThirdRow(pred.Psi, 1);
    x.w_p = Eigen::VectorXd::Constant(steps_, options.position_weight[a]);
    x.w_p[steps_ - 1] += options.terminal_position_weight[a];
    x.w_v = Eigen::VectorXd::Constant(steps_, options.velocity_weight[a]);
    x.r.resize(blocks_);
    for (int j = 0; j < blocks_; ++j) {
      x.r[j] = options.acceleration_weight[a] * options.block_lengths[j];
    }
    x.r_rate = options.acceleration_rate_weight[a];
    Eigen::MatrixXd D = Eigen::MatrixXd::Identity(blocks_, blocks_);
    for (int j = 1; j < blocks_; ++j) D(j, j - 1) = -1.0;
    const Eigen::MatrixXd H =
        2.0 * (x.Gamma_p.transpose() * x.w_p.asDiagonal() * x.Gamma_p +
               x.Gamma_v.transpose() * x.w_v.asDiagonal() * x.Gamma_v +
               Eigen::MatrixXd(x.r.asDiagonal()) + x.r_rate * D.transpose() * D);
    const Eigen::LLT<Eigen::MatrixXd> llt(H);
    if (llt.info() != Eigen::Success) throw std::invalid_argument("mpc: cost is not convex");
    x.L = llt.matrixL();
    x.M = x.L.transpose().triangularView<Eigen::Upper>().solve(
        Eigen::MatrixXd::Identity(blocks_, blocks_));
  }

  // norm bounds become polygons inscribed in the circle, so they hold exactly
  const int sides = options.polygon_sides;
  polygon_scale_ = std::cos(M_PI / sides);
  C_.resize(0, 3 * blocks_);
  std::vector<Eigen::Vector3d> directions;
  for (int i = 0; i < sides; ++i) {
    const double phi = 2.0 * M_PI * i / sides;
    directions.emplace_back(std::cos(phi), std::sin(phi), 0.0);
  }
  const double tan_tilt = std::tan(options.max_tilt) * polygon_scale_;
  for (int j = 0; j < blocks_; ++j) {
    // tilt of the thrust m (U + g z_W): n . U_xy <= tan(tilt) (g + U_z)
    for (const Eigen::Vector3d& n : directions) {
      AddInputRow(Limit::kTilt, j, n - tan_tilt * Eigen::Vector3d::UnitZ());
      AddInputRow(Limit::kHorizontalAcceleration, j, n);
    }
    AddInputRow(Limit::kClimbAcceleration, j, Eigen::Vector3d::UnitZ());
    AddInputRow(Limit::kDescentAcceleration, j, -Eigen::Vector3d::UnitZ());
  }
  // velocity bounds at every prediction step: the lag lets the speed peak between block ends
  for (int k = 0; k < steps_; ++k) {
    for (const Eigen::Vector3d& n : directions) AddVelocityRow(Limit::kHorizontalSpeed, k, n);
    AddVelocityRow(Limit::kClimbSpeed, k, Eigen::Vector3d::UnitZ());
    AddVelocityRow(Limit::kSinkSpeed, k, -Eigen::Vector3d::UnitZ());
  }
  G_.resize(C_.rows(), C_.cols());
  for (int a = 0; a < 3; ++a) {
    G_.middleCols(a * blocks_, blocks_) = C_.middleCols(a * blocks_, blocks_) * axis_[a].M;
  }
  // a deceleration every axis can give while within every limit, with margin
  relax_deceleration_ = 0.5 * std::min({options.max_horizontal_acceleration * polygon_scale_,
                                        options.gravity * tan_tilt, options.max_climb_acceleration,
                                        options.max_descent_acceleration});
}

void PositionMpc::AddInputRow(Limit limit, int block, const Eigen::Vector3d& coefficients) {
  C_.conservativeResize(C_.rows() + 1, Eigen::NoChange);
  C_.row(C_.rows() - 1).setZero();
  for (int a = 0; a < 3; ++a) C_(C_.rows() - 1, a * blocks_ + block) = coefficients[a];
  rows_.push_back({limit, -1, Eigen::Vector3d::Zero(), 0.0});
}

void PositionMpc::AddVelocityRow(Limit limit, int step, const Eigen::Vector3d& direction) {
  C_.conservativeResize(C_.rows() + 1, Eigen::NoChange);
  for (int a = 0; a < 3; ++a) {
    C_.row(C_.rows() - 1).segment(a * blocks_, blocks_) = direction[a] * axis_[a].Gamma_v.row(step);
  }
  // the velocity change along the row from a unit command along it in every block
  double reach = 0.0;
  for (int a = 0; a < 3; ++a) {
    reach += direction[a] * direction[a] * axis_[a].Gamma_v.row(step).sum();
  }
  rows_.push_back({limit, step, direction, reach});
}

MpcSummary PositionMpc::Solve(const MpcProblem& problem, const TrajectorySampler& reference,
                              MpcPlan* plan) const {
  const auto start = std::chrono::steady_clock::now();
  MpcSummary summary;
  auto finish = [&](MpcSummary s) {
    s.solve_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return s;
  };

  std::vector<msgs::TrajectorySample> samples;
  if (!SampleReference(problem, reference, &samples)) {
    HoldLastCommand(problem, samples, plan);
    summary.status = ControlStatus::kInvalidInput;
    summary.message = "non-finite state or reference, or sink bounds not one per step";
    return finish(summary);
  }
  if (std::string why = CheckReference(samples); !why.empty()) {
    summary.status = ControlStatus::kReferenceInfeasible;
    summary.message = why;
  }
  const Condensed qp = CondenseCost(problem, samples);
  const Eigen::VectorXd h = RightHandSides(problem, qp.v_free);
  const Eigen::VectorXd solved = SolveWithWorkingSet(qp, h, HasWarmStart(problem), &summary);
  WritePlan(problem, samples, qp, solved, plan, &summary);
  return finish(summary);
}

// the reference at now and at every prediction step; false when it or the state is not finite,
// or the sink bounds are not one per step (samples past the first bad one stay default)
bool PositionMpc::SampleReference(const MpcProblem& problem, const TrajectorySampler& reference,
                                  std::vector<msgs::TrajectorySample>* samples) const {
  samples->assign(steps_ + 1, msgs::TrajectorySample{});
  bool finite =
      std::isfinite(problem.t) && problem.p_W.allFinite() && problem.v_W.allFinite() &&
      problem.a_W.allFinite() && problem.disturbance_W.allFinite() &&
      problem.previous_command_W.allFinite() &&
      (problem.max_sink_speed.empty() || static_cast<int>(problem.max_sink_speed.size()) == steps_);
  for (double v : problem.max_sink_speed) finite = finite && !std::isnan(v);
  for (int k = 0; k <= steps_ && finite; ++k) {
    (*samples)[k] = reference(problem.t + k * options_.step);
    finite = IsFinite((*samples)[k]);
  }
  return finite;
}

// nothing to optimise against: keep the previous command, which met the limits
void PositionMpc::HoldLastCommand(const MpcProblem& problem,
                                  const std::vector<msgs::TrajectorySample>& samples,
                                  MpcPlan* plan) const {
  plan->commands_W.assign(
      blocks_, HasWarmStart(problem) ? problem.warm_start.front() : Eigen::Vector3d::Zero());
  plan->p_W.assign(steps_, problem.p_W);
  plan->v_W.assign(steps_, problem.v_W);
  plan->yaw = std::isfinite(samples[0].yaw) ? samples[0].yaw : plan->yaw;
}

// the first limit the reference breaks, as a message; "" when it meets them all
std::string PositionMpc::CheckReference(const std::vector<msgs::TrajectorySample>& samples) const {
  const MpcOptions& o = options_;
  const double g = o.gravity;
  auto exceeds = [](double value, double limit) { return value > limit * (1.0 + kReferenceSlack); };
  for (size_t k = 0; k < samples.size(); ++k) {
    const msgs::TrajectorySample& s = samples[k];
    std::ostringstream out;
    out << "reference at now + " << k * o.step << " s: ";
    const double speed = s.v_W.head<2>().norm();
    const double acceleration = s.a_W.head<2>().norm();
    const double tilt = std::atan2(acceleration, g + s.a_W.z());
    if (exceeds(speed, o.max_horizontal_speed)) {
      out << "horizontal speed " << speed << " m/s > max_horizontal_speed "
          << o.max_horizontal_speed;
    } else if (exceeds(s.v_W.z(), o.max_climb_speed)) {
      out << "climb speed " << s.v_W.z() << " m/s > max_climb_speed " << o.max_climb_speed;
    } else if (exceeds(-s.v_W.z(), o.max_sink_speed)) {
      out << "sink speed " << -s.v_W.z() << " m/s > max_sink_speed " << o.max_sink_speed;
    } else if (exceeds(acceleration, o.max_horizontal_acceleration)) {
      out << "horizontal acceleration " << acceleration << " m/s^2 > max_horizontal_acceleration "
          << o.max_horizontal_acceleration;
    } else if (exceeds(s.a_W.z(), o.max_climb_acceleration)) {
      out << "climb acceleration " << s.a_W.z() << " m/s^2 > max_climb_acceleration "
          << o.max_climb_acceleration;
    } else if (exceeds(-s.a_W.z(), o.max_descent_acceleration)) {
      out << "descent acceleration " << -s.a_W.z() << " m/s^2 > max_descent_acceleration "
          << o.max_descent_acceleration;
    } else if (g + s.a_W.z() <= 0.0 || exceeds(tilt, o.max_tilt)) {
      out << "tilt " << tilt << " rad > max_tilt " << o.max_tilt;
    } else {
      continue;
    }
    return out.str();
  }
  return "";
}

// per axis: the free response, the linear cost term f and the whitened optimum z* = -M' f
PositionMpc::Condensed PositionMpc::CondenseCost(
    const MpcProblem& problem, const std::vector<msgs::TrajectorySample>& samples) const {
  const MpcOptions& o = options_;
  const bool warm = HasWarmStart(problem);
  const int n = 3 * blocks_;
  Condensed qp{Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::MatrixXd(steps_, 3),
               std::vector<Eigen::VectorXd>(3), 0.0};
  for (int a = 0; a < 3; ++a) {
    const Axis& x = axis_[a];
    const Eigen::Vector3d s0(problem.p_W[a], problem.v_W[a], problem.a_W[a]);
    const double d = problem.disturbance_W[a];
    Eigen::VectorXd p_ref(steps_), v_ref(steps_), u_ref = Eigen::VectorXd::Zero(blocks_);
    for (int k = 0; k < steps_; ++k) {
      p_ref[k] = samples[k + 1].p_W[a];
      v_ref[k] = samples[k + 1].v_W[a];
    }
    // the command that gives the reference acceleration: lead the lag by tau times the jerk,
    // and cancel the disturbance; averaged over the steps of each block
    for (int j = 0; j < blocks_; ++j) {
      for (int i = 0; i < o.block_lengths[j]; ++i) {
        const msgs::TrajectorySample& s = samples[block_start_[j] + i];
        u_ref[j] += s.a_W[a] + o.time_constant[a] * s.j_W[a] - d;
      }
      u_ref[j] /= o.block_lengths[j];
    }
    const Eigen::VectorXd b_p = x.Phi_p * s0 + x.Psi_p * d - p_ref;
    const Eigen::VectorXd b_v = x.Phi_v * s0 + x.Psi_v * d;
    qp.v_free.col(a) = b_v;
    const Eigen::VectorXd e_v = b_v - v_ref;
    const double u_prev = problem.previous_command_W[a];
    qp.f[a] = 2.0 * (x.Gamma_p.transpose() * x.w_p.cwiseProduct(b_p) +
                     x.Gamma_v.transpose() * x.w_v.cwiseProduct(e_v) - x.r.cwiseProduct(u_ref));
    qp.f[a][0] -= 2.0 * x.r_rate * u_prev;
    qp.constant += x.w_p.dot(b_p.cwiseAbs2()) + x.w_v.dot(e_v.cwiseAbs2()) +
                   x.r.dot(u_ref.cwiseAbs2()) + x.r_rate * u_prev * u_prev;
    qp.z_star.segment(a * blocks_, blocks_) = -x.M.transpose() * qp.f[a];
    Eigen::VectorXd u0(blocks_);
    for (int j = 0; j < blocks_; ++j) u0[j] = warm ? problem.warm_start[j][a] : u_ref[j];
    qp.z.segment(a * blocks_, blocks_) = x.L.transpose() * u0;
  }
  return qp;
}

// right-hand sides; a velocity bound the vehicle cannot meet even braking (it breaks it now,
// or its lag carries it past) closes in at a deceleration it can give, so they stay feasible
Eigen::VectorXd PositionMpc::RightHandSides(const MpcProblem& problem,
                                            const Eigen::MatrixXd& v_free) const {
  const MpcOptions& o = options_;
  Eigen::VectorXd h(rows_.size());
  for (size_t i = 0; i < rows_.size(); ++i) {
    const Row& row = rows_[i];
    double bound = 0.0;
    switch (row.limit) {
      case Limit::kTilt:
        bound = o.gravity * std::tan(o.max_tilt) * polygon_scale_;
        break;
      case Limit::kHorizontalAcceleration:
        bound = o.max_horizontal_acceleration * polygon_scale_;
        break;
      case Limit::kClimbAcceleration:
        bound = o.max_climb_acceleration;
        break;
      case Limit::kDescentAcceleration:
        bound = o.max_descent_acceleration;
        break;
      case Limit::kHorizontalSpeed:
        bound = o.max_horizontal_speed * polygon_scale_;
        break;
      case Limit::kClimbSpeed:
        bound = o.max_climb_speed;
        break;
      case Limit::kSinkSpeed:
        bound = problem.max_sink_speed.empty()
                    ? o.max_sink_speed
                    : std::min(o.max_sink_speed, problem.max_sink_speed[row.step]);
        break;
    }
    if (row.step >= 0) {
      // the velocity at this step if every block brakes along the row at relax_deceleration_
      const double free = row.direction.dot(v_free.row(row.step).transpose());
      bound = std::max(bound, free - relax_deceleration_ * row.reach);
      h[i] = bound - free;
    } else {
      h[i] = bound;
    }
  }
  return h;
}

// constraint generation: nlopt solves with a working set of rows (those the starting guess
// comes near, or without one those the unconstrained optimum breaks), and any row its
// solution breaks joins the set for another solve. when none is broken, the solution is the
// full problem's optimum (optimal over a larger feasible set, and inside the smaller one)
Eigen::VectorXd PositionMpc::SolveWithWorkingSet(const Condensed& qp, const Eigen::VectorXd& h,
                                                 bool warm, MpcSummary* summary) const {
  const MpcOptions& o = options_;
  const int n = 3 * blocks_;
  const int m = static_cast<int>(rows_.size());
  std::vector<bool> in_set(m, false);
  std::vector<int> working;
  auto add = [&](const Eigen::VectorXd& slack, double above) {
    int added = 0;
    for (int i = 0; i < m; ++i) {
      if (!in_set[i] && slack[i] > above) {
        in_set[i] = true;
        working.push_back(i);
        ++added;
      }
    }
    return added;
  };
  // the last plan's active rows when there is one: in flight the set changes little per cycle
  if (warm) {
    add(G_ * qp.z - h, -kWorkingSetMargin);
  } else {
    add(G_ * qp.z_star - h, -kWorkingSetMargin);
  }

  Eigen::VectorXd solved = qp.z;
  RowMajorMatrix G_set;
  Eigen::VectorXd h_set;
  SlsqpResult round_result;
  for (int round = 1;; ++round) {
    G_set.resize(working.size(), n);
    h_set.resize(working.size());
    for (size_t r = 0; r < working.size(); ++r) {
      G_set.row(r) = G_.row(working[r]);
      h_set[r] = h[working[r]];
    }
    round_result = SolveSlsqp(o, qp.z_star, G_set, h_set, solved);
    summary->iterations += round_result.evaluations;
    summary->rounds = round;
    if (!solved.allFinite()) break;
    const Eigen::VectorXd slack = G_ * solved - h;
    // rows it breaks join; after a few rounds every row does, so it always ends
    if (add(slack, round < kMaxRounds ? o.constraint_tolerance : -INFINITY) == 0) break;
  }
  summary->nlopt_result = static_cast<int>(round_result.result);
  summary->working_constraints = static_cast<int>(working.size());
  summary->max_violation =
      solved.allFinite() ? std::max(0.0, (G_ * solved - h).maxCoeff()) : INFINITY;
  if (summary->max_violation > 10.0 * o.constraint_tolerance) {
    summary->status = ControlStatus::kSolverFailed;
    const std::string& failure = round_result.failure;
    std::ostringstream out;
    out << "nlopt result " << summary->nlopt_result << (failure.empty() ? "" : " (" + failure + ")")
        << ", constraint violation " << summary->max_violation;
    summary->message = out.str();
    // fall back on the starting guess, which the caller built from a plan that met the limits
    solved = qp.z;
  }
  return solved;
}

// the commands of the solution, the states they are predicted to give and its cost
void PositionMpc::WritePlan(const MpcProblem& problem,
                            const std::vector<msgs::TrajectorySample>& samples, const Condensed& qp,
                            const Eigen::VectorXd& solved, MpcPlan* plan,
                            MpcSummary* summary) const {
  plan->commands_W.assign(blocks_, Eigen::Vector3d::Zero());
  plan->p_W.assign(steps_, Eigen::Vector3d::Zero());
  plan->v_W.assign(steps_, Eigen::Vector3d::Zero());
  plan->yaw = samples[0].yaw;
  summary->cost = qp.constant;
  for (int a = 0; a < 3; ++a) {
    const Axis& x = axis_[a];
    const Eigen::VectorXd za = solved.segment(a * blocks_, blocks_);
    const Eigen::VectorXd U = x.M * za;
    summary->cost += 0.5 * za.squaredNorm() + qp.f[a].dot(U);
    const Eigen::Vector3d s0(problem.p_W[a], problem.v_W[a], problem.a_W[a]);
    const double d = problem.disturbance_W[a];
    const Eigen::VectorXd p = x.Phi_p * s0 + x.Psi_p * d + x.Gamma_p * U;
    const Eigen::VectorXd v = x.Phi_v * s0 + x.Psi_v * d + x.Gamma_v * U;
    for (int j = 0; j < blocks_; ++j) plan->commands_W[j][a] = U[j];
    for (int k = 0; k < steps_; ++k) {
      plan->p_W[k][a] = p[k];
      plan->v_W[k][a] = v[k];
    }
  }
}

std::vector<Eigen::Vector3d> PositionMpc::Shift(const MpcPlan& plan, double elapsed) const {
  std::vector<Eigen::Vector3d> out;
  if (static_cast<int>(plan.commands_W.size()) != blocks_) return out;
  out.resize(blocks_);
  for (int j = 0; j < blocks_; ++j) {
    // the old plan's command at the middle of the new block
    const double t = elapsed + (block_start_[j] + 0.5 * options_.block_lengths[j]) * options_.step;
    int old = blocks_ - 1;
    for (int i = 0; i < blocks_; ++i) {
      if (t < (block_start_[i] + options_.block_lengths[i]) * options_.step) {
        old = i;
        break;
      }
    }
    out[j] = plan.commands_W[old];
  }
  return out;
}

}  // namespace lander::control
