#pragma once

#include <Eigen/Core>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace lander {

// the message an Options::Validate() returns for a field that breaks its rule, e.g.
// "mass = -1: must be > 0". Validate() returns "" when every field is valid.
inline std::string FieldError(std::string_view field, double value, std::string_view rule) {
  std::ostringstream out;
  out << field << " = " << value << ": " << rule;
  return out.str();
}

// true for a finite number strictly above zero (NaN fails every comparison, so test it this way)
inline bool IsPositive(double x) { return std::isfinite(x) && x > 0.0; }
inline bool IsNonNegative(double x) { return std::isfinite(x) && x >= 0.0; }
inline bool IsInUnitInterval(double x) { return std::isfinite(x) && x >= 0.0 && x <= 1.0; }

// the first component of v that breaks ok(), named "field[i]"; "" when all pass
template <typename Ok>
std::string CheckEach(std::string_view field, const Eigen::Vector3d& v, Ok ok,
                      std::string_view rule) {
  for (int i = 0; i < 3; ++i) {
    if (!ok(v[i]))
      return FieldError(std::string(field) + "[" + std::to_string(i) + "]", v[i], rule);
  }
  return "";
}

// prefixes a nested options error with the member's name: "rrt." + "range = -1: must be > 0"
inline std::string Nested(std::string_view prefix, const std::string& error) {
  return error.empty() ? error : std::string(prefix) + "." + error;
}

// the options when valid, else throws std::invalid_argument("<what>: <field error>"), e.g.
// "MissionOptions: cruise_speed = -1: must be > 0". for a component's constructor, so that a bad
// configuration stops it before it runs: options_(ValidOrThrow(options, "MissionOptions"))
template <typename Options>
const Options& ValidOrThrow(const Options& options, std::string_view what) {
  if (std::string error = options.Validate(); !error.empty()) {
    throw std::invalid_argument(std::string(what) + ": " + error);
  }
  return options;
}

}  // namespace lander
