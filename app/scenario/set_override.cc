#include "app/scenario/set_override.h"

#include "app/scenario/schema.h"
#include "core/did_you_mean.h"

namespace lander::scenario {
namespace {

std::string Join(const std::string& section, const std::string& key) {
  return section.empty() ? key : section + "." + key;
}

// the place in the tree for a path, created (as mappings) where missing
Value& Place(Value& root, const std::vector<std::string>& segments, const Location& where) {
  Value* node = &root;
  for (const std::string& segment : segments) {
    if (node->kind != Value::Kind::kMapping) {
      *node = Value{};
      node->kind = Value::Kind::kMapping;
      node->location = where;
      node->key_location = where;
    }
    Value* child = node->Find(segment);
    if (!child) {
      Value fresh;
      fresh.location = where;
      fresh.key_location = where;
      node->entries.push_back(Entry{segment, fresh});
      child = &node->entries.back().value;
    }
    node = child;
  }
  return *node;
}

}  // namespace

void ExpandShorthands(Value& value, const std::string& path) {
  const Schema& schema = Schema::Get();
  if (value.kind == Value::Kind::kScalar) {
    if (const std::optional<std::string> key = schema.Shorthand(path)) {
      Value scalar = value;
      value.kind = Value::Kind::kMapping;
      value.scalar.clear();
      value.entries.clear();
      scalar.key_location = scalar.location;
      value.entries.push_back(Entry{*key, std::move(scalar)});
    }
    return;
  }
  if (value.kind != Value::Kind::kMapping) return;
  for (auto& [key, child] : value.entries) {
    const std::string child_path = Join(path, key);
    if (schema.IsSection(child_path)) ExpandShorthands(child, child_path);
  }
}

std::string UnknownKeyMessage(const std::string& section, const std::string& key) {
  const Schema& schema = Schema::Get();
  std::string guess = DidYouMean(key, schema.Children(section));
  if (!guess.empty()) {
    guess = Join(section, guess);
  } else {
    // the key exists elsewhere: "gps" written at the top instead of under sensors
    for (const Leaf& leaf : schema.leaves()) {
      const std::string& p = leaf.path;
      for (size_t at = p.find(key); at != std::string::npos; at = p.find(key, at + 1)) {
        const bool starts = at == 0 || p[at - 1] == '.';
        const bool ends = at + key.size() == p.size() || p[at + key.size()] == '.';
        if (starts && ends) {
          guess = p.substr(0, at + key.size());
          break;
        }
      }
      if (!guess.empty()) break;
    }
  }
  return "unknown key '" + Join(section, key) + "'" +
         (guess.empty() ? "" : " (did you mean " + guess + "?)");
}

void ApplySetOverride(Value& root, const std::string& argument, int index,
                      std::vector<Diagnostic>* diagnostics) {
  const std::string file = "--set #" + std::to_string(index + 1);
  const size_t eq = argument.find('=');
  if (eq == std::string::npos || eq == 0) {
    diagnostics->push_back(
        At({file, 1, 1}, "--set '" + argument + "': expected path=value, e.g. wind.speed=4"));
    return;
  }
  const std::string path = argument.substr(0, eq);
  const Schema& schema = Schema::Get();

  // check the path one segment at a time, so the message names the first wrong one
  std::vector<std::string> segments;
  std::string section;
  size_t begin = 0;
  bool is_leaf = false;
  while (true) {
    const size_t dot = path.find('.', begin);
    const std::string segment = path.substr(begin, dot == std::string::npos ? dot : dot - begin);
    const std::string here = Join(section, segment);
    if (segment.empty() || is_leaf || (!schema.FindLeaf(here) && !schema.IsSection(here))) {
      const std::string message =
          is_leaf ? "'" + section + "' is a value, it has no key '" + segment + "'"
                  : UnknownKeyMessage(section, segment);
      diagnostics->push_back(At({file, 1, static_cast<int>(begin) + 1}, message));
      return;
    }
    segments.push_back(segment);
    is_leaf = schema.FindLeaf(here) != nullptr;
    section = here;
    if (dot == std::string::npos) break;
    begin = dot + 1;
  }

  std::vector<Diagnostic> parse_errors;
  std::optional<Value> value =
      ParseYaml(argument.substr(eq + 1), file, 0, static_cast<int>(eq) + 1, &parse_errors);
  if (!value) {
    diagnostics->insert(diagnostics->end(), parse_errors.begin(), parse_errors.end());
    return;
  }
  // "detector=px4" sets the section's shorthand key, keeping the rest of the section
  if (!is_leaf && value->kind == Value::Kind::kScalar) {
    if (const std::optional<std::string> key = schema.Shorthand(section)) segments.push_back(*key);
  }
  const Location where{file, 1, 1};
  Value& target = Place(root, segments, where);
  const Location key_location = target.key_location;
  target = std::move(*value);
  target.key_location = key_location;
  std::string final_path;
  for (const std::string& segment : segments) final_path = Join(final_path, segment);
  ExpandShorthands(target, final_path);
}

}  // namespace lander::scenario
