#include "app/montecarlo/batch_options.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>

#include "core/validation.h"

namespace lander::montecarlo {
namespace {

std::vector<std::string> Split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  size_t begin = 0;
  while (true) {
    const size_t end = text.find(separator, begin);
    parts.push_back(text.substr(begin, end - begin));
    if (end == std::string::npos) return parts;
    begin = end + 1;
  }
}

bool ParseInt(const std::string& text, int* value) {
  if (text.empty() || text.size() > 9) return false;
  if (!std::all_of(text.begin(), text.end(), [](char ch) { return ch >= '0' && ch <= '9'; }))
    return false;
  *value = std::atoi(text.c_str());
  return true;
}

}  // namespace

bool ParseNumber(const std::string& text, double* value) {
  if (text.empty()) return false;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(v)) return false;
  *value = v;
  return true;
}

std::optional<Shard> ParseShard(const std::string& text, std::string* error) {
  const std::vector<std::string> parts = Split(text, '/');
  Shard shard;
  if (parts.size() != 2 || !ParseInt(parts[0], &shard.index) || !ParseInt(parts[1], &shard.count)) {
    *error = "--shard " + text + ": expected K/M, e.g. 2/4";
    return std::nullopt;
  }
  if (shard.count < 1 || shard.index < 1 || shard.index > shard.count) {
    *error = "--shard " + text + ": K must be in 1..M and M >= 1";
    return std::nullopt;
  }
  return shard;
}

std::optional<VariantAxis> ParseVariantAxis(const std::string& text, bool numeric,
                                            std::string* error) {
  const std::string option = numeric ? "--sweep " : "--compare ";
  const size_t equals = text.find('=');
  if (equals == std::string::npos || equals == 0) {
    *error = option + text + ": expected path=v1,v2,...";
    return std::nullopt;
  }
  VariantAxis axis;
  axis.path = text.substr(0, equals);
  axis.values = Split(text.substr(equals + 1), ',');
  std::set<std::string> seen;
  for (const std::string& value : axis.values) {
    double number = 0.0;
    if (value.empty()) {
      *error = option + text + ": empty value";
      return std::nullopt;
    }
    if (numeric && !ParseNumber(value, &number)) {
      *error = option + text + ": '" + value + "' is not a number";
      return std::nullopt;
    }
    if (!seen.insert(value).second) {
      *error = option + text + ": '" + value + "' appears twice";
      return std::nullopt;
    }
  }
  if (axis.values.size() < 2) {
    *error = option + text + ": needs at least two values";
    return std::nullopt;
  }
  return axis;
}

const char* KeepName(KeepEpisodes keep) {
  switch (keep) {
    case KeepEpisodes::kAll:
      return "all";
    case KeepEpisodes::kFailed:
      return "failed";
    case KeepEpisodes::kNone:
      return "none";
  }
  return "failed";
}

std::optional<KeepEpisodes> ParseKeep(const std::string& text) {
  for (KeepEpisodes keep : {KeepEpisodes::kAll, KeepEpisodes::kFailed, KeepEpisodes::kNone}) {
    if (text == KeepName(keep)) return keep;
  }
  return std::nullopt;
}

std::string BatchOptions::Validate() const {
  if (runs < 1) return FieldError("runs", runs, "must be >= 1");
  if (jobs < 1) return FieldError("jobs", jobs, "must be >= 1");
  if (shard.count < 1) return FieldError("shard.count", shard.count, "must be >= 1");
  if (shard.index < 1 || shard.index > shard.count)
    return FieldError("shard.index", shard.index, "must be in 1..shard.count");
  if (!IsPositive(timeout_s)) return FieldError("timeout_s", timeout_s, "must be > 0");
  if (!IsNonNegative(memory_limit_mb))
    return FieldError("memory_limit_mb", memory_limit_mb, "must be >= 0 (0 = no limit)");
  if (compare && sweep) return "compare and sweep: give at most one of them";
  for (const std::string& set : sets) {
    if (set.find('=') == std::string::npos || set.front() == '=')
      return "sets: '" + set + "' must be path=value";
  }
  if (episode_command.empty()) return "episode_command: must not be empty";
  return checks.Validate();
}

}  // namespace lander::montecarlo
