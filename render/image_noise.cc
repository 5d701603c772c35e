#include "render/image_noise.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/core.hpp>

#include "core/validation.h"

namespace lander::render {

std::string ImageNoiseOptions::Validate() const {
  if (!IsNonNegative(conversion_gain)) {
    return FieldError("conversion_gain", conversion_gain, "must be >= 0");
  }
  if (!IsNonNegative(read_noise)) return FieldError("read_noise", read_noise, "must be >= 0");
  if (!IsPositive(target_mean) || target_mean > 255.0) {
    return FieldError("target_mean", target_mean, "must be in (0, 255] DN");
  }
  if (!IsPositive(min_gain)) return FieldError("min_gain", min_gain, "must be > 0");
  if (!IsPositive(max_gain) || max_gain < min_gain) {
    return FieldError("max_gain", max_gain, "must be >= min_gain");
  }
  return "";
}

double ExposureGain(const ImageNoiseOptions& options, const cv::Mat& image) {
  if (!options.enabled || !options.auto_exposure || image.empty()) return 1.0;
  const cv::Scalar mean = cv::mean(image);
  double level = 0.0;
  for (int c = 0; c < image.channels(); ++c) level += mean[c];
  level /= image.channels();
  if (level <= 0.0) return options.max_gain;
  return std::clamp(options.target_mean / level, options.min_gain, options.max_gain);
}

void AddImageNoise(const ImageNoiseOptions& options, double gain, RandomStream& stream,
                   cv::Mat* image) {
  if (!options.enabled || image->empty()) return;
  CV_Assert(image->depth() == CV_8U);
  // per input level: the amplified signal and its noise. the signal S = g I (DN) came from
  // S / (g k) electrons: shot variance g k S, read variance (g r)^2
  std::array<float, 256> signal{}, sigma{};
  for (int level = 0; level < 256; ++level) {
    const double s = gain * level;
    signal[level] = static_cast<float>(s);
    sigma[level] =
        static_cast<float>(std::sqrt(gain * options.conversion_gain * s +
                                     gain * gain * options.read_noise * options.read_noise));
  }
  // one unit normal per sample, drawn for the whole view at once by opencv's generator seeded
  // from the stream (as the depth noise does: a std::normal_distribution per sample costs ~20x)
  const int cols = image->cols * image->channels();
  cv::Mat unit(image->rows, cols, CV_32F);
  cv::RNG rng(stream.Bits());
  rng.fill(unit, cv::RNG::NORMAL, 0.0, 1.0);
  for (int row = 0; row < image->rows; ++row) {
    uchar* p = image->ptr<uchar>(row);
    const float* n = unit.ptr<float>(row);
    for (int i = 0; i < cols; ++i) {
      p[i] = cv::saturate_cast<uchar>(signal[p[i]] + sigma[p[i]] * n[i]);
    }
  }
}

}  // namespace lander::render
