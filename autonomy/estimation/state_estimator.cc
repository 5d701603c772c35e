#include "autonomy/estimation/state_estimator.h"

#include <stdexcept>

#include "core/validation.h"

namespace lander::estimation {
namespace {}  // namespace

std::string StateEstimatorOptions::Validate() const {
  if (std::string e = Nested("eskf", eskf.Validate()); !e.empty()) return e;
  if (std::string e = Nested("vo", vo.Validate()); !e.empty()) return e;
  if (!std::isfinite(initial_yaw)) return FieldError("initial_yaw", initial_yaw, "must be finite");
  if (!IsPositive(alignment_time))
    return FieldError("alignment_time", alignment_time, "must be > 0");
  if (!IsPositive(vo_covariance_scale) || vo_covariance_scale < 1.0) {
    return FieldError("vo_covariance_scale", vo_covariance_scale, "must be >= 1");
  }
  return "";
}

StateEstimator::StateEstimator(const StateEstimatorOptions& options,
                               const Eigen::Vector3d& start_p_W)
    : options_(options), start_p_W_(start_p_W), eskf_(options.eskf), vo_(options.vo) {
  ValidOrThrow(options, "StateEstimatorOptions");
}

void StateEstimator::Initialize(double t, const Eigen::Vector3d& p_W, const Eigen::Vector3d& v_W,
                                const Eigen::Quaterniond& q_W_B) {
  eskf_.Initialize(t, p_W, v_W, q_W_B);
  health_.aligned = true;
}

void StateEstimator::OnImu(const msgs::ImuSample& imu) {
  if (health_.aligned) {
    eskf_.Propagate(imu);
    return;
  }
  if (!first_imu_t_) first_imu_t_ = imu.t;
  force_sum_B_ += imu.specific_force_B;
  ++force_count_;
  if (imu.t - *first_imu_t_ >= options_.alignment_time) {
    eskf_.InitializeAtRest(imu.t, start_p_W_, force_sum_B_ / force_count_, options_.initial_yaw);
    health_.aligned = true;
  }
}

void StateEstimator::OnGps(const msgs::GpsFix& fix) {
  if (eskf_.UpdateGps(fix) == UpdateStatus::kFused) health_.last_gps_fused = fix.t;
}

void StateEstimator::OnBaro(const msgs::BaroSample& baro) { eskf_.UpdateBaro(baro); }

void StateEstimator::OnStereo(const msgs::StereoFrame& frame) {
  if (!options_.use_vo || !health_.aligned) return;
  OnVo(frame.t, vo_.Track(frame), frame.T_B_C);
}

void StateEstimator::OnVo(double t, const VoResult& vo, const Eigen::Isometry3d& T_B_C) {
  if (!options_.use_vo || !health_.aligned) return;
  health_.vo_status = vo.status;
  health_.vo_message = vo.message;
  const auto clone = [&](int keyframe_id) {
    eskf_.CloneKeyframePose();
    cloned_keyframe_ = keyframe_id;
  };
  switch (vo.status) {
    case VoStatus::kFailed:
      return;
    case VoStatus::kNewKeyframe:
      clone(vo.keyframe_id);
      return;
    case VoStatus::kTracking:
      break;
  }
  // a pose against a keyframe the filter never saw (vo ran before the alignment finished)
  // cannot be fused; the next keyframe starts a usable chain
  if (vo.keyframe_id == cloned_keyframe_) {
    // the body motion the camera motion implies: T_Bkf_B = T_B_C T_Ckf_C T_C_B
    const Eigen::Isometry3d T_Bkf_B = T_B_C * vo.T_Ckf_C * T_B_C.inverse();
    // vo covariance over [translation, rotation] in the camera frame, rotated into the body
    Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
    A.topLeftCorner<3, 3>() = T_B_C.linear();
    A.bottomRightCorner<3, 3>() = T_B_C.linear();
    const Eigen::Matrix<double, 6, 6> covariance =
        options_.vo_covariance_scale * A * vo.covariance * A.transpose();
    if (eskf_.UpdateRelativePose(T_Bkf_B, covariance) == UpdateStatus::kFused)
      health_.last_vo_fused = t;
  }
  if (vo.became_keyframe >= 0) clone(vo.became_keyframe);
}

msgs::StateEstimate StateEstimator::Estimate() const {
  msgs::StateEstimate e = eskf_.Estimate();
  e.healthy = e.healthy && health_.aligned;
  return e;
}

}  // namespace lander::estimation
