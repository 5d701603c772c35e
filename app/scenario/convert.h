#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/scenario/scenario.h"
#include "app/scenario/yaml_tree.h"
#include "core/time_window.h"

namespace lander::scenario {

// typed reads of a YAML value: "" on success, else what was expected and what was found
// (the loader prefixes "wrong type: <key>: ")
std::string Convert(const Value& v, double* out);
std::string Convert(const Value& v, int* out);
std::string Convert(const Value& v, uint64_t* out);
std::string Convert(const Value& v, bool* out);
std::string Convert(const Value& v, std::string* out);
std::string Convert(const Value& v, Eigen::Vector2d* out);
std::string Convert(const Value& v, Eigen::Vector3d* out);
std::string Convert(const Value& v, std::vector<TimeWindow>* out);
std::string Convert(const Value& v, std::vector<uint64_t>* out);
std::string Convert(const Value& v, UniformRange* out);
std::string Convert(const Value& v, std::optional<int>* out);

// the same values as YAML text (the docs' defaults)
std::string Show(double v);
std::string Show(int v);
std::string Show(uint64_t v);
std::string Show(bool v);
std::string Show(const std::string& v);
std::string Show(const Eigen::Vector2d& v);
std::string Show(const Eigen::Vector3d& v);
std::string Show(const std::vector<TimeWindow>& v);
std::string Show(const std::vector<uint64_t>& v);
std::string Show(const UniformRange& v);
std::string Show(const std::optional<int>& v);

// type names for the docs
const char* TypeName(double*);
const char* TypeName(int*);
const char* TypeName(uint64_t*);
const char* TypeName(bool*);
const char* TypeName(std::string*);
const char* TypeName(Eigen::Vector2d*);
const char* TypeName(Eigen::Vector3d*);
const char* TypeName(std::vector<TimeWindow>*);
const char* TypeName(std::vector<uint64_t>*);
const char* TypeName(UniformRange*);
const char* TypeName(std::optional<int>*);

// one of a fixed set of names
template <typename E>
using EnumNames = std::vector<std::pair<std::string, E>>;

std::string ConvertName(const Value& v, const std::vector<std::string>& names, size_t* index);

}  // namespace lander::scenario
