// libFuzzer target for the scenario loader (clang only, -DLANDER_FUZZ=ON): any bytes either
// load into a scenario or give diagnostics, never a crash, hang or an uncaught exception
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "app/scenario/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const lander::scenario::LoadResult result = lander::scenario::LoadScenarioText(
      text, "fuzz.yaml", {}, size % 2 ? std::optional<uint64_t>(size) : std::nullopt);
  // exactly one of: a scenario, or at least one diagnostic
  if (result.scenario.has_value() == !result.diagnostics.empty()) std::abort();
  for (const lander::scenario::Diagnostic& d : result.diagnostics) {
    if (d.message.empty()) std::abort();
  }
  return 0;
}
