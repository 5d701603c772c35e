#pragma once

namespace lander::msgs {

// the command-and-control radio link to the remote (operator) station.
struct LinkStatus {
  double t = 0.0;         // s, sim time of the report
  bool connected = true;  // false while the link is lost
};

}  // namespace lander::msgs
