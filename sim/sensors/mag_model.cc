#include "sim/sensors/mag_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/validation.h"

namespace lander::sim {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

}  // namespace

std::string MagOptions::Validate() const {
  if (!IsPositive(rate)) return FieldError("rate", rate, "must be > 0");
  if (!IsPositive(field_strength)) {
    return FieldError("field_strength", field_strength, "must be > 0");
  }
  // a vertical field has no horizontal part to point north with
  if (!std::isfinite(inclination_deg) || std::abs(inclination_deg) >= 85.0) {
    return FieldError("inclination_deg", inclination_deg, "must be in (-85, 85) deg");
  }
  if (!IsNonNegative(noise_sigma)) return FieldError("noise_sigma", noise_sigma, "must be >= 0");
  if (!std::isfinite(heading_error_deg) || std::abs(heading_error_deg) > 180.0) {
    return FieldError("heading_error_deg", heading_error_deg, "must be in [-180, 180] deg");
  }
  return ValidateWindows("dropouts", dropouts);
}

Eigen::Vector3d MagOptions::FieldW() const {
  const double dip = inclination_deg * kDegToRad;
  return field_strength * Eigen::Vector3d(0.0, std::cos(dip), -std::sin(dip));
}

MagModel::MagModel(const MagOptions& options, uint64_t seed)
    : options_(ValidOrThrow(options, "MagOptions")), random_(seed, "mag") {
  // a heading read off the field turned by -e about z_W comes out e counter-clockwise of the truth
  measured_field_W_ =
      Eigen::AngleAxisd(-options_.heading_error_deg * kDegToRad, Eigen::Vector3d::UnitZ()) *
      options_.FieldW();
}

msgs::MagSample MagModel::Measure(double t, const Eigen::Quaterniond& q_W_B) {
  // the noise is drawn inside a dropout too, so a dropout leaves every other reading unchanged
  Eigen::Vector3d noise;
  for (int i = 0; i < 3; ++i) noise[i] = options_.noise_sigma * random_.Gaussian();
  msgs::MagSample sample;
  sample.t = t;
  sample.sigma = options_.noise_sigma;
  sample.valid = std::none_of(options_.dropouts.begin(), options_.dropouts.end(),
                              [t](const TimeWindow& w) { return w.Contains(t); });
  if (sample.valid) sample.field_B = q_W_B.normalized().inverse() * measured_field_W_ + noise;
  return sample;
}

}  // namespace lander::sim
