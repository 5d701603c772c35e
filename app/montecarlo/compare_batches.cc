#include "app/montecarlo/compare_batches.h"

#include <cstdio>
#include <filesystem>

#include "app/montecarlo/batch.h"
#include "app/montecarlo/checks.h"
#include "app/montecarlo/results_log.h"
#include "app/montecarlo/summary.h"

namespace lander::montecarlo {
namespace {

namespace fs = std::filesystem;

constexpr const char* kPrefix = "lander mc compare";

int BadInput(const std::string& message) {
  std::fprintf(stderr, "%s: %s\n", kPrefix, message.c_str());
  return 2;
}

}  // namespace

int CompareBatches(const std::string& dir_a, const std::string& dir_b, CheckOptions checks) {
  checks.baseline = dir_a;
  std::string error;
  if (!fs::is_directory(dir_b)) return BadInput(dir_b + ": no such directory");
  const std::optional<Manifest> manifest = ReadManifest(fs::path(dir_b) / "batch.json", &error);
  if (!manifest) return BadInput(error);
  const fs::path results = fs::path(dir_b) / "results.jsonl";
  if (!fs::is_regular_file(results)) return BadInput(results.string() + ": no such file");
  const LoadedResults loaded = LoadResults(results);
  if (!loaded.error.empty()) return BadInput(loaded.error);
  const std::optional<Checks> prepared = Checks::Prepare(checks, *manifest, "", &error);
  if (!prepared) return BadInput(error);

  const std::vector<nlohmann::json> records = SortedRecords(*manifest, loaded.records);
  // the same numbers as B's summary.json (timing aside): one function makes both
  nlohmann::json summary = Summarize(*manifest, records, std::nullopt);
  prepared->AddTo(*manifest, records, &summary);
  for (const nlohmann::json& v : summary["variants"])
    std::printf("%s: %s: %s: %s\n", kPrefix, dir_b.c_str(), v["name"].get<std::string>().c_str(),
                Headline(v).c_str());
  return prepared->Finish(*manifest, records, summary, dir_b, kPrefix);
}

}  // namespace lander::montecarlo
