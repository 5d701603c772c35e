#include "app/run/report/episode_page.h"

#include <cmath>
#include <cstdio>
#include <future>
#include <sstream>

#include "app/page/gnuplot.h"
#include "app/page/html.h"
#include "app/run/criteria.h"
#include "app/run/report/build_info.h"
#include "app/run/report/episode_plots.h"
#include "app/run/report/frame_figures.h"
#include "core/number_text.h"

namespace lander::run {
namespace {

using Json = nlohmann::ordered_json;
using page::Escape;

// a figure for a reader: 4 significant digits
std::string Figure(double x) {
  if (!std::isfinite(x)) return "–";
  char text[32];
  std::snprintf(text, sizeof(text), "%.4g", x);
  return text;
}

std::string JsonFigure(const Json& value) {
  if (value.is_boolean()) return value.get<bool>() ? "yes" : "no";
  if (value.is_number()) return Figure(value.get<double>());
  if (value.is_string()) return value.get<std::string>();
  return "–";
}

// the value exactly as result.json has it, for a reader of the page's source (and its test)
std::string DataValue(const Json& value) { return Escape(value.dump()); }

std::string Img(const std::string& alt, const std::string& mime, const std::string& bytes) {
  return "<img alt=\"" + Escape(alt) + "\" src=\"" + page::DataUri(mime, bytes) + "\">";
}

// "Produced by GNUPLOT 5.4 patchlevel 4" in an SVG's description
std::string GnuplotVersion(const std::string& svg) {
  const std::string mark = "Produced by GNUPLOT ";
  const size_t at = svg.find(mark);
  if (at == std::string::npos) return "unknown";
  const size_t end = svg.find('<', at);
  std::string version = svg.substr(at + mark.size(), end - at - mark.size());
  while (!version.empty() && version.back() == ' ') version.pop_back();
  return version;
}

void Verdict(std::ostringstream& h, const Episode& episode, const Json& result) {
  const LandingScore score = episode.Score();
  const char* css = score.success ? "verdict-ok" : score.error ? "verdict-error" : "verdict-fail";
  const std::string word = score.success ? "SUCCESS"
                           : score.error ? "ERROR (the run is void)"
                                         : "FAILED: " + std::string(ToString(score.reason));
  h << "<p class=\"big " << css << "\" id=\"verdict\">" << Escape(word) << "</p>\n";
  if (!score.success) {
    h << "<p id=\"failure-reason\" data-reason=\"" << ToString(score.reason) << "\">"
      << Escape(ExplainReason(score.reason)) << " <b>" << Escape(score.detail) << "</b></p>\n";
  }
  const Json& landing = result["landing"];
  const Json& mission = result["mission"];
  h << "<table><tr><th class=\"l\">landing target</th><td class=\"l\">"
    << Escape(landing["target"].get<std::string>())
    << (landing["chosen_site_id"].is_null()
            ? std::string()
            : " (site " + std::to_string(landing["chosen_site_id"].get<int>()) +
                  (score.site_gt_safe ? ", safe by ground truth)" : ", unsafe by ground truth)"))
    << "</td></tr>\n<tr><th class=\"l\">landing signal</th><td class=\"l\">"
    << Escape(mission["trigger"].get<std::string>()) << " at "
    << JsonFigure(mission["trigger_time_s"]) << " s</td></tr>\n"
    << "<tr><th class=\"l\">touchdown</th><td class=\"l\">"
    << JsonFigure(landing["touchdown_time_s"])
    << " s</td></tr>\n<tr><th class=\"l\">mission's final state</th><td class=\"l\">"
    << Escape(mission["final_state"].get<std::string>())
    << "</td></tr>\n<tr><th class=\"l\">run stopped</th><td class=\"l\">"
    << Escape(result["run"]["stop_reason"].get<std::string>()) << " at "
    << JsonFigure(result["run"]["sim_end_s"]) << " s of sim time</td></tr>\n</table>\n";
}

void CriteriaTable(std::ostringstream& h, const Json& criteria, const LandingScore& score) {
  h << "<h2>Success criteria</h2>\n<p class=\"note\">In the grader's order; the first that does "
       "not pass is the verdict's reason. Thresholds from the scenario's <code>success:</code>; "
       "the "
       "terrain judged on ground truth under the vehicle's own footprint.</p>\n"
       "<table id=\"criteria\"><tr><th class=\"l\">criterion</th><th class=\"l\">what</th>"
       "<th>measured</th><th>threshold</th><th class=\"l\">unit</th><th class=\"l\">result</th>"
       "</tr>\n";
  bool decided = score.success;
  for (const Json& c : criteria) {
    const bool passed = c["passed"].get<bool>();
    const bool measured = !c["measured"].is_null();
    const char* css = passed ? "pass" : measured ? "fail" : "fail unmeasured";
    std::string verdict = passed ? "pass" : measured ? "FAIL" : "FAIL (not measured)";
    if (!passed && !decided) {
      verdict += ": the reason";
      decided = true;
    }
    h << "<tr class=\"" << css << "\" data-name=\"" << Escape(c["name"].get<std::string>())
      << "\"><td class=\"l\">" << Escape(c["name"].get<std::string>()) << "</td><td class=\"l\">"
      << Escape(c["what"].get<std::string>()) << "</td><td class=\"measured\" data-value=\""
      << DataValue(c["measured"]) << "\">" << JsonFigure(c["measured"])
      << "</td><td class=\"threshold\" data-value=\"" << DataValue(c["threshold"]) << "\">"
      << (c["threshold"].is_null()
              ? "must hold"
              : (c.value("comparison", "<=") == ">=" ? "≥ " : "≤ ") + JsonFigure(c["threshold"]))
      << "</td><td class=\"l\">" << Escape(c["unit"].get<std::string>())
      << "</td><td class=\"l verdict\" data-passed=\"" << (passed ? "true" : "false") << "\">"
      << verdict << "</td></tr>\n";
  }
  h << "</table>\n";
}

void StatesAndDecisions(std::ostringstream& h, const Episode& episode) {
  const double end = episode.observation().end_time;
  h << "<table id=\"states\"><tr><th class=\"l\">band</th><th class=\"l\">state</th><th>from "
       "[s]</th><th>to [s]</th><th>lasted [s]</th></tr>\n";
  for (const StateSpan& s : StateSpans(episode.onboard().decisions(), end)) {
    h << "<tr><td style=\"background:" << StateColour(s.state)
      << "; width: 2em\"></td><td class=\"l\">" << mission::ToString(s.state) << "</td><td>"
      << Figure(s.start) << "</td><td>" << Figure(s.end) << "</td><td>" << Figure(s.end - s.start)
      << "</td></tr>\n";
  }
  h << "</table>\n<h3>Decisions</h3>\n<table id=\"decisions\"><tr><th>t [s]</th><th "
       "class=\"l\">state</th><th class=\"l\">trigger</th><th>site</th><th class=\"l\">reason"
       "</th></tr>\n";
  for (const mission::DecisionLogEntry& d : episode.onboard().decisions()) {
    const std::string states =
        d.from == d.to ? std::string(mission::ToString(d.from))
                       : std::string(mission::ToString(d.from)) + " → " + mission::ToString(d.to);
    h << "<tr><td>" << Figure(d.t) << "</td><td class=\"l\">" << states << "</td><td class=\"l\">"
      << mission::ToString(d.trigger) << "</td><td>"
      << (d.site_id >= 0 ? std::to_string(d.site_id) : "") << "</td><td class=\"l\">"
      << Escape(d.reason) << "</td></tr>\n";
  }
  h << "</table>\n";
}

void FrameGrid(std::ostringstream& h, const onboard::ChoosingFrame& frame, const Episode& episode,
               const std::string& id) {
  h << "<div class=\"grid\" id=\"" << id << "\">\n";
  for (const FrameImage& image : FrameImages(frame, episode.onboard(), episode.scenario().depth)) {
    h << "<figure>" << Img(image.caption, "image/png", image.png) << "<figcaption>"
      << Escape(image.caption) << "</figcaption></figure>\n";
  }
  h << "</div>\n";
}

std::string FrameTitle(const onboard::ChoosingFrame& frame) {
  return "detector frame " + std::to_string(frame.frame) + " at t = " + Figure(frame.t) +
         " s, kept for site " + std::to_string(frame.site_id);
}

void Frames(std::ostringstream& h, const Episode& episode) {
  const onboard::Onboard& onboard = episode.onboard();
  h << "<h2>The choosing frame (the paper's figure 5)</h2>\n";
  if (onboard.choosing_frame()) {
    const onboard::ChoosingFrame& frame = *onboard.choosing_frame();
    h << "<p class=\"note\">" << Escape(FrameTitle(frame))
      << ": costmaps red high, blue low, black undefined.</p>\n";
    if (frame.result.frame.layers.empty())
      h << "<p class=\"note\">No costmaps: onboard.artifacts.keep_layers is off.</p>\n";
    FrameGrid(h, frame, episode, "choosing-frame");
  } else {
    h << "<p class=\"note\">No site was chosen, so no frame chose one.</p>\n";
  }
  h << "<h2>Rejected attempts</h2>\n";
  if (onboard.rejected_frames().empty())
    h << "<p class=\"note\">None: no site was tried and given up.</p>\n";
  int k = 0;
  for (const onboard::ChoosingFrame& frame : onboard.rejected_frames()) {
    h << "<h3>Site " << frame.site_id << "</h3>\n";
    // why it was given up: the decisions about that site after it was first tried
    for (const mission::DecisionLogEntry& d : onboard.decisions()) {
      if (d.site_id == frame.site_id && d.reason.find("failed") != std::string::npos)
        h << "<p class=\"note\">t = " << Figure(d.t) << " s: " << Escape(d.reason) << "</p>\n";
    }
    h << "<p class=\"note\">" << Escape(FrameTitle(frame)) << ".</p>\n";
    FrameGrid(h, frame, episode, "rejected-" + std::to_string(k++));
  }
}

void Measures(std::ostringstream& h, const Json& result) {
  const Json& d = result["detection"];
  const Json& e = result["estimation"];
  h << "<h2>Detection and estimation</h2>\n<table>"
    << "<tr><th class=\"l\">detection precision (final sites safe by ground truth)</th><td>"
    << JsonFigure(d["precision"]) << "</td></tr>\n"
    << "<tr><th class=\"l\">detection recall (safe regions seen that got a site)</th><td>"
    << JsonFigure(d["recall"]) << "</td></tr>\n"
    << "<tr><th class=\"l\">sites known at the end</th><td>" << JsonFigure(d["sites"])
    << "</td></tr>\n<tr><th class=\"l\">detector calls</th><td>" << JsonFigure(d["detector_calls"])
    << "</td></tr>\n<tr><th class=\"l\">estimate rmse, airborne [m]</th><td>"
    << JsonFigure(e["rmse_m"]) << "</td></tr>\n<tr><th class=\"l\">energy drawn [Wh]</th><td>"
    << JsonFigure(result["mission"]["energy_wh"]) << "</td></tr>\n</table>\n";
}

void Timing(std::ostringstream& h, const Json& timing) {
  h << "<!-- timing -->\n<h2>Timing</h2>\n<p class=\"note\">Wall clock of this run on its machine "
       "(result.json's timing; the only part of the page that differs between runs of the same "
       "seed).</p>\n<table id=\"timing\">\n";
  for (const char* key : {"sim_s", "wall_s", "rtf", "cpu_s", "rtf_cpu", "setup_s",
                          "detector_ms_median", "detector_cpu_ms_median"}) {
    h << "<tr><td class=\"l\">" << key << "</td><td>" << JsonFigure(timing[key]) << "</td></tr>\n";
  }
  h << "</table>\n<table><tr><th class=\"l\">stage of the loop</th><th>wall [s]</th><th>cpu "
       "[s]</th></tr>\n";
  for (const auto& [stage, seconds] : timing["stages_s"].items()) {
    h << "<tr><td class=\"l\">" << Escape(stage) << "</td><td>" << JsonFigure(seconds)
      << "</td><td>"
      << JsonFigure(timing["stages_cpu_s"].contains(stage) ? timing["stages_cpu_s"][stage] : Json())
      << "</td></tr>\n";
  }
  h << "</table>\n<!-- /timing -->\n";
}

}  // namespace

std::string EpisodePageHtml(const Episode& episode, const Json& result,
                            const std::string& scenario_yaml) {
  // gnuplot draws in its own process while the frames' images are encoded here
  const EpisodeFigures figures = MakeEpisodeFigures(episode);
  std::future<std::vector<std::string>> plots = std::async(
      std::launch::async, [&figures] { return page::RenderSvg(figures.figures, figures.inputs); });
  std::ostringstream frames;
  Frames(frames, episode);
  const std::vector<std::string> svgs = plots.get();
  const scenario::Scenario& s = episode.scenario();
  const std::string title = s.name + " (seed " + std::to_string(s.seed) + ")";

  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>Landing: "
    << Escape(title) << "</title>\n<style>" << page::StyleSheet() << "</style></head><body>\n";
  h << "<h1>Landing episode: " << Escape(title) << "</h1>\n";
  if (!s.description.empty()) h << "<p class=\"note\">" << Escape(s.description) << "</p>\n";
  Verdict(h, episode, result);
  CriteriaTable(h, result["criteria"], episode.Score());

  h << "<h2>Map</h2>\n<figure>" << Img("map", "image/svg+xml", svgs[0])
    << "<figcaption>Ground-truth safety under the vehicle's footprint (green: safe), the survey "
       "area, the flown path (truth) and the on-board estimate, the final sites as discs of the "
       "footprint coloured by ground truth, the chosen site or the launch point as the target, "
       "the launch point and the touchdown.</figcaption></figure>\n";
  h << "<h2>Flight</h2>\n<figure>" << Img("time series", "image/svg+xml", svgs[1])
    << "<figcaption>Truth and the on-board estimate over sim time; the distance to the chosen "
       "site counts from the choice on.</figcaption></figure>\n";
  StatesAndDecisions(h, episode);
  h << frames.str();
  Measures(h, result);

  h << "<h2>The scenario as run</h2>\n<p>Seed <b id=\"seed\">" << s.seed << "</b>, file "
    << Escape(s.file) << ".</p>\n<pre id=\"scenario\">" << Escape(scenario_yaml) << "</pre>\n";
  h << "<h2>Versions</h2>\n<table id=\"versions\">\n";
  std::vector<std::pair<std::string, std::string>> versions = BuildVersions();
  versions.emplace_back("gnuplot (the plots)", GnuplotVersion(svgs[0]));
  for (const auto& [name, version] : versions) {
    h << "<tr><td class=\"l\">" << Escape(name) << "</td><td class=\"l\">" << Escape(version)
      << "</td></tr>\n";
  }
  h << "</table>\n";
  Timing(h, result["timing"]);
  h << "</body></html>\n";
  return h.str();
}

}  // namespace lander::run
