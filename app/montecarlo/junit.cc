#include "app/montecarlo/junit.h"

#include <tinyxml2.h>

#include <cmath>
#include <cstdio>

#include "app/montecarlo/episode_record.h"
#include "core/number_text.h"

namespace lander::montecarlo {
namespace {

namespace fs = std::filesystem;

// XML 1.0 has no form for most control characters (an episode's last output may hold some)
std::string XmlSafe(const std::string& text) {
  std::string out;
  for (char ch : text) {
    const unsigned char c = static_cast<unsigned char>(ch);
    out += c < 0x20 && c != '\t' && c != '\n' && c != '\r' ? '?' : ch;
  }
  return out;
}

std::string Seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3f", std::isfinite(s) && s > 0.0 ? s : 0.0);
  return text;
}

// one testcase, before it is written: its outcome and what the CI server shows of it
struct Case {
  std::string name;
  std::string classname;
  double time_s = 0.0;
  std::string outcome;  // "", "failure" or "error"
  std::string type;     // the failure reason, or "gate"
  std::string message;
  std::string body;
};

struct Suite {
  std::string name;
  std::vector<std::pair<std::string, std::string>> properties;
  std::vector<Case> cases;
  int Count(const std::string& outcome) const {
    int n = 0;
    for (const Case& c : cases) n += c.outcome == outcome;
    return n;
  }
  double Time() const {
    double t = 0.0;
    for (const Case& c : cases) t += c.time_s;
    return t;
  }
};

void Attribute(tinyxml2::XMLPrinter& xml, const char* name, const std::string& value) {
  xml.PushAttribute(name, XmlSafe(value).c_str());
}

void Counts(tinyxml2::XMLPrinter& xml, int tests, int failures, int errors, double time_s) {
  xml.PushAttribute("tests", tests);
  xml.PushAttribute("failures", failures);
  xml.PushAttribute("errors", errors);
  xml.PushAttribute("skipped", 0);
  Attribute(xml, "time", Seconds(time_s));
}

Case EpisodeCase(const nlohmann::json& record, const std::string& scenario,
                 const std::string& classname, const fs::path& folder) {
  Case c;
  c.name = scenario + " seed " + std::to_string(record["seed"].get<uint64_t>());
  c.classname = classname;
  c.time_s = NumberAt(record, "timing.episode_wall_s");
  if (Succeeded(record)) return c;
  c.outcome = IsError(record) ? "error" : "failure";
  c.type = StringAt(record, "failure_reason", "unknown");
  // a process error says why in "error"; a scored episode in the grader's "detail"
  const std::string detail = StringAt(record, "error", StringAt(record, "detail", ""));
  c.message = detail.empty() ? c.type : c.type + ": " + detail;
  c.body = detail;
  std::error_code ignored;
  if (fs::is_directory(folder, ignored))
    c.body += (c.body.empty() ? "" : "\n") + std::string("episode folder: ") + folder.string();
  return c;
}

Case GateCase(const nlohmann::json& result, const std::string& classname) {
  Case c;
  c.name = "gate " + result["expression"].get<std::string>();
  c.classname = classname + ".gates";
  const std::string measured = "measured " + result["measured_text"].get<std::string>();
  if (result["pass"].get<bool>()) {
    c.body = measured;
    return c;
  }
  c.outcome = "failure";
  c.type = "gate";
  // what must hold, spelt out (no_regression is regression_p>=0.05)
  c.message = measured + ", needs " + result["metric"].get<std::string>() +
              result["comparison"].get<std::string>() +
              NumberText(result["threshold"].get<double>());
  return c;
}

// a class name without the dots a CI server would read as packages
std::string ClassPart(std::string text) {
  for (char& ch : text) {
    if (ch == '.' || ch == ' ') ch = '_';
  }
  return text;
}

}  // namespace

std::string JunitXml(const Manifest& manifest, const std::vector<nlohmann::json>& records,
                     const nlohmann::json& summary, const fs::path& batch_dir) {
  const std::string scenario = fs::path(manifest.scenario).stem().string();
  const bool several = manifest.variants.size() > 1;
  std::vector<Suite> suites(manifest.variants.size());
  std::vector<std::string> classnames;
  for (size_t v = 0; v < manifest.variants.size(); ++v) {
    const Variant& variant = manifest.variants[v];
    suites[v].name = several ? scenario + " [" + variant.name + "]" : scenario;
    suites[v].properties = {{"scenario", manifest.scenario},
                            {"variant", variant.name},
                            {"seed0", std::to_string(manifest.seed0)},
                            {"runs", std::to_string(manifest.runs)}};
    for (const std::string& set : variant.sets) suites[v].properties.push_back({"set", set});
    classnames.push_back("lander.mc." + ClassPart(scenario) +
                         (several ? "." + ClassPart(variant.name) : ""));
  }
  for (const nlohmann::json& record : records) {
    const std::optional<EpisodeKey> key = RecordKey(manifest, record);
    if (!key) continue;
    suites[key->variant].cases.push_back(EpisodeCase(record, scenario, classnames[key->variant],
                                                     EpisodeDirectory(batch_dir, manifest, *key)));
  }
  if (summary.contains("gates")) {
    for (const nlohmann::json& result : summary["gates"]["results"]) {
      const int v = manifest.VariantIndex(result["variant"].get<std::string>());
      if (v >= 0) suites[v].cases.push_back(GateCase(result, classnames[v]));
    }
  }

  int tests = 0, failures = 0, errors = 0;
  double time_s = 0.0;
  for (const Suite& s : suites) {
    tests += static_cast<int>(s.cases.size());
    failures += s.Count("failure");
    errors += s.Count("error");
    time_s += s.Time();
  }
  tinyxml2::XMLPrinter xml;
  xml.PushDeclaration("xml version=\"1.0\" encoding=\"UTF-8\"");
  xml.OpenElement("testsuites");
  Attribute(xml, "name", "lander mc " + scenario);
  Counts(xml, tests, failures, errors, time_s);
  for (const Suite& s : suites) {
    xml.OpenElement("testsuite");
    Attribute(xml, "name", s.name);
    Counts(xml, static_cast<int>(s.cases.size()), s.Count("failure"), s.Count("error"), s.Time());
    xml.OpenElement("properties");
    for (const auto& [name, value] : s.properties) {
      xml.OpenElement("property");
      Attribute(xml, "name", name);
      Attribute(xml, "value", value);
      xml.CloseElement();
    }
    xml.CloseElement();
    for (const Case& c : s.cases) {
      xml.OpenElement("testcase");
      Attribute(xml, "name", c.name);
      Attribute(xml, "classname", c.classname);
      Attribute(xml, "time", Seconds(c.time_s));
      if (!c.outcome.empty()) {
        xml.OpenElement(c.outcome.c_str());
        Attribute(xml, "message", c.message);
        Attribute(xml, "type", c.type);
        if (!c.body.empty()) xml.PushText(XmlSafe(c.body).c_str());
        xml.CloseElement();
      } else if (!c.body.empty()) {
        xml.OpenElement("system-out");
        xml.PushText(XmlSafe(c.body).c_str());
        xml.CloseElement();
      }
      xml.CloseElement();
    }
    xml.CloseElement();
  }
  xml.CloseElement();
  return xml.CStr();
}

}  // namespace lander::montecarlo
