#pragma once

#include <opencv2/core/mat.hpp>
#include <string>

#include "core/random_stream.h"

namespace lander::render {

// axial (along z_C) noise of a depth sensor, growing with the square of depth: the form of
// Nguyen, Izadi and Lovell (2012) for the kinect, sigma_z(z) = base + quadratic (z - offset)^2,
// with their coefficients as defaults
struct DepthNoiseOptions {
  double sigma_base = 0.0012;       // m, standard deviation at z = offset
  double sigma_quadratic = 0.0019;  // 1/m, growth with the squared depth beyond the offset
  double z_offset = 0.4;            // m, depth of the smallest noise

  // m, standard deviation of the noise at planar depth z (m)
  double Sigma(double z) const {
    const double dz = z - z_offset;
    return sigma_base + sigma_quadratic * dz * dz;
  }

  std::string Validate() const;
};

// adds independent gaussian noise of standard deviation Sigma(z) to every valid pixel of a
// CV_32F depth image, in place, from a generator `stream` seeds (one draw of it per call); NaN
// stays NaN
void AddAxialNoise(const DepthNoiseOptions& options, RandomStream& stream, cv::Mat* depth);

}  // namespace lander::render
