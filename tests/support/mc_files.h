// the files a Monte Carlo batch writes, read back by the tests of `lander mc`
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace lander::test_support {

// an empty folder TempDir()/suite/name, made anew
std::filesystem::path FreshDir(const std::string& suite, const std::string& name);

// the whole file as text ("" when it cannot be read)
std::string ReadText(const std::filesystem::path& path);

// whether a batch's results.jsonl may end in a line cut off mid-write (a killed batch)
enum class Tail { kWhole, kMayBeCut };

// the records of out/results.jsonl; a broken line (and a cut tail where kWhole) fails the test
std::vector<nlohmann::json> Records(const std::filesystem::path& out, Tail tail = Tail::kWhole);

// the records without their wall-clock fields, which differ from run to run
std::vector<nlohmann::json> WithoutTimings(std::vector<nlohmann::json> records);

// out/summary.json without its wall-clock timing
nlohmann::json SummaryWithoutTiming(const std::filesystem::path& out);

}  // namespace lander::test_support
