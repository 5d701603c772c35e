#include "autonomy/perception/stage_timer.h"

#include <cstdio>

namespace lander::perception {

double StageTimes::TotalMs() const {
  double total = 0.0;
  for (const StageTime& s : stages) total += s.ms;
  return total;
}

double StageTimes::TotalCpuMs() const {
  double total = 0.0;
  for (const StageTime& s : stages) total += s.cpu_ms;
  return total;
}

size_t StageTimes::TotalBytes() const {
  size_t total = 0;
  for (const StageTime& s : stages) total += s.bytes;
  return total;
}

double StageTimes::Ms(const std::string& name) const {
  for (const StageTime& s : stages)
    if (s.name == name) return s.ms;
  return 0.0;
}

std::string FormatTimingTable(const StageTimes& times) {
  std::string out;
  char line[128];
  std::snprintf(line, sizeof line, "%-18s %10s %10s %10s\n", "stage", "ms", "cpu ms", "MB");
  out += line;
  for (const StageTime& s : times.stages) {
    std::snprintf(line, sizeof line, "%-18s %10.3f %10.3f %10.2f\n", s.name.c_str(), s.ms, s.cpu_ms,
                  static_cast<double>(s.bytes) / (1024.0 * 1024.0));
    out += line;
  }
  std::snprintf(line, sizeof line, "%-18s %10.3f %10.3f %10.2f\n", "total", times.TotalMs(),
                times.TotalCpuMs(), static_cast<double>(times.TotalBytes()) / (1024.0 * 1024.0));
  out += line;
  return out;
}

}  // namespace lander::perception
