#include "autonomy/estimation/eskf.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>

#include "autonomy/estimation/chi_square.h"
#include "autonomy/estimation/so3.h"
#include "core/validation.h"

namespace lander::estimation {
namespace {

constexpr double kGravity = 9.81;  // m/s^2
const Eigen::Vector3d kGravity_W(0.0, 0.0, -kGravity);

// offsets of the error-state blocks
constexpr int kP = 0, kV = 3, kTheta = 6, kBa = 9, kBg = 12, kBaro = 15, kPkf = 16, kThetaKf = 19;

}  // namespace

const char* ToString(UpdateStatus status) {
  switch (status) {
    case UpdateStatus::kFused:
      return "fused";
    case UpdateStatus::kRejected:
      return "rejected";
    case UpdateStatus::kNotReady:
      return "not ready";
    case UpdateStatus::kInvalid:
      return "invalid";
  }
  return "unknown";
}

Eskf::Eskf(const EskfOptions& options) : options_(options) { ValidOrThrow(options, "EskfOptions"); }

void Eskf::Initialize(double t, const Eigen::Vector3d& p_W, const Eigen::Vector3d& v_W,
                      const Eigen::Quaterniond& q_W_B) {
  t_ = t;
  p_W_ = p_W;
  v_W_ = v_W;
  q_W_B_ = q_W_B.normalized();
  b_a_.setZero();
  b_g_.setZero();
  b_baro_ = 0.0;
  has_clone_ = false;
  const auto& o = options_;
  Eigen::Matrix<double, 16, 1> sigma;
  sigma << Eigen::Vector3d::Constant(o.initial_position_sigma),
      Eigen::Vector3d::Constant(o.initial_velocity_sigma), o.initial_tilt_sigma,
      o.initial_tilt_sigma, o.initial_yaw_sigma,
      Eigen::Vector3d::Constant(o.initial_accel_bias_sigma),
      Eigen::Vector3d::Constant(o.initial_gyro_bias_sigma), o.initial_baro_bias_sigma;
  P_.setZero();
  P_.topLeftCorner<16, 16>() = sigma.cwiseAbs2().asDiagonal();
  initialized_ = true;
  imu_gap_ = false;
}

void Eskf::InitializeAtRest(double t, const Eigen::Vector3d& p_W,
                            const Eigen::Vector3d& mean_specific_force_B, double yaw) {
  // at rest the specific force is +g along the world's up, seen in B
  const Eigen::Vector3d up_B = mean_specific_force_B.normalized();
  const Eigen::Quaterniond q_B_tilt =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), up_B);
  // q_W_B = Rz(yaw) * (tilt that maps W's up onto up_B, inverted)
  const Eigen::Quaterniond q_W_B =
      Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())) * q_B_tilt.inverse();
  Initialize(t, p_W, Eigen::Vector3d::Zero(), q_W_B);
}

void Eskf::SetPositionSigma(const Eigen::Vector3d& sigma_W) {
  P_.block<3, kN>(kP, 0).setZero();
  P_.block<kN, 3>(0, kP).setZero();
  P_.block<3, 3>(kP, kP) = sigma_W.cwiseAbs2().asDiagonal();
}

void Eskf::Propagate(const msgs::ImuSample& imu) {
  if (!initialized_) return;
  const double dt = imu.t - t_;
  if (dt <= 0.0) return;
  if (dt > options_.max_imu_gap) {
    // no basis to integrate across a gap: keep the state, flag it until a position fix
    imu_gap_ = true;
    t_ = imu.t;
    return;
  }
  const Eigen::Vector3d f_B = imu.specific_force_B - b_a_;
  const Eigen::Vector3d omega_B = imu.angular_rate_B - b_g_;
  const Eigen::Matrix3d R = q_W_B_.toRotationMatrix();
  const Eigen::Vector3d a_W = R * f_B + kGravity_W;

  // nominal state (Sola 2017, eq. 260)
  p_W_ += v_W_ * dt + 0.5 * a_W * dt * dt;
  v_W_ += a_W * dt;
  const Eigen::Quaterniond dq = ExpQuat(omega_B * dt);
  q_W_B_ = (q_W_B_ * dq).normalized();
  omega_B_ = omega_B;

  // error-state transition (eq. 269) and process noise (eq. 262-268)
  Matrix F = Matrix::Identity();
  F.block<3, 3>(kP, kV) = Eigen::Matrix3d::Identity() * dt;
  F.block<3, 3>(kV, kTheta) = -R * Skew(f_B) * dt;
  F.block<3, 3>(kV, kBa) = -R * dt;
  F.block<3, 3>(kTheta, kTheta) = dq.toRotationMatrix().transpose();
  F.block<3, 3>(kTheta, kBg) = -Eigen::Matrix3d::Identity() * dt;

  const auto& o = options_;
  Vector q = Vector::Zero();  // the clone is a fixed past pose: no process noise
  q.head<16>() << Eigen::Vector3d::Zero(),
      Eigen::Vector3d::Constant(o.accel_noise_density * o.accel_noise_density * dt),
      Eigen::Vector3d::Constant(o.gyro_noise_density * o.gyro_noise_density * dt),
      Eigen::Vector3d::Constant(o.accel_bias_random_walk * o.accel_bias_random_walk * dt),
      Eigen::Vector3d::Constant(o.gyro_bias_random_walk * o.gyro_bias_random_walk * dt),
      o.baro_drift_random_walk * o.baro_drift_random_walk * dt;
  P_ = F * P_ * F.transpose();
  P_.diagonal() += q;
  t_ = imu.t;
}

