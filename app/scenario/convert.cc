#include "app/scenario/convert.h"

#include <charconv>
#include <cmath>
#include <sstream>

#include "core/did_you_mean.h"

namespace lander::scenario {
namespace {

std::string Expected(const char* what, const Value& v) {
  return std::string("expected ") + what + ", got " + v.KindName();
}

// the whole scalar must be one number of type T
template <typename T>
bool ParseNumber(const std::string& text, T* out) {
  if (text.empty()) return false;
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (*begin == '+') ++begin;  // yaml allows an explicit sign, from_chars does not
  const auto [ptr, ec] = std::from_chars(begin, end, *out);
  return ec == std::errc() && ptr == end;
}

template <int N>
std::string ConvertVector(const Value& v, Eigen::Matrix<double, N, 1>* out, const char* what) {
  if (v.kind != Value::Kind::kSequence || v.items.size() != N) return Expected(what, v);
  Eigen::Matrix<double, N, 1> x;
  for (int i = 0; i < N; ++i) {
    if (const std::string e = Convert(v.items[i], &x[i]); !e.empty()) {
      return "element " + std::to_string(i) + ": " + e;
    }
  }
  *out = x;
  return "";
}

std::string Number(double x) {
  std::ostringstream s;
  s.precision(12);
  s << x;
  return s.str();
}

}  // namespace

std::string Convert(const Value& v, double* out) {
  double x = 0.0;
  if (v.kind != Value::Kind::kScalar || !ParseNumber(v.scalar, &x)) return Expected("a number", v);
  if (!std::isfinite(x)) return Expected("a finite number", v);
  *out = x;
  return "";
}

std::string Convert(const Value& v, int* out) {
  int x = 0;
  if (v.kind != Value::Kind::kScalar || !ParseNumber(v.scalar, &x)) {
    return Expected("an integer", v);
  }
  *out = x;
  return "";
}

std::string Convert(const Value& v, uint64_t* out) {
  uint64_t x = 0;
  if (v.kind != Value::Kind::kScalar || v.scalar.starts_with('-') || !ParseNumber(v.scalar, &x)) {
    return Expected("a non-negative integer", v);
  }
  *out = x;
  return "";
}

std::string Convert(const Value& v, bool* out) {
  if (v.kind == Value::Kind::kScalar) {
    for (const char* t : {"true", "True", "TRUE", "yes", "Yes", "on", "On"}) {
      if (v.scalar == t) return *out = true, "";
    }
    for (const char* f : {"false", "False", "FALSE", "no", "No", "off", "Off"}) {
      if (v.scalar == f) return *out = false, "";
    }
  }
  return Expected("true or false", v);
}

std::string Convert(const Value& v, std::string* out) {
  if (v.kind != Value::Kind::kScalar) return Expected("a string", v);
  *out = v.scalar;
  return "";
}

std::string Convert(const Value& v, Eigen::Vector2d* out) {
  return ConvertVector<2>(v, out, "a list [x, y]");
}

std::string Convert(const Value& v, Eigen::Vector3d* out) {
  return ConvertVector<3>(v, out, "a list [x, y, z]");
}

std::string Convert(const Value& v, std::vector<TimeWindow>* out) {
  if (v.kind == Value::Kind::kNull) return out->clear(), "";
  if (v.kind != Value::Kind::kSequence) return Expected("a list of [start, end] windows", v);
  std::vector<TimeWindow> windows;
  for (size_t i = 0; i < v.items.size(); ++i) {
    Eigen::Vector2d w;
    if (const std::string e = ConvertVector<2>(v.items[i], &w, "a window [start, end]");
        !e.empty()) {
      return "window " + std::to_string(i) + ": " + e;
    }
    windows.push_back({w.x(), w.y()});
  }
  *out = windows;
  return "";
}

std::string Convert(const Value& v, std::vector<uint64_t>* out) {
  if (v.kind == Value::Kind::kNull) return out->clear(), "";
  if (v.kind != Value::Kind::kSequence) return Expected("a list of seeds", v);
  std::vector<uint64_t> seeds;
  for (size_t i = 0; i < v.items.size(); ++i) {
    uint64_t s = 0;
    if (const std::string e = Convert(v.items[i], &s); !e.empty()) {
      return "element " + std::to_string(i) + ": " + e;
    }
    seeds.push_back(s);
  }
  *out = seeds;
  return "";
}

std::string Convert(const Value& v, UniformRange* out) {
  if (v.kind == Value::Kind::kNull) return *out = UniformRange{}, "";
  Eigen::Vector2d r;
  if (const std::string e = ConvertVector<2>(v, &r, "a range [min, max]"); !e.empty()) return e;
  *out = UniformRange{true, r.x(), r.y()};
  return "";
}

std::string Convert(const Value& v, std::optional<int>* out) {
  if (v.kind == Value::Kind::kNull) return out->reset(), "";
  int x = 0;
  if (const std::string e = Convert(v, &x); !e.empty()) return e;
  *out = x;
  return "";
}

std::string ConvertName(const Value& v, const std::vector<std::string>& names, size_t* index) {
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  if (v.kind != Value::Kind::kScalar) return Expected(("one of " + list).c_str(), v);
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] == v.scalar) return *index = i, "";
  }
  const std::string guess = DidYouMean(v.scalar, names);
  return Expected(("one of " + list).c_str(), v) +
         (guess.empty() ? "" : " (did you mean " + guess + "?)");
}

