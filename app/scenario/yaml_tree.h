#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/scenario/scenario.h"

namespace lander::scenario {

// where a value came from
struct Location {
  std::string file;
  int line = 0;    // 1-based
  int column = 0;  // 1-based
};

// a parsed YAML document as plain data, every node with its location. the loader works on this
// rather than on yaml-cpp's nodes so that --set values (parsed from the command line) carry
// their own place, and so that size and depth are bounded before anything is walked
struct Entry;

struct Value {
  enum class Kind { kNull, kScalar, kSequence, kMapping };
  Kind kind = Kind::kNull;
  Location location;
  std::string scalar;          // kScalar: the text as written
  std::vector<Value> items;    // kSequence
  std::vector<Entry> entries;  // kMapping, in file order; keys unique
  Location key_location;       // where this value's key was written (the value's own, for the root)

  bool IsMapping() const { return kind == Kind::kMapping; }
  // the value of key, or null when absent
  const Value* Find(const std::string& key) const;
  Value* Find(const std::string& key);
  std::string KindName() const;  // "nothing", "a scalar", "a list", "a mapping"
};

// one key of a mapping and its value
struct Entry {
  std::string key;
  Value value;
};

// limits that keep a hostile file from exhausting memory or the stack
constexpr int kMaxDepth = 32;
constexpr size_t kMaxNodes = 200000;
constexpr size_t kMaxFileBytes = size_t{1} << 20;

// parses YAML text (one document). problems (syntax, duplicate keys, non-scalar keys, too deep,
// too large) become diagnostics; the result is set only when there are none
std::optional<Value> ParseYaml(const std::string& text, const std::string& file, int line_offset,
                               int column_offset, std::vector<Diagnostic>* diagnostics);

Diagnostic At(const Location& location, const std::string& message);

}  // namespace lander::scenario
