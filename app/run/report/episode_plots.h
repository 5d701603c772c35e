#pragma once

#include <string>
#include <vector>

#include "app/page/gnuplot.h"
#include "app/run/episode.h"

namespace lander::run {

// one stretch of the mission in one state, from the decision log
struct StateSpan {
  mission::MissionState state = mission::MissionState::kIdle;
  double start = 0.0;  // s
  double end = 0.0;    // s
};

// the mission's states over [0, end] from its decisions (each state change starts a span)
std::vector<StateSpan> StateSpans(const std::vector<mission::DecisionLogEntry>& decisions,
                                  double end);

// the colour of a state's band ('#rrggbb'), the same in the plot and the page's legend
std::string StateColour(mission::MissionState state);

// the episode page's figures, to render in one gnuplot call
struct EpisodeFigures {
  std::vector<page::GnuplotFigure> figures;  // [0] the map, [1] the time series
  std::vector<page::GnuplotInput> inputs;    // the map's backdrop picture
};

// the top-down map: ground-truth safety (shaded surface, safe cells green), the survey area, the
// flown truth and the estimate, the detected sites (discs of the footprint, green when safe by
// ground truth, red when not, with ids), the chosen site, the landing target, the launch point
// and the touchdown; and the time series stacked on one time axis with the mission's states as
// bands: altitude, speed, horizontal distance to the chosen site, estimate error and battery
EpisodeFigures MakeEpisodeFigures(const Episode& episode);

}  // namespace lander::run
