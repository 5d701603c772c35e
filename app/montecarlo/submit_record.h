// the directory of a batch submitted to Slurm, and its submit.json: which batch it is and which
// jobs were submitted for it
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/montecarlo/batch_plan.h"

namespace lander::montecarlo {

// the files below a submitted batch's directory
struct SubmitLayout {
  std::filesystem::path dir;  // absolute

  std::filesystem::path Record() const { return dir / "submit.json"; }
  std::filesystem::path ArrayScript() const { return dir / "array.sh"; }
  std::filesystem::path MergeScript() const { return dir / "merge.sh"; }
  std::filesystem::path Logs() const { return dir / "logs"; }
  std::filesystem::path Shard(int k) const { return dir / ("shard" + std::to_string(k)); }
  std::filesystem::path Merged() const { return dir / "merged"; }
};

// one `lander mc submit`: the jobs it made
struct Submission {
  std::string array_job;  // "" when every shard was complete (a merge alone)
  std::string merge_job;
  std::vector<int> shards;  // the array's task ids = shard numbers
};

// DIR/submit.json, written once the jobs are in the queue (never for a failed submission)
struct SubmitRecord {
  Manifest batch;                       // the whole batch (shard 1/1)
  int shards = 1;                       // M
  std::vector<Submission> submissions;  // oldest first

  nlohmann::json ToJson() const;
  static std::optional<SubmitRecord> FromJson(const nlohmann::json& j, std::string* error);
};

// DIR/submit.json; nullopt with *error when missing or unreadable
std::optional<SubmitRecord> ReadSubmitRecord(const SubmitLayout& layout, std::string* error);

// "1-4" for 1,2,3,4; "2,3,5" otherwise (Slurm's --array list)
std::string ArrayList(const std::vector<int>& tasks);

}  // namespace lander::montecarlo
