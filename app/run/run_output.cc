#include "app/run/run_output.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "app/run/artifacts.h"
#include "app/run/report/episode_page.h"
#include "worlds/world_document.h"

namespace lander::run {

namespace fs = std::filesystem;

namespace {

// s of cpu time of this process and of its waited-for children (gnuplot draws the plots)
double CpuSecondsWithChildren() {
  double total = 0.0;
  for (const int who : {RUSAGE_SELF, RUSAGE_CHILDREN}) {
    rusage usage{};
    ::getrusage(who, &usage);
    total += usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
             1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  }
  return total;
}

}  // namespace

void RemoveStaleResult(const fs::path& dir) {
  std::error_code ec;
  fs::remove(dir / "result.json", ec);
}

RunOutput WriteRunDirectory(const Episode& episode, const scoring::DetectionScore& detection,
                            const fs::path& dir, const RunOutputOptions& options) {
  const fs::path partial = dir.string() + ".partial";
  fs::remove_all(partial);
  fs::create_directories(partial);
  RunOutput out;
  try {
    WriteArtifacts(episode, partial);
    out.result = ResultJson(episode, detection);
    if (options.report_html) {
      const auto start = std::chrono::steady_clock::now();
      const double cpu = CpuSecondsWithChildren();
      worlds::WriteFile(partial / "report.html",
                        EpisodePageHtml(episode, out.result, options.scenario_yaml));
      out.report_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      out.report_cpu_s = CpuSecondsWithChildren() - cpu;
      out.result["timing"]["report_s"] = out.report_s;
      out.result["timing"]["report_cpu_s"] = out.report_cpu_s;
    }
    worlds::WriteFile(partial / "result.json", out.result.dump(2) + "\n");
    for (const fs::directory_entry& entry : fs::directory_iterator(partial)) {
      out.names.push_back(entry.path().filename().string());
    }
    std::sort(out.names.begin(), out.names.end());
    fs::create_directories(dir);
    for (const std::string& name : out.names) {
      if (name == "result.json") continue;
      fs::remove_all(dir / name);
      fs::rename(partial / name, dir / name);
    }
    // a page from an earlier run with the page on would describe another run
    if (!options.report_html) fs::remove(dir / "report.html");
    fs::rename(partial / "result.json", dir / "result.json");
    fs::remove_all(partial);
  } catch (...) {
    std::error_code ec;
    fs::remove_all(partial, ec);
    throw;
  }
  return out;
}

}  // namespace lander::run
