#include "autonomy/estimation/state_estimator.h"

#include <cmath>
#include <stdexcept>

#include "core/validation.h"

namespace lander::estimation {
namespace {

double TimeOf(const msgs::ImuSample& m) { return m.t; }
double TimeOf(const msgs::GpsFix& m) { return m.t; }
double TimeOf(const msgs::BaroSample& m) { return m.t; }
double TimeOf(const msgs::MagSample& m) { return m.t; }

// the heading (rad, of x_B from east, CCW) that puts the horizontal part of a field reading
// onto magnetic north (+y_W), at a tilt that maps up_B onto z_W
double CompassHeading(const Eigen::Vector3d& up_B, const Eigen::Vector3d& field_B) {
  const Eigen::Vector3d m_L =
      Eigen::Quaterniond::FromTwoVectors(up_B, Eigen::Vector3d::UnitZ()) * field_B;
  return std::atan2(m_L.x(), m_L.y());
}

}  // namespace

std::string AlignmentOptions::Validate() const {
  if (!IsPositive(time)) return FieldError("time", time, "must be > 0");
  if (min_gps_fixes < 1) return FieldError("min_gps_fixes", min_gps_fixes, "must be >= 1");
  if (!IsNonNegative(gps_timeout)) return FieldError("gps_timeout", gps_timeout, "must be >= 0");
  if (!prior_p_W.allFinite()) return FieldError("prior_p_W", prior_p_W.norm(), "must be finite");
  if (!IsPositive(prior_sigma)) return FieldError("prior_sigma", prior_sigma, "must be > 0");
  if (!IsNonNegative(gear_height)) return FieldError("gear_height", gear_height, "must be >= 0");
  if (!IsPositive(horizontal_field)) {
    return FieldError("horizontal_field", horizontal_field, "must be > 0");
  }
  return "";
}

std::string StateEstimatorOptions::Validate() const {
  if (std::string e = Nested("eskf", eskf.Validate()); !e.empty()) return e;
  if (std::string e = Nested("vo", vo.Validate()); !e.empty()) return e;
  if (std::string e = Nested("alignment", alignment.Validate()); !e.empty()) return e;
  if (!IsPositive(vo_covariance_scale) || vo_covariance_scale < 1.0) {
    return FieldError("vo_covariance_scale", vo_covariance_scale, "must be >= 1");
  }
  if (!IsNonNegative(replay_window)) {
    return FieldError("replay_window", replay_window, "must be >= 0");
  }
  return "";
}

StateEstimator::StateEstimator(const StateEstimatorOptions& options)
    : options_(ValidOrThrow(options, "StateEstimatorOptions")),
      eskf_(options.eskf),
      vo_(options.vo) {}

void StateEstimator::Initialize(double t, const Eigen::Vector3d& p_W, const Eigen::Vector3d& v_W,
                                const Eigen::Quaterniond& q_W_B) {
  eskf_.Initialize(t, p_W, v_W, q_W_B);
  health_.aligned = true;
  alignment_.t = t;
  log_.clear();
}

void StateEstimator::Accumulate(const Message& message) {
  if (const auto* imu = std::get_if<msgs::ImuSample>(&message)) {
    if (!first_imu_t_) first_imu_t_ = imu->t;
    force_sum_B_ += imu->specific_force_B;
    ++force_count_;
  } else if (const auto* fix = std::get_if<msgs::GpsFix>(&message)) {
    if (!fix->valid) return;
    gps_sum_W_ += fix->p_W;
    gps_sigma_horizontal_ = fix->sigma_horizontal;
    gps_sigma_vertical_ = fix->sigma_vertical;
    ++alignment_.gps_fixes;
  } else if (const auto* baro = std::get_if<msgs::BaroSample>(&message)) {
    baro_sum_ += baro->altitude;
    ++alignment_.baro_readings;
  } else if (const auto* mag = std::get_if<msgs::MagSample>(&message)) {
    if (!mag->valid) return;
    field_sum_B_ += mag->field_B;
    ++alignment_.mag_readings;
  }
}

void StateEstimator::TryAlign(double t) {
  const AlignmentOptions& a = options_.alignment;
  if (!first_imu_t_ || t - *first_imu_t_ < a.time || alignment_.mag_readings == 0) return;
  const bool enough_gps = alignment_.gps_fixes >= a.min_gps_fixes;
  if (!enough_gps && t - *first_imu_t_ < a.time + a.gps_timeout) return;

  const Eigen::Vector3d up_B = (force_sum_B_ / force_count_).normalized();
  const double yaw = CompassHeading(up_B, field_sum_B_ / alignment_.mag_readings);
  Eigen::Vector3d p_W, sigma;
  if (enough_gps) {
    // the mean of independent fixes: sigma / sqrt(n) on each axis
    const double n = alignment_.gps_fixes;
    p_W = gps_sum_W_ / n;
    sigma = Eigen::Vector3d(gps_sigma_horizontal_, gps_sigma_horizontal_, gps_sigma_vertical_) /
            std::sqrt(n);
  } else {
    p_W = a.prior_p_W + a.gear_height * Eigen::Vector3d::UnitZ();
    sigma = Eigen::Vector3d::Constant(a.prior_sigma);
    alignment_.gps_prior = true;
  }
  if (alignment_.baro_readings > 0) {
    // the barometer, zeroed at the launch point's pressure, knows the height far better
    p_W.z() = baro_sum_ / alignment_.baro_readings;
    sigma.z() = options_.eskf.baro_noise_sigma / std::sqrt(alignment_.baro_readings);
  }
  eskf_.InitializeAtRest(t, p_W, force_sum_B_ / force_count_, yaw);
  // never below what the filter was told to assume: GPS errors are not quite independent
  eskf_.SetPositionSigma(sigma.cwiseMax(0.05));
  health_.aligned = true;
  alignment_.t = t;
  alignment_.position_sigma = sigma;
}

void StateEstimator::Apply(const Message& message) {
  if (const auto* imu = std::get_if<msgs::ImuSample>(&message)) {
    eskf_.Propagate(*imu);
  } else if (const auto* fix = std::get_if<msgs::GpsFix>(&message)) {
    if (eskf_.UpdateGps(*fix) == UpdateStatus::kFused) health_.last_gps_fused = fix->t;
  } else if (const auto* baro = std::get_if<msgs::BaroSample>(&message)) {
    eskf_.UpdateBaro(*baro);
  } else if (const auto* mag = std::get_if<msgs::MagSample>(&message)) {
    if (options_.use_mag) eskf_.UpdateHeading(*mag, options_.alignment.horizontal_field);
  }
}

void StateEstimator::Log(const Message& message) {
  if (!health_.aligned) {
    Accumulate(message);
    if (std::holds_alternative<msgs::ImuSample>(message)) {
      TryAlign(std::get<msgs::ImuSample>(message).t);
    }
    return;
  }
  const double t = std::visit([](const auto& m) { return TimeOf(m); }, message);
  if (options_.replay_window > 0.0) {
    log_.push_back({t, eskf_, message});
    while (!log_.empty() && log_.front().t < t - options_.replay_window) log_.pop_front();
  }
  Apply(message);
}

void StateEstimator::OnImu(const msgs::ImuSample& imu) { Log(imu); }
void StateEstimator::OnGps(const msgs::GpsFix& fix) { Log(fix); }
void StateEstimator::OnBaro(const msgs::BaroSample& baro) { Log(baro); }
void StateEstimator::OnMag(const msgs::MagSample& mag) { Log(mag); }

VoResult StateEstimator::Track(const msgs::StereoFrame& frame) {
  if (!options_.use_vo || !health_.aligned) return VoResult{};
  return vo_.Track(frame);
}

void StateEstimator::OnStereo(const msgs::StereoFrame& frame) {
  if (!options_.use_vo || !health_.aligned) return;
  OnVo(frame.t, vo_.Track(frame), frame.T_B_C);
}

void StateEstimator::OnVo(double t, const VoResult& vo, const Eigen::Isometry3d& T_B_C) {
  if (!options_.use_vo || !health_.aligned) return;
  // a result of the filter's present (no latency): fused now
  if (t >= eskf_.time()) {
    FuseVo(t, vo, T_B_C);
    return;
  }
  // a result from the past: back to the filter as it was after the last message at or before
  // t, fuse there, and replay the messages since
  size_t first = 0;
  while (first < log_.size() && log_[first].t <= t) ++first;
  if (first == log_.size() || log_[first].before.time() > t) {
    ++health_.vo_too_late;  // older than the history kept
    return;
  }
  eskf_ = log_[first].before;
  FuseVo(t, vo, T_B_C);
  for (size_t i = first; i < log_.size(); ++i) {
    log_[i].before = eskf_;
    Apply(log_[i].message);
  }
  ++health_.vo_replays;
}

void StateEstimator::FuseVo(double t, const VoResult& vo, const Eigen::Isometry3d& T_B_C) {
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
