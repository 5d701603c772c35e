// `lander mc status`: how far the shards of a batch have got, read from their directories alone
// (never from the scheduler), so it also answers after the jobs have left the queue
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/montecarlo/batch_plan.h"
#include "app/montecarlo/submit_record.h"

namespace lander::montecarlo {

enum class ShardState {
  kWaiting,     // no directory yet: the task has not started
  kStarted,     // a directory without recorded episodes
  kPartial,     // some of its episodes recorded
  kComplete,    // every episode of the shard recorded
  kUnreadable,  // a broken batch.json or results.jsonl, or another batch's directory
};
const char* ToString(ShardState state);

struct ShardProgress {
  Shard shard;                // K/M
  std::filesystem::path dir;  // empty when unknown (a waiting shard outside a submit directory)
  ShardState state = ShardState::kWaiting;
  int planned = 0;   // episodes of the shard (seeds x variants)
  int recorded = 0;  // of them, with a line in results.jsonl
  int successes = 0;
  int errors = 0;
  std::string problem;  // why kUnreadable
};

struct BatchProgress {
  std::filesystem::path dir;
  Manifest batch;                      // the whole batch (shard 1/1)
  std::vector<ShardProgress> shards;   // K = 1..M
  std::filesystem::path merged_dir;    // empty when unknown
  int merged = -1;                     // episodes in merged_dir/results.jsonl; -1 when none
  std::optional<SubmitRecord> record;  // submit.json of a `lander mc submit` directory

  int Planned() const;
  int Recorded() const;
  bool ShardsComplete() const;  // every shard kComplete
};

// a `lander mc submit` directory (submit.json), a folder of shard directories (each with its
// batch.json: the GNU parallel recipe), or one batch directory. nullopt with *error for anything
// else, or shards of different batches side by side
std::optional<BatchProgress> ReadProgress(const std::filesystem::path& dir, std::string* error);

// the table `lander mc status` prints
std::string ProgressText(const BatchProgress& progress);

// the shards of a submitted batch that are not complete (1-based, ascending)
std::vector<int> UnfinishedShards(const BatchProgress& progress);

}  // namespace lander::montecarlo