template <int M>
UpdateStatus Eskf::Correct(const Eigen::Matrix<double, M, 1>& residual,
                           const Eigen::Matrix<double, M, kN>& H,
                           const Eigen::Matrix<double, M, M>& R, UpdateCounts& counts) {
  const Eigen::Matrix<double, kN, M> PHt = P_ * H.transpose();
  const Eigen::Matrix<double, M, M> S = H * PHt + R;
  const Eigen::LDLT<Eigen::Matrix<double, M, M>> S_ldlt(S);
  const double mahalanobis2 = residual.dot(S_ldlt.solve(residual));
  if (!std::isfinite(mahalanobis2) ||
      mahalanobis2 > ChiSquareQuantile(options_.gate_probability, M)) {
    ++counts.rejected;
    return UpdateStatus::kRejected;
  }
  const Eigen::Matrix<double, kN, M> K = S_ldlt.solve(PHt.transpose()).transpose();
  // joseph form keeps P symmetric positive definite under rounding
  const Matrix I_KH = Matrix::Identity() - K * H;
  P_ = I_KH * P_ * I_KH.transpose() + K * R * K.transpose();
  Inject(K * residual);
  ++counts.fused;
  return UpdateStatus::kFused;
}

void Eskf::Inject(const Vector& dx) {
  p_W_ += dx.segment<3>(kP);
  v_W_ += dx.segment<3>(kV);
  const Eigen::Vector3d dtheta = dx.segment<3>(kTheta);
  q_W_B_ = (q_W_B_ * ExpQuat(dtheta)).normalized();
  b_a_ += dx.segment<3>(kBa);
  b_g_ += dx.segment<3>(kBg);
  b_baro_ += dx(kBaro);
  const Eigen::Vector3d dtheta_kf = dx.segment<3>(kThetaKf);
  if (has_clone_) {
    p_kf_W_ += dx.segment<3>(kPkf);
    q_W_Bkf_ = (q_W_Bkf_ * ExpQuat(dtheta_kf)).normalized();
  }
  // reset of the attitude errors' covariance to the new nominal attitudes (eq. 287)
  Matrix G = Matrix::Identity();
  G.block<3, 3>(kTheta, kTheta) -= 0.5 * Skew(dtheta);
  G.block<3, 3>(kThetaKf, kThetaKf) -= 0.5 * Skew(dtheta_kf);
  P_ = G * P_ * G.transpose();
}

UpdateStatus Eskf::UpdateGps(const msgs::GpsFix& fix) {
  if (!initialized_) return UpdateStatus::kNotReady;
  if (!fix.valid) return UpdateStatus::kInvalid;
  Eigen::Matrix<double, 3, kN> H = Eigen::Matrix<double, 3, kN>::Zero();
  H.block<3, 3>(0, kP).setIdentity();
  const Eigen::Vector3d sigma(fix.sigma_horizontal, fix.sigma_horizontal, fix.sigma_vertical);
  const Eigen::Matrix3d R = sigma.cwiseAbs2().asDiagonal();
  const UpdateStatus status = Correct<3>(fix.p_W - p_W_, H, R, gps_);
  if (status == UpdateStatus::kFused) imu_gap_ = false;
  return status;
}

UpdateStatus Eskf::UpdateBaro(const msgs::BaroSample& baro) {
  if (!initialized_) return UpdateStatus::kNotReady;
  // the barometer reads altitude plus its drift
  Eigen::Matrix<double, 1, kN> H = Eigen::Matrix<double, 1, kN>::Zero();
  H(0, kP + 2) = 1.0;
  H(0, kBaro) = 1.0;
  Eigen::Matrix<double, 1, 1> residual, R;
  residual << baro.altitude - (p_W_.z() + b_baro_);
  R << options_.baro_noise_sigma * options_.baro_noise_sigma;
  return Correct<1>(residual, H, R, baro_);
}

