#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "autonomy/estimation/eskf_options.h"
#include "autonomy/msgs/baro_sample.h"
#include "autonomy/msgs/gps_fix.h"
#include "autonomy/msgs/imu_sample.h"
#include "autonomy/msgs/mag_sample.h"
#include "autonomy/msgs/state_estimate.h"

namespace lander::estimation {

enum class UpdateStatus {
  kFused,     // the measurement corrected the state
  kRejected,  // outside the Mahalanobis gate: an outlier, counted and not fused
  kNotReady,  // the filter is not initialised yet
  kInvalid,   // the measurement itself says it is invalid (e.g. a GPS fix during a dropout)
};
const char* ToString(UpdateStatus status);

// counts per aiding source, for telemetry and tests
struct UpdateCounts {
  int fused = 0;
  int rejected = 0;
};

// error-state extended kalman filter (Sola 2017, "Quaternion kinematics for the error-state
// Kalman filter") for position, velocity, attitude, accelerometer and gyro biases and the
// barometer's drift. the IMU drives the prediction; GPS position, barometric altitude,
// visual-odometry pose and body velocity correct it, each behind a Mahalanobis gate.
//
// error state (22): [dp_W, dv_W, dtheta_B, db_a, db_g, db_baro, dp_kf_W, dtheta_kf] where the
// last six are a stochastic clone of the pose at the last visual-odometry keyframe (Roumeliotis
// and Burdick 2002), so a pose relative to the keyframe is fused with its true correlations;
// attitude errors are local: q_true = q * Exp(dtheta).
class Eskf {
 public:
  static constexpr int kN = 22;
  using Vector = Eigen::Matrix<double, kN, 1>;
  using Matrix = Eigen::Matrix<double, kN, kN>;

  explicit Eskf(const EskfOptions& options);

  // starts the filter at a known state, with the options' initial sigmas
  void Initialize(double t, const Eigen::Vector3d& p_W, const Eigen::Vector3d& v_W,
                  const Eigen::Quaterniond& q_W_B);
  // starts the filter at rest: roll and pitch from the mean specific force of a stationary
  // vehicle (it reads +g along the world's up), heading from yaw (rad)
  void InitializeAtRest(double t, const Eigen::Vector3d& p_W,
                        const Eigen::Vector3d& mean_specific_force_B, double yaw);
  // replaces the position's initial uncertainty (m, 1-sigma per axis of W), e.g. by how well
  // an average of GPS fixes knows it; right after an Initialize
  void SetPositionSigma(const Eigen::Vector3d& sigma_W);
  bool initialized() const { return initialized_; }

  // integrates the IMU from the last sample's time to this one
  void Propagate(const msgs::ImuSample& imu);

  UpdateStatus UpdateGps(const msgs::GpsFix& fix);
  UpdateStatus UpdateBaro(const msgs::BaroSample& baro);
  // the heading from a compass reading: the field, seen through the estimated tilt, points its
  // horizontal part at magnetic north (+y_W). reference: the field model's horizontal strength
  // (uT), which with the reading's sigma gives the heading noise, plus mag_heading_sigma
  UpdateStatus UpdateHeading(const msgs::MagSample& mag, double horizontal_field);
  // copies the present pose into the keyframe clone, with all its correlations
  void CloneKeyframePose();
  bool has_keyframe() const { return has_clone_; }
  // the pose of B relative to B at the keyframe clone, p_Bkf = T_Bkf_B p_B, with its 6x6
  // covariance over [translation in Bkf, rotation vector in B]
  UpdateStatus UpdateRelativePose(const Eigen::Isometry3d& T_Bkf_B,
                                  const Eigen::Matrix<double, 6, 6>& covariance);
  // the velocity of B in W expressed in B, with its 3x3 covariance (m/s)^2
  UpdateStatus UpdateBodyVelocity(const Eigen::Vector3d& v_B, const Eigen::Matrix3d& covariance);

  msgs::StateEstimate Estimate() const;

  double time() const { return t_; }
  const Eigen::Vector3d& accel_bias() const { return b_a_; }
  const Eigen::Vector3d& gyro_bias() const { return b_g_; }
  double baro_bias() const { return b_baro_; }
  const Matrix& covariance() const { return P_; }
  const UpdateCounts& gps_counts() const { return gps_; }
  const UpdateCounts& baro_counts() const { return baro_; }
  const UpdateCounts& heading_counts() const { return heading_; }
  const UpdateCounts& pose_counts() const { return pose_; }
  const UpdateCounts& velocity_counts() const { return velocity_; }

 private:
  template <int M>
  UpdateStatus Correct(const Eigen::Matrix<double, M, 1>& residual,
                       const Eigen::Matrix<double, M, kN>& H, const Eigen::Matrix<double, M, M>& R,
                       UpdateCounts& counts);
  void Inject(const Vector& dx);

  EskfOptions options_;
  bool initialized_ = false;
  bool imu_gap_ = false;  // the last IMU interval exceeded max_imu_gap
  double t_ = 0.0;        // s, time of the state

  Eigen::Vector3d p_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_W_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_W_B_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d b_a_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d b_g_ = Eigen::Vector3d::Zero();
  double b_baro_ = 0.0;
  bool has_clone_ = false;
  Eigen::Vector3d p_kf_W_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_W_Bkf_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d omega_B_ = Eigen::Vector3d::Zero();  // last bias-corrected rate
  Matrix P_ = Matrix::Zero();

  UpdateCounts gps_, baro_, heading_, pose_, velocity_;
};

}  // namespace lander::estimation
