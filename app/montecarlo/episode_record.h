#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "app/montecarlo/batch_plan.h"
#include "app/montecarlo/episode_pool.h"

namespace lander::montecarlo {

// one line of results.jsonl: the episode's result.json fields, plus
//   seed, variant      which episode
//   status             "ok", or "error" when the episode produced no result (crash, hang, ...)
//   error              why (only with status error); success is then false and failure_reason
//                      "error"
//   timing.episode_wall_s  s of wall clock the episode process took, measured by the batch
nlohmann::json MakeRecord(const Manifest& manifest, const EpisodeKey& key,
                          const EpisodeOutcome& outcome);

// the record's key; nullopt when its variant is not in the manifest
std::optional<EpisodeKey> RecordKey(const Manifest& manifest, const nlohmann::json& record);

// a record without its timing (what must agree between two runs of the same episode)
nlohmann::json WithoutTiming(nlohmann::json record);

// the number at a dotted path ("landing.slope_deg"); NaN when missing, null or not a number
double NumberAt(const nlohmann::json& record, const std::string& path);
// the string at a dotted path; fallback when missing or not a string
std::string StringAt(const nlohmann::json& record, const std::string& path,
                     const std::string& fallback);
bool Succeeded(const nlohmann::json& record);  // success is true
bool IsError(const nlohmann::json& record);    // status is "error"

}  // namespace lander::montecarlo
