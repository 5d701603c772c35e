#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/montecarlo/check_options.h"

namespace lander::montecarlo {

// which episodes' artifact folders stay on disk after their result is recorded
enum class KeepEpisodes { kAll, kFailed, kNone };

// the K-th of M disjoint seed subsets: seed0 + i belongs to shard (i mod M) + 1
struct Shard {
  int index = 1;  // K, 1..count
  int count = 1;  // M, >= 1
};

// one option path and the values it takes (--compare detector=paper,px4, --sweep wind.speed=0,2)
struct VariantAxis {
  std::string path;
  std::vector<std::string> values;
};

// one batch of `lander mc`
struct BatchOptions {
  std::string scenario;  // scenario file, passed to every episode (required)
  int runs = 10;         // episodes per variant: seeds seed0 .. seed0 + runs - 1
  int jobs = 1;          // episodes running at once, each in its own process
  uint64_t seed0 = 0;    // first seed
  std::string out;       // output directory (results.jsonl, summary, plots, report; required)
  bool resume = false;   // continue the batch in out: run only the seeds not yet recorded
  Shard shard;           // this process runs only its shard's seeds
  std::vector<std::string> sets;       // path=value overrides passed to every episode
  std::optional<VariantAxis> compare;  // paired variants on the same seeds
  std::optional<VariantAxis> sweep;    // numeric variants: success rate against the value
  double timeout_s = 1800.0;           // s of wall clock an episode may take before it is killed
  double memory_limit_mb = 0.0;        // MB of address space per episode (RLIMIT_AS); 0 = no limit
  KeepEpisodes keep = KeepEpisodes::kFailed;       // which episode folders to keep
  std::string episode_command = "/proc/self/exe";  // program run as `CMD run SCENARIO ...`
  bool progress_bar = false;  // a one-line bar redrawn in place (a terminal) instead of lines
  CheckOptions checks;        // gates, baseline and JUnit file, applied once the batch completes

  std::string Validate() const;  // "" or "field = value: must be ..."
};

// "K/M" -> Shard; nullopt with *error set when malformed or out of range
std::optional<Shard> ParseShard(const std::string& text, std::string* error);

// "path=v1,v2,..." -> VariantAxis; needs a path and at least two distinct, non-empty values;
// numeric requires every value to be a number
std::optional<VariantAxis> ParseVariantAxis(const std::string& text, bool numeric,
                                            std::string* error);

// "4", "-2.5e3" are numbers; "", "4x", "nan" are not
bool ParseNumber(const std::string& text, double* value);

const char* KeepName(KeepEpisodes keep);  // "all", "failed", "none"
std::optional<KeepEpisodes> ParseKeep(const std::string& text);

}  // namespace lander::montecarlo
