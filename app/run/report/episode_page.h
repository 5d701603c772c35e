#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "app/run/episode.h"

namespace lander::run {

// report.html of one run, self-contained (inline CSS, images as data URIs, no scripts, nothing
// fetched): the verdict and every success criterion with its measured value and threshold (from
// result["criteria"], so page and file agree), the failure reason in words; the map; the time
// series with the mission's states as bands and the decisions' reasons; the choosing frame as
// the paper's figure 5 and the frame of every rejected attempt; the scenario as run, the seed,
// the versions; and the timing table. result is result.json as written; scenario_yaml the
// scenario as run. the same run gives the same bytes outside the block between the comments
// <!-- timing --> and <!-- /timing -->. throws page::GnuplotError when the plots cannot be drawn
std::string EpisodePageHtml(const Episode& episode, const nlohmann::ordered_json& result,
                            const std::string& scenario_yaml);

}  // namespace lander::run
