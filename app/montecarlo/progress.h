#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace lander::montecarlo {

// progress of a batch: on a terminal one bar redrawn in place (done/total, ETA, running success
// rate); elsewhere (CI, pipes) one plain line per finished episode
class Progress {
 public:
  // total: episodes of the batch (this shard); done/successes/errors: already recorded ones
  Progress(int total, int done, int successes, int errors, bool bar, std::FILE* out);

  // one more episode finished; what names it, e.g. "seed 12 default: slope"
  void Finished(bool success, bool error, const std::string& what);
  void Close();  // ends the bar's line

 private:
  std::string Eta() const;

  int total_, done_, successes_, errors_;
  int session_done_ = 0;
  bool bar_;
  std::FILE* out_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// "42s", "3m05s", "2h10m"
std::string FormatDuration(double seconds);

}  // namespace lander::montecarlo
