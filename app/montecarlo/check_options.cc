#include "app/montecarlo/check_options.h"

#include <filesystem>

#include "app/montecarlo/gate.h"

namespace lander::montecarlo {

std::string CheckOptions::Validate() const {
  for (const std::string& text : gates) {
    std::string error;
    const std::optional<Gate> gate = ParseGate(text, failure_reasons, &error);
    if (!gate) return error;
    if (gate->needs_baseline && baseline.empty())
      return "--gate '" + gate->expression +
             "': compares with a baseline: pass --baseline DIR (or use lander mc compare)";
  }
  if (!junit.empty() && std::filesystem::is_directory(junit))
    return "--junit " + junit + ": is a directory; name the XML file to write";
  if (failure_reasons.empty()) return "failure_reasons: must not be empty";
  return "";
}

}  // namespace lander::montecarlo