UpdateStatus Eskf::UpdateHeading(const msgs::MagSample& mag, double horizontal_field) {
  if (!initialized_) return UpdateStatus::kNotReady;
  if (!mag.valid) return UpdateStatus::kInvalid;
  // the field in the heading-free level frame: the reading turned by the estimated tilt alone
  // (R = Rz(yaw) T, T = Ry(pitch) Rx(roll)), so the measured heading does not depend on the
  // estimated one
  const Eigen::Matrix3d R = q_W_B_.toRotationMatrix();
  const Eigen::Vector3d x_W = R.col(0);
  const double yaw = std::atan2(x_W.y(), x_W.x());
  const Eigen::Vector3d m_L =
      Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R * mag.field_B;
  const double horizontal = m_L.head<2>().norm();
  if (horizontal < 1e-6) return UpdateStatus::kInvalid;
  // at heading psi north lies at (sin psi, cos psi) in that frame: psi = atan2(m_x, m_y)
  const double measured = std::atan2(m_L.x(), m_L.y());
  Eigen::Matrix<double, 1, 1> residual, R_heading;
  residual << std::remainder(measured - yaw, 2.0 * M_PI);
  // a local attitude error dtheta turns the world by R dtheta: the heading by its z part
  Eigen::Matrix<double, 1, kN> H = Eigen::Matrix<double, 1, kN>::Zero();
  H.block<1, 3>(0, kTheta) = R.row(2);
  const double sensor = mag.sigma / std::max(horizontal_field, 1e-6);
  R_heading << sensor * sensor + options_.mag_heading_sigma * options_.mag_heading_sigma;
  return Correct<1>(residual, H, R_heading, heading_);
}

void Eskf::CloneKeyframePose() {
  if (!initialized_) return;
  p_kf_W_ = p_W_;
  q_W_Bkf_ = q_W_B_;
  // the clone equals the present pose, so it shares its covariance and correlations: P = J P J^T
  // with J copying the pose rows into the clone rows
  Matrix J = Matrix::Identity();
  J.block<3, 3>(kPkf, kPkf).setZero();
  J.block<3, 3>(kThetaKf, kThetaKf).setZero();
  J.block<3, 3>(kPkf, kP).setIdentity();
  J.block<3, 3>(kThetaKf, kTheta).setIdentity();
  P_ = J * P_ * J.transpose();
  has_clone_ = true;
}

UpdateStatus Eskf::UpdateRelativePose(const Eigen::Isometry3d& T_Bkf_B,
                                      const Eigen::Matrix<double, 6, 6>& covariance) {
  if (!initialized_ || !has_clone_) return UpdateStatus::kNotReady;
  // predicted relative pose: p_rel = R_kf^T (p - p_kf), R_rel = R_kf^T R
  const Eigen::Matrix3d R_kf_t = q_W_Bkf_.toRotationMatrix().transpose();
  const Eigen::Vector3d p_rel = R_kf_t * (p_W_ - p_kf_W_);
  const Eigen::Quaterniond q_rel = q_W_Bkf_.inverse() * q_W_B_;
  Eigen::Matrix<double, 6, 1> residual;
  residual << T_Bkf_B.translation() - p_rel,
      LogQuat(q_rel.inverse() * Eigen::Quaterniond(T_Bkf_B.linear()));
  // first order in the errors of the present pose and of the clone
  Eigen::Matrix<double, 6, kN> H = Eigen::Matrix<double, 6, kN>::Zero();
  H.block<3, 3>(0, kP) = R_kf_t;
  H.block<3, 3>(0, kPkf) = -R_kf_t;
  H.block<3, 3>(0, kThetaKf) = Skew(p_rel);
  H.block<3, 3>(3, kTheta).setIdentity();
  H.block<3, 3>(3, kThetaKf) = -q_rel.toRotationMatrix().transpose();
  return Correct<6>(residual, H, covariance, pose_);
}

UpdateStatus Eskf::UpdateBodyVelocity(const Eigen::Vector3d& v_B,
                                      const Eigen::Matrix3d& covariance) {
  if (!initialized_) return UpdateStatus::kNotReady;
  // h = R^T v; with R_true = R Exp(dtheta): h ~ R^T v + [R^T v]x dtheta
  const Eigen::Matrix3d Rt = q_W_B_.toRotationMatrix().transpose();
  const Eigen::Vector3d predicted = Rt * v_W_;
  Eigen::Matrix<double, 3, kN> H = Eigen::Matrix<double, 3, kN>::Zero();
  H.block<3, 3>(0, kV) = Rt;
  H.block<3, 3>(0, kTheta) = Skew(predicted);
  return Correct<3>(v_B - predicted, H, covariance, velocity_);
}

msgs::StateEstimate Eskf::Estimate() const {
  msgs::StateEstimate e;
  e.t = t_;
  e.p_W = p_W_;
  e.v_W = v_W_;
  e.q_W_B = q_W_B_;
  e.omega_B = omega_B_;
  e.sigma_p_W = P_.diagonal().segment<3>(kP).cwiseSqrt();
  e.sigma_v_W = P_.diagonal().segment<3>(kV).cwiseSqrt();
  e.sigma_attitude = P_.diagonal().segment<3>(kTheta).cwiseSqrt();
  const bool finite =
      p_W_.allFinite() && v_W_.allFinite() && q_W_B_.coeffs().allFinite() && P_.allFinite();
  e.healthy =
      initialized_ && finite && !imu_gap_ && e.sigma_p_W.maxCoeff() <= options_.max_position_sigma;
  return e;
}

}  // namespace lander::estimation
