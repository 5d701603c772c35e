#include "app/scenario/yaml_tree.h"

#include <yaml-cpp/yaml.h>

#include <exception>

namespace lander::scenario {
namespace {

struct Converter {
  std::string file;
  int line_offset = 0;
  int column_offset = 0;
  std::vector<Diagnostic>* diagnostics = nullptr;
  size_t nodes = 0;
  bool failed = false;

  Location Where(const YAML::Mark& mark, const Location& fallback) const {
    if (mark.line < 0 || mark.column < 0) return fallback;
    Location l{file, mark.line + 1 + line_offset, mark.column + 1};
    if (mark.line == 0) l.column += column_offset;
    return l;
  }

  void Fail(const Location& where, const std::string& message) {
    if (!failed) diagnostics->push_back(At(where, message));
    failed = true;
  }

  // yaml-cpp shares the node of an alias with its anchor, so a document of aliases can expand
  // exponentially; the node count bounds that, the depth bounds recursion
  Value Convert(const YAML::Node& node, const Location& fallback, int depth) {
    Value v;
    v.location = Where(node.Mark(), fallback);
    v.key_location = v.location;
    if (failed) return v;
    if (++nodes > kMaxNodes) {
      Fail(v.location, "the document is too large (more than " + std::to_string(kMaxNodes) +
                           " nodes, aliases expanded)");
      return v;
    }
    if (depth > kMaxDepth) {
      Fail(v.location, "nesting is deeper than " + std::to_string(kMaxDepth) + " levels");
      return v;
    }
    switch (node.Type()) {
      case YAML::NodeType::Undefined:
      case YAML::NodeType::Null:
        v.kind = Value::Kind::kNull;
        break;
      case YAML::NodeType::Scalar:
        v.kind = Value::Kind::kScalar;
        v.scalar = node.Scalar();
        break;
      case YAML::NodeType::Sequence:
        v.kind = Value::Kind::kSequence;
        for (const YAML::Node& item : node) {
          v.items.push_back(Convert(item, v.location, depth + 1));
          if (failed) return v;
        }
        break;
      case YAML::NodeType::Map:
        v.kind = Value::Kind::kMapping;
        for (const auto& entry : node) {
          const Location key_at = Where(entry.first.Mark(), v.location);
          if (!entry.first.IsScalar()) {
            Fail(key_at, "keys must be plain words, not " +
                             std::string(entry.first.IsNull() ? "empty" : "lists or mappings"));
            return v;
          }
          const std::string key = entry.first.Scalar();
          if (const Value* previous = v.Find(key)) {
            Fail(key_at, "duplicate key '" + key + "' (first given at line " +
                             std::to_string(previous->key_location.line) + ")");
            return v;
          }
          Value child = Convert(entry.second, key_at, depth + 1);
          child.key_location = key_at;
          v.entries.push_back(Entry{key, std::move(child)});
          if (failed) return v;
        }
        break;
    }
    return v;
  }
};

}  // namespace

Diagnostic At(const Location& location, const std::string& message) {
  return Diagnostic{location.file, location.line, location.column, message};
}

const Value* Value::Find(const std::string& key) const {
  for (const auto& [k, v] : entries) {
    if (k == key) return &v;
  }
  return nullptr;
}

Value* Value::Find(const std::string& key) {
  for (auto& [k, v] : entries) {
    if (k == key) return &v;
  }
  return nullptr;
}

std::string Value::KindName() const {
  switch (kind) {
    case Kind::kNull:
      return "nothing";
    case Kind::kScalar:
      return "'" + scalar + "'";
    case Kind::kSequence:
      return "a list";
    case Kind::kMapping:
      return "a mapping";
  }
  return "?";
}

std::optional<Value> ParseYaml(const std::string& text, const std::string& file, int line_offset,
                               int column_offset, std::vector<Diagnostic>* diagnostics) {
  const Location start{file, 1 + line_offset, 1 + column_offset};
  if (text.size() > kMaxFileBytes) {
    diagnostics->push_back(
        At(start, "the file is larger than " + std::to_string(kMaxFileBytes >> 20) + " MiB"));
    return std::nullopt;
  }
  if (text.find('\0') != std::string::npos) {
    diagnostics->push_back(At(start, "the file contains a NUL byte; it is not YAML text"));
    return std::nullopt;
  }
  Converter converter{file, line_offset, column_offset, diagnostics};
  try {
    const YAML::Node root = YAML::Load(text);
    Value value = converter.Convert(root, start, 0);
    if (converter.failed) return std::nullopt;
    return value;
  } catch (const YAML::Exception& e) {
    Diagnostic d = At(converter.Where(e.mark, start), "YAML syntax error: " + e.msg);
    diagnostics->push_back(d);
  } catch (const std::exception& e) {
    diagnostics->push_back(At(start, std::string("YAML error: ") + e.what()));
  }
  return std::nullopt;
}

}  // namespace lander::scenario
