#include "app/cli/vector_option.h"

#include <charconv>
#include <cmath>

namespace lander::cli {

std::optional<Eigen::Vector3d> ParseVector3(const std::string& text) {
  Eigen::Vector3d v;
  const char* p = text.data();
  const char* end = text.data() + text.size();
  for (int i = 0; i < 3; ++i) {
    if (i > 0) {
      if (p == end || *p != ',') return std::nullopt;
      ++p;
    }
    // from_chars takes no leading '+' or spaces and rejects trailing junk below
    const auto [next, error] = std::from_chars(p, end, v[i]);
    if (error != std::errc() || !std::isfinite(v[i])) return std::nullopt;
    p = next;
  }
  if (p != end) return std::nullopt;
  return v;
}

}  // namespace lander::cli
