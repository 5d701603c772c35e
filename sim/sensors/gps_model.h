#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "autonomy/msgs/gps_fix.h"
#include "core/random_stream.h"
#include "core/time_window.h"

namespace lander::sim {

struct GpsOptions {
  double rate = 10.0;                // Hz, fix rate
  double sigma_horizontal = 0.5;     // m, 1-sigma white noise of east and north
  double sigma_vertical = 1.0;       // m, 1-sigma white noise of up
  std::vector<TimeWindow> dropouts;  // sim-time windows [start, end) with no fix

  // "" when valid, else the first offending field
  std::string Validate() const;
};

// a gnss receiver in the local ENU frame: truth + white gaussian noise, invalid during dropouts.
class GpsModel {
 public:
  // throws std::invalid_argument if the options are invalid
  GpsModel(const GpsOptions& options, uint64_t seed);

  // one fix at sim time t of the antenna at p_W_true (m, W)
  msgs::GpsFix Measure(double t, const Eigen::Vector3d& p_W_true);

  const GpsOptions& options() const { return options_; }

 private:
  GpsOptions options_;
  RandomStream random_;
};

}  // namespace lander::sim
