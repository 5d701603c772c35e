#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app/scenario/scenario.h"

namespace lander::scenario {

// 1-based line and column of the first occurrence of `needle` in text (after `after`, when given)
inline std::pair<int, int> Find(const std::string& text, const std::string& needle,
                                const std::string& after = "") {
  const size_t from = after.empty() ? 0 : text.find(after);
  const size_t at = text.find(needle, from == std::string::npos ? 0 : from);
  if (at == std::string::npos) return {-1, -1};
  int line = 1;
  size_t line_start = 0;
  for (size_t i = 0; i < at; ++i) {
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  return {line, static_cast<int>(at - line_start) + 1};
}

inline std::string All(const LoadResult& result) {
  std::string out;
  for (const Diagnostic& d : result.diagnostics) out += d.ToString() + "\n";
  return out;
}

}  // namespace lander::scenario
