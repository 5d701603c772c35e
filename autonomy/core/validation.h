#pragma once

#include <cmath>
#include <sstream>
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

}  // namespace lander
