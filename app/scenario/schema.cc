#include "app/scenario/schema.h"

#include <algorithm>

namespace lander::scenario {

const Schema& Schema::Get() {
  static const Schema schema = [] {
    Schema s;
    DeclareKeys(s);
    return s;
  }();
  return schema;
}

void Schema::AddLeaf(Leaf leaf) {
  // every prefix of a leaf is a section
  for (size_t dot = leaf.path.find('.'); dot != std::string::npos;
       dot = leaf.path.find('.', dot + 1)) {
    const std::string prefix = leaf.path.substr(0, dot);
    const bool known = std::any_of(sections_.begin(), sections_.end(),
                                   [&](const auto& s) { return s.first == prefix; });
    if (!known) sections_.emplace_back(prefix, "");
  }
  leaves_.push_back(std::move(leaf));
}

void Schema::AddSection(const std::string& path, const std::string& doc,
                        const std::string& shorthand) {
  auto it = std::find_if(sections_.begin(), sections_.end(),
                         [&](const auto& s) { return s.first == path; });
  if (it == sections_.end()) {
    sections_.emplace_back(path, doc);
  } else {
    it->second = doc;
  }
  if (!shorthand.empty()) shorthands_.emplace_back(path, shorthand);
}

const Leaf* Schema::FindLeaf(const std::string& path) const {
  for (const Leaf& leaf : leaves_) {
    if (leaf.path == path) return &leaf;
  }
  return nullptr;
}

bool Schema::IsSection(const std::string& path) const {
  if (path.empty()) return true;
  return std::any_of(sections_.begin(), sections_.end(),
                     [&](const auto& s) { return s.first == path; });
}

std::vector<std::string> Schema::Children(const std::string& section) const {
  const std::string prefix = section.empty() ? "" : section + ".";
  std::vector<std::string> names;
  auto add = [&](const std::string& path) {
    if (!path.starts_with(prefix) || path.size() == prefix.size()) return;
    const std::string rest = path.substr(prefix.size());
    const std::string name = rest.substr(0, rest.find('.'));
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  };
  for (const Leaf& leaf : leaves_) add(leaf.path);
  return names;
}

std::optional<std::string> Schema::Shorthand(const std::string& section) const {
  for (const auto& [path, key] : shorthands_) {
    if (path == section) return key;
  }
  return std::nullopt;
}

const Leaf* Schema::FindByOptionsPath(const std::string& options_path) const {
  const Leaf* best = nullptr;
  for (const Leaf& leaf : leaves_) {
    const std::string& p = leaf.options_path;
    if (!options_path.starts_with(p)) continue;
    const bool whole = options_path.size() == p.size() || options_path[p.size()] == '.' ||
                       options_path[p.size()] == '[';
    if (whole && (!best || p.size() > best->options_path.size())) best = &leaf;
  }
  return best;
}

std::string Schema::SectionDoc(const std::string& section) const {
  for (const auto& [path, doc] : sections_) {
    if (path == section) return doc;
  }
  return "";
}

}  // namespace lander::scenario
