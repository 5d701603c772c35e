#include "tests/support/mc_files.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "app/montecarlo/episode_record.h"
#include "app/montecarlo/results_log.h"

namespace lander::test_support {

namespace fs = std::filesystem;

fs::path FreshDir(const std::string& suite, const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / suite / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::vector<nlohmann::json> Records(const fs::path& out, Tail tail) {
  const montecarlo::LoadedResults loaded = montecarlo::LoadResults(out / "results.jsonl");
  EXPECT_EQ(loaded.error, "");
  if (tail == Tail::kWhole) {
    EXPECT_FALSE(loaded.truncated_tail);
  }
  return loaded.records;
}

std::vector<nlohmann::json> WithoutTimings(std::vector<nlohmann::json> records) {
  for (nlohmann::json& r : records) r = montecarlo::WithoutTiming(r);
  return records;
}

nlohmann::json SummaryWithoutTiming(const fs::path& out) {
  std::ifstream in(out / "summary.json");
  EXPECT_TRUE(in) << out;
  nlohmann::json summary = nlohmann::json::parse(in, nullptr, false);
  summary.erase("timing");
  return summary;
}

}  // namespace lander::test_support
