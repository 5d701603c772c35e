#include "autonomy/planning/polynomial_trajectory.h"

#include <algorithm>
#include <cmath>

#include "core/validation.h"

namespace lander::planning {
namespace {

double WrapAngle(double a) {
  a = std::remainder(a, 2.0 * M_PI);  // [-pi, pi]
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

}  // namespace

Eigen::Vector3d PolynomialSegment::Evaluate(double t, int order) const {
  const double tau = duration > 0.0 ? t / duration : 0.0;
  // d^k/dt^k sum c_i tau^i = duration^-k sum i!/(i-k)! c_i tau^(i-k), by Horner from the top
  Eigen::Vector3d value = Eigen::Vector3d::Zero();
  for (int i = kNumCoefficients - 1; i >= order; --i) {
    double falling = 1.0;
    for (int m = 0; m < order; ++m) falling *= i - m;
    value = value * tau + falling * coefficients.col(i);
  }
  return value / std::pow(duration, order);
}

std::string YawOptions::Validate() const {
  if (!std::isfinite(constant_yaw))
    return FieldError("constant_yaw", constant_yaw, "must be finite");
  if (!IsNonNegative(min_speed)) return FieldError("min_speed", min_speed, "must be >= 0");
  if (!IsPositive(max_yaw_rate)) return FieldError("max_yaw_rate", max_yaw_rate, "must be > 0");
  if (!IsPositive(sample_interval)) {
    return FieldError("sample_interval", sample_interval, "must be > 0");
  }
  return "";
}

PolynomialTrajectory::PolynomialTrajectory(std::vector<PolynomialSegment> segments,
                                           double start_time)
    : segments_(std::move(segments)), start_time_(start_time) {
  segment_starts_.push_back(0.0);
  for (const PolynomialSegment& s : segments_)
    segment_starts_.push_back(segment_starts_.back() + s.duration);
  duration_ = segment_starts_.back();
}

Eigen::Vector3d PolynomialTrajectory::Evaluate(double t, int order) const {
  if (segments_.empty()) return Eigen::Vector3d::Zero();
  const double local = std::clamp(t - start_time_, 0.0, duration_);
  // the segment whose interval holds local; the last one owns its end point
  const auto it = std::upper_bound(segment_starts_.begin() + 1, segment_starts_.end() - 1, local);
  const size_t i = size_t(it - segment_starts_.begin()) - 1;
  return segments_[i].Evaluate(local - segment_starts_[i], order);
}

void PolynomialTrajectory::ComputeYaw(const YawOptions& options) {
  yaw_interval_ = options.sample_interval;
  const int n = int(std::ceil(duration_ / yaw_interval_)) + 1;
  yaw_.assign(size_t(n), options.constant_yaw);
  if (options.mode == YawMode::kConstant) return;
  const double max_step = options.max_yaw_rate * yaw_interval_;
  for (int k = 1; k < n; ++k) {
    const Eigen::Vector3d v = Evaluate(start_time_ + k * yaw_interval_, 1);
    double target = yaw_[k - 1];
    if (v.head<2>().norm() > options.min_speed) target = std::atan2(v.y(), v.x());
    // unwrapped: step the shorter way round, no faster than the rate limit
    yaw_[k] = yaw_[k - 1] + std::clamp(WrapAngle(target - yaw_[k - 1]), -max_step, max_step);
  }
}

double PolynomialTrajectory::Yaw(double t) const {
  if (yaw_.empty()) return 0.0;
  const double s = std::clamp((t - start_time_) / yaw_interval_, 0.0, double(yaw_.size() - 1));
  const size_t k = std::min(size_t(s), yaw_.size() - 1);
  const size_t k1 = std::min(k + 1, yaw_.size() - 1);
  return WrapAngle(yaw_[k] + (s - double(k)) * (yaw_[k1] - yaw_[k]));
}

msgs::TrajectorySample PolynomialTrajectory::Sample(double t) const {
  msgs::TrajectorySample sample;
  sample.t = t;
  sample.p_W = Evaluate(t, 0);
  sample.v_W = Evaluate(t, 1);
  sample.a_W = Evaluate(t, 2);
  sample.j_W = Evaluate(t, 3);
  sample.yaw = Yaw(t);
  return sample;
}

}  // namespace lander::planning
