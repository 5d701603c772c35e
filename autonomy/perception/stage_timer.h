#pragma once

#include <time.h>

#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

namespace lander::perception {

// how long a stage took: wall clock (the paper's measure) and this thread's CPU time (the same
// on an idle machine; the honest figure on a shared one)
struct Elapsed {
  double ms = 0.0;
  double cpu_ms = 0.0;
};

// one row of the paper's Table I: a stage of the detector, how long it took and how much working
// memory it wrote (the bytes of the buffers it filled, a deterministic figure; peak heap is
// measured by lander_bench).
struct StageTime {
  std::string name;
  double ms = 0.0;
  double cpu_ms = 0.0;
  size_t bytes = 0;
};

// the timing summary of one frame (or one pipeline step), in stage order
struct StageTimes {
  std::vector<StageTime> stages;

  void Add(std::string name, Elapsed time, size_t bytes) {
    stages.push_back({std::move(name), time.ms, time.cpu_ms, bytes});
  }
  void Append(const StageTimes& other) {
    stages.insert(stages.end(), other.stages.begin(), other.stages.end());
  }
  double TotalMs() const;
  double TotalCpuMs() const;
  size_t TotalBytes() const;
  // ms of the stage called name, 0 when absent
  double Ms(const std::string& name) const;
};

// "stage  ms  cpu ms  MB" rows and a total, the layout of the paper's Table I
std::string FormatTimingTable(const StageTimes& times);

// stopwatch for one stage; steady_clock so the wall figures never jump
class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()), cpu_start_(ThreadCpuMs()) {}
  // time since construction or the last Lap(), and restarts
  Elapsed Lap() {
    const auto now = std::chrono::steady_clock::now();
    const double cpu = ThreadCpuMs();
    const Elapsed e{std::chrono::duration<double, std::milli>(now - start_).count(),
                    cpu - cpu_start_};
    start_ = now;
    cpu_start_ = cpu;
    return e;
  }

 private:
  static double ThreadCpuMs() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
  }
  std::chrono::steady_clock::time_point start_;
  double cpu_start_;
};

}  // namespace lander::perception
