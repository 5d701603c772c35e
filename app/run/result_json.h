#pragma once

#include <nlohmann/json.hpp>

#include "app/run/episode.h"

namespace lander::run {

// result.json of one run: scenario, seed, success, failure_reason, landing.*, scoring.*,
// criteria (SuccessCriteriaTable), mission.*, detection.*, estimation.*, run.* and timing.*.
// everything outside "timing" depends only on the scenario and the seed (Monte Carlo reads this
// file; keep the keys stable)
nlohmann::ordered_json ResultJson(const Episode& episode, const scoring::DetectionScore& detection);

// the same without "timing": what must be byte-identical between runs of the same seed
nlohmann::ordered_json DeterministicPart(nlohmann::ordered_json result);

}  // namespace lander::run
