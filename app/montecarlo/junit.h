#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/montecarlo/batch_plan.h"

namespace lander::montecarlo {

// JUnit XML of a batch, the format CI servers display (GitLab, Jenkins, GitHub reporters):
// <testsuites> with one <testsuite> per variant, holding one <testcase> per episode (name
// "SCENARIO seed N", time its wall seconds; <failure> with the failure reason and detail for a
// failed episode, <error> for an error episode) and one per gate of summary["gates"] (<failure>
// when it does not hold). every element carries its counts: tests, failures, errors, skipped,
// time. failed episodes name their folder below batch_dir when it was kept
std::string JunitXml(const Manifest& manifest, const std::vector<nlohmann::json>& records,
                     const nlohmann::json& summary, const std::filesystem::path& batch_dir);

}  // namespace lander::montecarlo
