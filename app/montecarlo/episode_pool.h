#pragma once

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace lander::montecarlo {

// one episode process to start: `command run scenario --seed S --out dir [--set x]...`
struct EpisodeLaunch {
  int id = 0;  // caller's handle, returned with the outcome
  std::string command;
  std::string scenario;
  uint64_t seed = 0;
  std::vector<std::string> sets;
  std::filesystem::path dir;     // emptied first; the episode writes result.json here, and log.txt
  double timeout_s = 1800.0;     // s wall clock before the process group is killed
  double memory_limit_mb = 0.0;  // RLIMIT_AS of the episode, 0 = none
};

enum class EpisodeStatus {
  kCompleted,  // exit 0 and a readable result.json
  kBadInput,   // exit 2: the episode rejected its scenario or options
  kError,      // crash, hang, out of memory, internal error, missing result: see message
};
const char* ToString(EpisodeStatus status);

struct EpisodeOutcome {
  int id = 0;
  EpisodeStatus status = EpisodeStatus::kError;
  std::string message;      // why, for kBadInput and kError; "" when completed. a function of
                            // the episode alone (it goes into the record)
  std::string last_output;  // the episode's last line of output, to show beside the message
  nlohmann::json result;    // result.json when completed
  double wall_s = 0.0;      // s from start to exit, measured here
  int signal = 0;           // the signal that ended the process (not a timeout); 0 when none
};

// runs episodes as child processes, each in its own process group (killed as a whole on timeout)
// and tied to this process (they die with it: a killed batch leaves no stray episodes)
class EpisodePool {
 public:
  EpisodePool() = default;
  ~EpisodePool();  // kills whatever still runs
  EpisodePool(const EpisodePool&) = delete;
  EpisodePool& operator=(const EpisodePool&) = delete;

  void Start(const EpisodeLaunch& launch);  // throws std::runtime_error when fork fails
  // waits up to max_wait_s for episodes to end (or time out) and returns those that did
  std::vector<EpisodeOutcome> Wait(double max_wait_s);
  int running() const { return static_cast<int>(running_.size()); }
  void KillAll();

 private:
  struct Running {
    EpisodeLaunch launch;
    pid_t pid = 0;
    std::chrono::steady_clock::time_point start;
    bool timed_out = false;
  };
  EpisodeOutcome Finish(const Running& episode, int wait_status) const;

  std::vector<Running> running_;
};

// the last non-empty line of a text file, at most max_chars long ("" when none)
std::string LastLine(const std::filesystem::path& path, size_t max_chars = 300);

}  // namespace lander::montecarlo
