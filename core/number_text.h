#pragma once

#include <charconv>
#include <string>

namespace lander {

// shortest text that reads back as exactly the same number: deterministic and compact
template <typename T>
void AppendNumber(std::string& out, T x) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), x);
  out.append(buffer, result.ptr);
}

template <typename T>
std::string NumberText(T x) {
  std::string s;
  AppendNumber(s, x);
  return s;
}

}  // namespace lander
