#include "app/scenario/schema_docs.h"

#include "app/scenario/schema.h"

namespace lander::scenario {
namespace {

std::string Cell(std::string text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out.empty() ? "" : out;
}

// the section a leaf is listed under: its top-level key, or mission.trigger etc.
std::string SectionOf(const Schema& schema, const std::string& path) {
  const size_t dot = path.rfind('.');
  if (dot == std::string::npos) return "";
  std::string section = path.substr(0, dot);
  // deep subsections (detector.paper, sensors.gps) are listed with their top section, except
  // where the schema documents the subsection itself
  while (section.find('.') != std::string::npos && schema.SectionDoc(section).empty()) {
    section = section.substr(0, section.rfind('.'));
  }
  return section;
}

}  // namespace

std::vector<std::string> SchemaKeys() {
  std::vector<std::string> keys;
  for (const Leaf& leaf : Schema::Get().leaves()) keys.push_back(leaf.path);
  return keys;
}

std::string SchemaMarkdown() {
  const Schema& schema = Schema::Get();
  const Draft defaults;
  std::string out;
  std::string current = "-";
  for (const Leaf& leaf : schema.leaves()) {
    const std::string section = SectionOf(schema, leaf.path);
    if (section != current) {
      current = section;
      out += "\n### `" + (section.empty() ? std::string("(top level)") : section) + "`\n\n";
      if (const std::string doc = schema.SectionDoc(section); !doc.empty()) out += doc + ".\n\n";
      out += "| key | type | unit | default | range | meaning |\n";
      out += "|---|---|---|---|---|---|\n";
    }
    out += "| `" + leaf.path + "` | " + Cell(leaf.type) + " | " + Cell(leaf.unit) + " | `" +
           Cell(leaf.show(defaults)) + "` | " + Cell(leaf.range) + " | " + Cell(leaf.doc) + " |\n";
  }
  return out;
}

}  // namespace lander::scenario