std::string Show(double v) { return Number(v); }
std::string Show(int v) { return std::to_string(v); }
std::string Show(uint64_t v) { return std::to_string(v); }
std::string Show(bool v) { return v ? "true" : "false"; }
std::string Show(const std::string& v) { return v.empty() ? "\"\"" : v; }
// gcc 12 warns falsely (-Wrestrict) on "literal" + std::string at -O3, so lists are appended
static std::string List(const std::vector<double>& values) {
  std::string s("[");
  for (size_t i = 0; i < values.size(); ++i) {
    if (i > 0) s.append(", ");
    s.append(Number(values[i]));
  }
  s.append("]");
  return s;
}
std::string Show(const Eigen::Vector2d& v) { return List({v.x(), v.y()}); }
std::string Show(const Eigen::Vector3d& v) { return List({v.x(), v.y(), v.z()}); }
std::string Show(const std::vector<TimeWindow>& v) {
  std::string s("[");
  for (size_t i = 0; i < v.size(); ++i) {
    if (i > 0) s.append(", ");
    s.append(List({v[i].start, v[i].end}));
  }
  s.append("]");
  return s;
}
std::string Show(const std::vector<uint64_t>& v) {
  std::string s("[");
  for (size_t i = 0; i < v.size(); ++i) {
    if (i > 0) s.append(", ");
    s.append(std::to_string(v[i]));
  }
  s.append("]");
  return s;
}
std::string Show(const UniformRange& v) { return v.enabled ? List({v.min, v.max}) : "off"; }
std::string Show(const std::optional<int>& v) { return v ? std::to_string(*v) : "none"; }

const char* TypeName(double*) { return "number"; }
const char* TypeName(int*) { return "integer"; }
const char* TypeName(uint64_t*) { return "integer >= 0"; }
const char* TypeName(bool*) { return "bool"; }
const char* TypeName(std::string*) { return "string"; }
const char* TypeName(Eigen::Vector2d*) { return "[x, y]"; }
const char* TypeName(Eigen::Vector3d*) { return "[x, y, z]"; }
const char* TypeName(std::vector<TimeWindow>*) { return "list of [start, end]"; }
const char* TypeName(std::vector<uint64_t>*) { return "list of integers"; }
const char* TypeName(UniformRange*) { return "[min, max]"; }
const char* TypeName(std::optional<int>*) { return "integer"; }

}  // namespace lander::scenario
