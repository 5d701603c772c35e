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

// one <testcase> of a JUnit file
struct JunitCase {
  std::string suite;  // the <testsuite> name
  std::string name;   // "tiny seed 3", "gate errors==0"
  std::string classname;
  double time_s = -1.0;  // its time attribute; -1 when absent or not a number
  std::string outcome;   // "", "failure", "error" or "skipped"
  std::string type;      // of the failure or error
  std::string message;
};

// a JUnit file read back with an XML parser (tinyxml2): the counts of its root and its test cases
struct JunitFile {
  std::string error;  // "" when it parsed and has a <testsuites> or <testsuite> root
  int tests = -1, failures = -1, errors = -1, skipped = -1;  // the root's count attributes
  std::vector<JunitCase> cases;
  int Count(const std::string& outcome) const;  // cases with that outcome
};
JunitFile ReadJunit(const std::filesystem::path& path);

// expects the JUnit file to agree with a batch's summary.json: one test case per episode and per
// gate result, the failures and errors of every variant and gate, on the root and in the cases
void ExpectJunitMatchesSummary(const JunitFile& junit, const nlohmann::json& summary);

// "" when `xmllint --schema xsd` accepts the file, else what xmllint said
std::string SchemaErrors(const std::filesystem::path& xml, const std::filesystem::path& xsd);

}  // namespace lander::test_support
