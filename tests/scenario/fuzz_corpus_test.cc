// the fuzzer's corpus as a regression test (built with any compiler): every file loads into a
// scenario or gives diagnostics, never a crash
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/scenario/scenario.h"

namespace lander::scenario {
namespace {

TEST(ScenarioFuzzCorpus, EveryFileLoadsOrGivesDiagnostics) {
  const std::filesystem::path dir =
      std::filesystem::path(LANDER_SOURCE_DIR) / "tests" / "scenario" / "fuzz_corpus";
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    const std::string text = bytes.str();
    // the fuzz target's own seed choice, so a crash found with a seed reproduces here
    const std::optional<uint64_t> seed =
        text.size() % 2 ? std::optional<uint64_t>(text.size()) : std::nullopt;
    const LoadResult result = LoadScenarioText(text, entry.path().filename().string(), {}, seed);
    EXPECT_NE(result.scenario.has_value(), !result.diagnostics.empty()) << entry.path();
    for (const Diagnostic& d : result.diagnostics) EXPECT_FALSE(d.message.empty());
    ++files;
  }
  EXPECT_GT(files, 20) << "the corpus in " << dir << " is missing";
}

}  // namespace
}  // namespace lander::scenario
