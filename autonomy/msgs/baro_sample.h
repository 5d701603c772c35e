#pragma once

namespace lander::msgs {

// one barometric altimeter reading.
struct BaroSample {
  double t = 0.0;         // s, sim time of the reading
  double altitude = 0.0;  // m, pressure altitude above the launch point (W's z origin)
};

}  // namespace lander::msgs
