#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace lander::montecarlo {

// the contents of a results.jsonl: one JSON object per line, one line per finished episode
struct LoadedResults {
  std::vector<nlohmann::json> records;
  bool truncated_tail = false;  // the last line was cut off mid-write (a killed batch); dropped
  std::string error;            // "" or "FILE:LINE: ..." for a broken line elsewhere
};
LoadedResults LoadResults(const std::filesystem::path& path);  // a missing file: no records

// appends records one line at a time, each flushed and fsynced before Append returns, so a batch
// killed at any moment loses no finished episode
class ResultsAppender {
 public:
  explicit ResultsAppender(const std::filesystem::path& path);  // throws std::runtime_error
  ~ResultsAppender();
  ResultsAppender(const ResultsAppender&) = delete;
  ResultsAppender& operator=(const ResultsAppender&) = delete;

  void Append(const nlohmann::json& record);  // throws std::runtime_error on a failed write

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

// writes text to path through a sibling temporary file, fsynced and renamed into place, so a
// reader sees the old file or the new one, never half of it. throws std::runtime_error
void WriteFileAtomically(const std::filesystem::path& path, const std::string& text);

// the records as results.jsonl text, one compact line each
std::string ResultsText(const std::vector<nlohmann::json>& records);

}  // namespace lander::montecarlo
