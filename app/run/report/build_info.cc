#include "app/run/report/build_info.h"

#include <mujoco/mujoco.h>

#include "app/run/report/build_versions.h"
#include "app/run/report/git_commit.h"

namespace lander::run {

std::vector<std::pair<std::string, std::string>> BuildVersions() {
  std::vector<std::pair<std::string, std::string>> rows = {
      {"lander (git)", LANDER_GIT_COMMIT},
      {"build type", LANDER_BUILD_TYPE},
      {"compiler", LANDER_COMPILER},
      {"MuJoCo (running)", mj_versionString()},
  };
  const std::vector<std::pair<std::string, std::string>> dependencies = {
      LANDER_DEPENDENCY_VERSIONS};
  rows.insert(rows.end(), dependencies.begin(), dependencies.end());
  return rows;
}

}  // namespace lander::run
