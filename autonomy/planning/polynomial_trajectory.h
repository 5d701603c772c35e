#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "autonomy/msgs/trajectory_sample.h"

namespace lander::planning {

// degree 7 per axis: the lowest degree whose snap-optimal pieces meet with continuous snap
// (Richter, Bry and Roy 2016: degree 2r - 1 minimises the r-th derivative, r = 4 for snap)
constexpr int kNumCoefficients = 8;

// one polynomial piece in normalised time tau = t / duration in [0, 1]; normalising keeps the
// coefficients of long and short pieces at the same scale
struct PolynomialSegment {
  double duration = 0.0;  // s
  // rows x, y, z (m); column i multiplies tau^i
  Eigen::Matrix<double, 3, kNumCoefficients> coefficients =
      Eigen::Matrix<double, 3, kNumCoefficients>::Zero();

  // the order-th time derivative (0 position ... 4 snap ... 7) at t in [0, duration] s
  Eigen::Vector3d Evaluate(double t, int order) const;
};

enum class YawMode {
  kConstant,    // hold YawOptions::constant_yaw throughout
  kFaceTravel,  // turn x_B to the horizontal direction of travel, rate limited
};

struct YawOptions {
  YawMode mode = YawMode::kFaceTravel;
  // rad, ENU heading of x_B: the whole way with kConstant, at the start with kFaceTravel
  double constant_yaw = 0.0;
  // m/s, horizontal speed below which the heading holds: hovering and the vertical descent have
  // no direction of travel (a vertical-only trajectory keeps constant_yaw)
  double min_speed = 0.3;
  double max_yaw_rate = 1.0;      // rad/s, the profile turns no faster than this
  double sample_interval = 0.02;  // s, spacing of the precomputed heading profile

  std::string Validate() const;
};

// a piecewise polynomial reference in sim time, sampled by the controller
class PolynomialTrajectory {
 public:
  PolynomialTrajectory() = default;
  PolynomialTrajectory(std::vector<PolynomialSegment> segments, double start_time);

  double start_time() const { return start_time_; }
  // moves the whole trajectory (and its heading profile) to begin at sim time t instead: a plan
  // delivered late is flown from its beginning when it arrives
  void Restart(double t) { start_time_ = t; }
  double end_time() const { return start_time_ + duration_; }
  double Duration() const { return duration_; }
  bool empty() const { return segments_.empty(); }
  const std::vector<PolynomialSegment>& segments() const { return segments_; }
  // s, sim time at which segment i begins (i = segments().size() gives end_time())
  double SegmentStart(size_t i) const { return start_time_ + segment_starts_[i]; }

  // the order-th derivative at sim time t, clamped to [start_time, end_time]
  Eigen::Vector3d Evaluate(double t, int order) const;

  // precomputes the heading profile; Yaw() is 0 until called
  void ComputeYaw(const YawOptions& options);
  double Yaw(double t) const;  // rad in (-pi, pi]

  // position, velocity, acceleration, jerk and yaw at sim time t (clamped to the trajectory)
  msgs::TrajectorySample Sample(double t) const;

 private:
  std::vector<PolynomialSegment> segments_;
  std::vector<double> segment_starts_;  // s from start_time_, one more than segments_
  double start_time_ = 0.0;
  double duration_ = 0.0;
  double yaw_interval_ = 0.0;
  std::vector<double> yaw_;  // rad, unwrapped, every yaw_interval_ from start_time_
};

}  // namespace lander::planning
