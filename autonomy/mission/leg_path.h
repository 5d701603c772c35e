#pragma once

#include <Eigen/Core>
#include <vector>

#include "autonomy/msgs/trajectory_sample.h"

namespace lander::mission {

// a reference through straight legs: each leg starts and ends at rest and follows a trapezoidal
// speed profile (accelerate at max_acceleration, cruise at its speed, decelerate). the survey's
// lawn-mower path, the takeoff climb and the return to launch are built from it.
struct Leg {
  Eigen::Vector3d end_W = Eigen::Vector3d::Zero();  // m
  double speed = 0.5;                               // m/s, cruise speed on this leg
};

class LegPath {
 public:
  LegPath() = default;
  // from start_W at sim time start_time (s) through the legs; max_acceleration in m/s^2
  LegPath(const Eigen::Vector3d& start_W, double start_time, const std::vector<Leg>& legs,
          double max_acceleration, double yaw);

  // position, velocity and acceleration at sim time t, held at the ends
  msgs::TrajectorySample Sample(double t) const;
  double start_time() const { return start_time_; }
  double end_time() const;
  bool empty() const { return segments_.empty(); }
  Eigen::Vector3d end_W() const;
  // m, total length of the legs
  double Length() const;
  // the index of the leg being flown at sim time t (legs.size() once past the end)
  int LegAt(double t) const;

 private:
  struct Segment {
    Eigen::Vector3d from_W, to_W;
    double length = 0.0;  // m
    double t0 = 0.0;      // s, sim time the segment starts
    double duration = 0.0;
    double speed = 0.0;  // m/s, peak
    double accel = 0.0;  // m/s^2
    double ramp = 0.0;   // s, acceleration phase
    int leg = 0;         // index into the constructor's legs
  };
  std::vector<Segment> segments_;
  int num_legs_ = 0;
  Eigen::Vector3d start_W_ = Eigen::Vector3d::Zero();
  double start_time_ = 0.0;
  double yaw_ = 0.0;
};

// the lawn-mower corners over [min_W, max_W] at altitude z (m): lanes along x, spaced at most
// lane_spacing apart, starting at min_W, covering both edges
std::vector<Eigen::Vector3d> LawnMowerCorners(const Eigen::Vector2d& min_W,
                                              const Eigen::Vector2d& max_W, double z,
                                              double lane_spacing);

}  // namespace lander::mission
