#pragma once

namespace lander::scoring {

enum class ScoringStatus {
  kOk,
  kInvalidInput,  // see the result's message
};

inline const char* ToString(ScoringStatus status) {
  return status == ScoringStatus::kOk ? "ok" : "invalid_input";
}

}  // namespace lander::scoring
