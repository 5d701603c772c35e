#pragma once

#include <string>
#include <utility>
#include <vector>

namespace lander::run {

// what this binary is: its commit, build type and compiler, the versions of the libraries it was
// built against and of the MuJoCo it runs with, as (name, version) rows
std::vector<std::pair<std::string, std::string>> BuildVersions();

}  // namespace lander::run
