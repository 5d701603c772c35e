#pragma once

#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "core/validation.h"

namespace lander {

// an interval of sim time, half-open so back-to-back windows never overlap at the seam.
struct TimeWindow {
  double start = 0.0;  // s, sim time the window opens (inside)
  double end = 0.0;    // s, sim time the window closes (outside)

  bool Contains(double t) const { return start <= t && t < end; }

  // "" when valid; field names are bare ("end"), ValidateWindows() prefixes the list and index
  std::string Validate() const {
    if (!std::isfinite(start)) return FieldError("start", start, "must be finite");
    if (!std::isfinite(end)) return FieldError("end", end, "must be finite");
    if (!(end > start)) {
      std::ostringstream rule;
      rule << "must be > start (" << start << ")";
      return FieldError("end", end, rule.str());
    }
    return "";
  }
};

// the first invalid window as e.g. "gps.dropouts[1].end = 3: must be > start (5)", else ""
inline std::string ValidateWindows(std::string_view field, const std::vector<TimeWindow>& windows) {
  for (std::size_t i = 0; i < windows.size(); ++i) {
    std::string error = windows[i].Validate();
    if (!error.empty()) {
      std::ostringstream out;
      out << field << '[' << i << "]." << error;
      return out.str();
    }
  }
  return "";
}

}  // namespace lander
