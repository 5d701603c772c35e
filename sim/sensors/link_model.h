#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "autonomy/msgs/link_status.h"
#include "core/time_window.h"

namespace lander::sim {

struct LinkOptions {
  double rate = 10.0;              // Hz, link status report rate
  std::vector<TimeWindow> losses;  // sim-time windows [start, end) with the link down

  // "" when valid, else the first offending field
  std::string Validate() const;
};

// the c2 radio link: up except inside the scripted loss windows. deterministic: no randomness.
class LinkModel {
 public:
  // throws std::invalid_argument if the options are invalid
  explicit LinkModel(const LinkOptions& options);

  msgs::LinkStatus Status(double t) const;

  const LinkOptions& options() const { return options_; }

 private:
  LinkOptions options_;
};

}  // namespace lander::sim
