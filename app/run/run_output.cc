#include "app/run/run_output.h"

#include <algorithm>
#include <stdexcept>

#include "app/run/artifacts.h"
#include "worlds/world_document.h"

namespace lander::run {

namespace fs = std::filesystem;

void RemoveStaleResult(const fs::path& dir) {
  std::error_code ec;
  fs::remove(dir / "result.json", ec);
}

std::vector<std::string> WriteRunDirectory(const Episode& episode,
                                           const scoring::DetectionScore& detection,
                                           const fs::path& dir) {
  const fs::path partial = dir.string() + ".partial";
  fs::remove_all(partial);
  fs::create_directories(partial);
  std::vector<std::string> names;
  try {
    WriteArtifacts(episode, partial);
    worlds::WriteFile(partial / "result.json", ResultJson(episode, detection).dump(2) + "\n");
    for (const fs::directory_entry& entry : fs::directory_iterator(partial)) {
      names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    fs::create_directories(dir);
    for (const std::string& name : names) {
      if (name == "result.json") continue;
      fs::remove_all(dir / name);
      fs::rename(partial / name, dir / name);
    }
    fs::rename(partial / "result.json", dir / "result.json");
    fs::remove_all(partial);
  } catch (...) {
    std::error_code ec;
    fs::remove_all(partial, ec);
    throw;
  }
  return names;
}

}  // namespace lander::run
