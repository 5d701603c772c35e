#include "tests/support/mc_files.h"

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <cstdio>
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

int JunitFile::Count(const std::string& outcome) const {
  int n = 0;
  for (const JunitCase& c : cases) n += c.outcome == outcome;
  return n;
}

JunitFile ReadJunit(const fs::path& path) {
  JunitFile file;
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) {
    file.error = path.string() + ": " + (doc.ErrorStr() ? doc.ErrorStr() : "unreadable");
    return file;
  }
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (root == nullptr ||
      (std::string(root->Name()) != "testsuites" && std::string(root->Name()) != "testsuite")) {
    file.error = path.string() + ": the root is not <testsuites> or <testsuite>";
    return file;
  }
  file.tests = root->IntAttribute("tests", -1);
  file.failures = root->IntAttribute("failures", -1);
  file.errors = root->IntAttribute("errors", -1);
  file.skipped = root->IntAttribute("skipped", -1);
  std::vector<const tinyxml2::XMLElement*> suites;
  if (std::string(root->Name()) == "testsuite") {
    suites.push_back(root);
  } else {
    for (auto* s = root->FirstChildElement("testsuite"); s; s = s->NextSiblingElement("testsuite"))
      suites.push_back(s);
  }
  for (const tinyxml2::XMLElement* suite : suites) {
    for (auto* t = suite->FirstChildElement("testcase"); t; t = t->NextSiblingElement("testcase")) {
      JunitCase c;
      c.suite = suite->Attribute("name") ? suite->Attribute("name") : "";
      c.name = t->Attribute("name") ? t->Attribute("name") : "";
      c.classname = t->Attribute("classname") ? t->Attribute("classname") : "";
      c.time_s = t->DoubleAttribute("time", -1.0);
      for (const char* outcome : {"failure", "error", "skipped"}) {
        if (const tinyxml2::XMLElement* e = t->FirstChildElement(outcome)) {
          c.outcome = outcome;
          c.type = e->Attribute("type") ? e->Attribute("type") : "";
          c.message = e->Attribute("message") ? e->Attribute("message") : "";
        }
      }
      file.cases.push_back(c);
    }
  }
  return file;
}

void ExpectJunitMatchesSummary(const JunitFile& junit, const nlohmann::json& summary) {
  ASSERT_EQ(junit.error, "");
  int episodes = 0, failed = 0, errors = 0, gates = 0, failed_gates = 0;
  for (const nlohmann::json& v : summary["variants"]) {
    const int n = v["success"]["episodes"].get<int>(), ok = v["success"]["successes"].get<int>();
    episodes += n;
    errors += v["errors"].get<int>();
    failed += n - ok - v["errors"].get<int>();  // errors count as not successful, apart
  }
  if (summary.contains("gates")) {
    for (const nlohmann::json& r : summary["gates"]["results"]) {
      ++gates;
      failed_gates += !r["pass"].get<bool>();
    }
  }
  EXPECT_EQ(junit.tests, episodes + gates);
  EXPECT_EQ(junit.failures, failed + failed_gates);
  EXPECT_EQ(junit.errors, errors);
  EXPECT_EQ(junit.skipped, 0);
  // the root's counts are the cases' own
  EXPECT_EQ(static_cast<int>(junit.cases.size()), junit.tests);
  EXPECT_EQ(junit.Count("failure"), junit.failures);
  EXPECT_EQ(junit.Count("error"), junit.errors);
  int gate_cases = 0;
  for (const JunitCase& c : junit.cases) {
    gate_cases += c.name.rfind("gate ", 0) == 0;
    EXPECT_GE(c.time_s, 0.0) << c.name;
  }
  EXPECT_EQ(gate_cases, gates);
}

std::string SchemaErrors(const fs::path& xml, const fs::path& xsd) {
  const std::string command =
      "xmllint --noout --schema '" + xsd.string() + "' '" + xml.string() + "' 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return "cannot run xmllint";
  std::string output;
  char buffer[512];
  while (std::fgets(buffer, sizeof(buffer), pipe) != nullptr) output += buffer;
  const int status = ::pclose(pipe);
  return status == 0 ? "" : "xmllint exit " + std::to_string(status) + ": " + output;
}

}  // namespace lander::test_support
