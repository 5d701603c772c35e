#include "app/montecarlo/baseline.h"

#include <filesystem>
#include <map>

#include "app/montecarlo/batch.h"
#include "app/montecarlo/episode_record.h"
#include "app/montecarlo/results_log.h"
#include "app/montecarlo/statistics.h"

namespace lander::montecarlo {
namespace {

namespace fs = std::filesystem;

std::string SeedRange(const Manifest& m) {
  return std::to_string(m.seed0) + ".." + std::to_string(m.seed0 + m.runs - 1) + " (seed0 " +
         std::to_string(m.seed0) + ", runs " + std::to_string(m.runs) + ")";
}

std::string Names(const Manifest& m) {
  std::string names;
  for (const Variant& v : m.variants) names += (names.empty() ? "" : ", ") + v.name;
  return "[" + names + "]";
}

// what the baseline lacks to be paired with now; "" when it fits
std::string Difference(const Manifest& base, const Manifest& now) {
  const std::string a = fs::path(base.scenario).lexically_normal().string(),
                    b = fs::path(now.scenario).lexically_normal().string();
  if (a != b) return "scenario differs: the baseline ran " + a + ", this batch " + b;
  if (base.seed0 != now.seed0 || base.runs != now.runs)
    return "seeds differ: the baseline has " + SeedRange(base) + ", this batch " + SeedRange(now);
  if (Names(base) != Names(now))
    return "variants differ: the baseline has " + Names(base) + ", this batch " + Names(now);
  const bool whole = base.shard.count == 1;
  const bool same_shard =
      base.shard.index == now.shard.index && base.shard.count == now.shard.count;
  if (!whole && !same_shard)
    return "the baseline is shard " + std::to_string(base.shard.index) + "/" +
           std::to_string(base.shard.count) +
           " of its batch, not this batch's seeds: merge its shards (lander mc merge) and pass "
           "the merged directory";
  return "";
}

// why an episode failed: its failure reason, and the grader's detail or the process error
nlohmann::json FailureOf(const nlohmann::json& record) {
  const std::string detail = StringAt(record, "error", StringAt(record, "detail", ""));
  return {{"seed", record["seed"]},
          {"status", StringAt(record, "status", "ok")},
          {"failure_reason", StringAt(record, "failure_reason", "unknown")},
          {"detail", detail}};
}

}  // namespace

std::optional<Baseline> LoadBaseline(const std::string& dir, const Manifest& now,
                                     std::string* error) {
  const std::string option = "--baseline " + dir + ": ";
  if (!fs::is_directory(dir)) {
    *error = option + "no such directory";
    return std::nullopt;
  }
  std::string why;
  const std::optional<Manifest> manifest = ReadManifest(fs::path(dir) / "batch.json", &why);
  if (!manifest) {
    *error = option + why;
    return std::nullopt;
  }
  if (const std::string difference = Difference(*manifest, now); !difference.empty()) {
    *error = option + difference;
    return std::nullopt;
  }
  const fs::path results = fs::path(dir) / "results.jsonl";
  if (!fs::is_regular_file(results)) {
    *error = option + results.string() + ": no such file (a batch that never ran an episode?)";
    return std::nullopt;
  }
  const LoadedResults loaded = LoadResults(results);
  if (!loaded.error.empty()) {
    *error = option + loaded.error;
    return std::nullopt;
  }
  return Baseline{dir, *manifest, SortedRecords(*manifest, loaded.records)};
}

nlohmann::json PairWithBaseline(const Baseline& baseline, const Manifest& now,
                                const std::vector<nlohmann::json>& records) {
  nlohmann::json variants = nlohmann::json::array();
  for (size_t v = 0; v < now.variants.size(); ++v) {
    const std::string& name = now.variants[v].name;
    // the variant's records by seed, in either batch (sorted, so newly_failing is in seed order)
    std::map<uint64_t, const nlohmann::json*> before, after;
    for (const nlohmann::json& r : baseline.records) {
      const std::optional<EpisodeKey> key = RecordKey(baseline.manifest, r);
      if (key && baseline.manifest.variants[key->variant].name == name) before[key->seed] = &r;
    }
    for (const nlohmann::json& r : records) {
      const std::optional<EpisodeKey> key = RecordKey(now, r);
      if (key && key->variant == static_cast<int>(v)) after[key->seed] = &r;
    }
    int both = 0, baseline_only = 0, now_only = 0, neither = 0, unpaired = 0;
    nlohmann::json newly_failing = nlohmann::json::array();
    for (const auto& [seed, record] : after) {
      const auto it = before.find(seed);
      if (it == before.end()) {
        ++unpaired;
        continue;
      }
      const bool was = Succeeded(*it->second), is = Succeeded(*record);
      both += was && is;
      baseline_only += was && !is;
      now_only += !was && is;
      neither += !was && !is;
      if (was && !is) newly_failing.push_back(FailureOf(*record));
    }
    const double p = McNemarExactP(baseline_only, now_only);
    variants.push_back({{"name", name},
                        {"pairs", both + baseline_only + now_only + neither},
                        {"both_success", both},
                        {"baseline_only", baseline_only},
                        {"now_only", now_only},
                        {"both_fail", neither},
                        {"unpaired", unpaired},
                        {"mcnemar_exact_p", p},
                        // only a loss is a regression: a significant gain passes the gate
                        {"regression_p", baseline_only > now_only ? p : 1.0},
                        {"newly_failing", newly_failing}});
  }
  return {{"dir", baseline.dir}, {"sets", baseline.manifest.sets}, {"variants", variants}};
}

}  // namespace lander::montecarlo
