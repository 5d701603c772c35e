#pragma once

#include <opencv2/core/mat.hpp>
#include <string>

#include "core/random_stream.h"

namespace lander::render {

// the photometric noise of an 8-bit image sensor, in DN (digital numbers, 0..255): shot noise,
// whose variance grows with the signal (Poisson photo-electrons times the conversion gain), and
// read noise, both amplified by the analogue gain (EMVA 1288's linear camera model). a rendered
// view is the noise-free image at unit gain. defaults: the order of a ZED (OV4689 sensor, 2 um
// pixels, ~10 ke- full well over 255 DN: 0.025 DN/e-; about 2 DN of noise at mid-grey)
struct ImageNoiseOptions {
  bool enabled = true;
  double conversion_gain = 0.025;  // DN per photo-electron at unit gain
  double read_noise = 0.5;         // DN, 1-sigma at unit gain (readout, dark current, ADC)
  // auto-exposure: one analogue gain per stereo frame (both sensors share it, as the ZED's do)
  // that brings the left view's mean to target_mean, within [min_gain, max_gain]; the noise
  // grows with it. off: unit gain
  bool auto_exposure = false;
  double target_mean = 110.0;  // DN
  double min_gain = 0.5;
  double max_gain = 8.0;

  std::string Validate() const;
};

// the auto-exposure gain for a view (CV_8UC3 or CV_8UC1); 1 when auto_exposure is off
double ExposureGain(const ImageNoiseOptions& options, const cv::Mat& image);

// applies the gain and adds the sensor noise to an 8-bit view in place (each channel of each
// pixel its own draw, from a generator the stream seeds: one draw of the stream per call);
// rounds and saturates to 0..255. nothing when disabled
void AddImageNoise(const ImageNoiseOptions& options, double gain, RandomStream& stream,
                   cv::Mat* image);

}  // namespace lander::render
