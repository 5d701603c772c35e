#pragma once

#include <string>

namespace lander::sim {

// the downward stereo rig: where it sits on the vehicle and what its cameras are.
// both cameras are identical, rectified and parallel (like a ZED): their optical frames C differ
// only by +baseline along x_C.
struct StereoCameraOptions {
  double baseline = 0.12;  // m, between the optical centres (ZED)
  double drop = 0.08;      // m, optical centres below the body origin
  int width = 640;         // px
  int height = 480;        // px
  double fovy_deg = 60.0;  // deg, vertical field of view (square pixels)
  double rate = 20.0;      // Hz, frames per second
  // m, clip planes of the depth buffer; the valid depth range d_min..d_max is the renderer's
  double znear = 0.04;
  double zfar = 60.0;

  std::string Validate() const;
};

}  // namespace lander::sim
