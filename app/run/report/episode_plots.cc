#include "app/run/report/episode_plots.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "app/run/artifacts.h"
#include "core/number_text.h"

namespace lander::run {
namespace {

using mission::MissionState;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// px on the longer side: gnuplot spends its time per pixel, and the plot shows about this many
constexpr int kMaxBackdropPx = 640;

std::string N(double x) { return NumberText(x); }

std::string PngBytes(const cv::Mat& image) {
  std::vector<uchar> bytes;
  if (!cv::imencode(".png", image, bytes, {cv::IMWRITE_PNG_COMPRESSION, 1}))
    throw std::runtime_error("encoding the map's backdrop");
  return std::string(bytes.begin(), bytes.end());
}

// gnuplot points of one style: "x y" rows in a data block
std::string Points(const std::string& name, const std::vector<Eigen::Vector3d>& points) {
  std::vector<double> xs, ys;
  for (const Eigen::Vector3d& p : points) {
    xs.push_back(p.x());
    ys.push_back(p.y());
  }
  return page::Datablock(name, {xs, ys});
}

page::GnuplotFigure MapFigure(const Episode& episode, std::vector<page::GnuplotInput>* inputs) {
  const worlds::GroundTruth& gt = episode.ground_truth();
  const worlds::MapFrame& f = gt.frame();
  cv::Mat backdrop = SafetyBackdrop(gt);
  const int longer = std::max(backdrop.cols, backdrop.rows);
  if (longer > kMaxBackdropPx) {
    const double scale = static_cast<double>(kMaxBackdropPx) / longer;
    cv::resize(backdrop, backdrop, cv::Size(), scale, scale, cv::INTER_AREA);
  }
  inputs->push_back({"backdrop.png", PngBytes(backdrop)});
  const double x_lo = f.x_min, x_hi = f.x_min + f.cols * f.cell;
  const double y_hi = f.y_max, y_lo = f.y_max - f.rows * f.cell;
  const double dx = (x_hi - x_lo) / backdrop.cols, dy = (y_hi - y_lo) / backdrop.rows;

  std::vector<double> tx, ty, ex, ey;
  for (const TelemetryRow& row : episode.telemetry()) {
    tx.push_back(row.truth.p_W.x());
    ty.push_back(row.truth.p_W.y());
    const bool aligned = row.telemetry.estimator_aligned;
    ex.push_back(aligned ? row.telemetry.estimate.p_W.x() : kNaN);
    ey.push_back(aligned ? row.telemetry.estimate.p_W.y() : kNaN);
  }
  std::vector<double> sx, sy, sr, ssafe, sid;
  const double footprint = gt.options().safety.footprint_radius;
  for (const perception::LandingSite& s : episode.onboard().telemetry().sites) {
    sx.push_back(s.p_W.x());
    sy.push_back(s.p_W.y());
    sr.push_back(footprint);
    ssafe.push_back(gt.SafeAt(s.p_W.x(), s.p_W.y()) ? 1.0 : 0.0);
    sid.push_back(s.id);
  }
  const LandingObservation& o = episode.observation();
  const mission::MissionOptions& m = episode.scenario().onboard.mission;

  std::string c = page::Datablock("truth", {tx, ty}) + page::Datablock("estimate", {ex, ey}) +
                  page::Datablock("sites", {sx, sy, sr, ssafe, sid});
  c += Points("launch", {episode.scenario().sim.start.p_W});
  c += Points("target", o.target != TargetKind::kNone ? std::vector<Eigen::Vector3d>{o.target_W}
                                                      : std::vector<Eigen::Vector3d>{});
  c += Points("touchdown", o.touched_down ? std::vector<Eigen::Vector3d>{o.touchdown_p_W}
                                          : std::vector<Eigen::Vector3d>{});
  // the key on grey, so that the flight's yellow and cyan (map.png's colours) read in it too
  c += "set title 'Ground-truth safety, flight and sites (north up)'\n"
       "set xlabel 'x (east) [m]'\nset ylabel 'y (north) [m]'\nset size ratio -1\n"
       "set key outside right top opaque fc rgb '#5a5a5a' box tc rgb '#ffffff'\nset grid front\n"
       "set xrange [" +
       N(x_lo) + ":" + N(x_hi) + "]\nset yrange [" + N(y_lo) + ":" + N(y_hi) + "]\n";
  c += "set object 1 rect from " + N(m.survey_min_W.x()) + "," + N(m.survey_min_W.y()) + " to " +
       N(m.survey_max_W.x()) + "," + N(m.survey_max_W.y()) +
       " front fillstyle empty border lc rgb '#ffffff' lw 1.5 dt 2\n";
  c += "plot 'backdrop.png' binary filetype=png origin=(" + N(x_lo + 0.5 * dx) + "," +
       N(y_lo + 0.5 * dy) + ") dx=" + N(dx) + " dy=" + N(dy) + " with rgbimage notitle";
  c += ", keyentry with lines lc rgb '#ffffff' dt 2 lw 1.5 title 'survey area'";
  c += ", $truth using 1:2 with lines lc rgb '#ffd400' lw 2.5 title 'flown (truth)'";
  c += ", $estimate using 1:2 with lines lc rgb '#00d8ff' lw 1.5 dt 2 title 'estimate'";
  if (!sx.empty()) {
    c += ", $sites using 1:($4 > 0 ? $2 : NaN):3 with circles fs transparent solid 0.55 border "
         "lc rgb '#000000' fc rgb '#2ca02c' title 'site, gt safe'";
    c += ", $sites using 1:($4 > 0 ? NaN : $2):3 with circles fs transparent solid 0.55 border "
         "lc rgb '#000000' fc rgb '#d62728' title 'site, gt unsafe'";
    c += ", $sites using 1:2:(sprintf('%d', $5)) with labels offset 1.4,0.9 font ',9' tc rgb "
         "'#000000' notitle";
  }
  if (o.target != TargetKind::kNone) {
    c += std::string(", $target using 1:2 with points pt 6 ps 3.2 lw 3 lc rgb '#e000e0' title ") +
         (o.target == TargetKind::kLaunch ? "'target: launch point'" : "'chosen site'");
  }
  c += ", $launch using 1:2 with points pt 4 ps 1.8 lw 2.5 lc rgb '#66b3ff' title 'launch'";
  if (o.touched_down)
    c += ", $touchdown using 1:2 with points pt 2 ps 2.2 lw 3 lc rgb '#ffffff' title 'touchdown'";
  const double aspect = (y_hi - y_lo) / std::max(1e-9, x_hi - x_lo);
  const int side = 720;
  return {side + 250, std::clamp(static_cast<int>(side * aspect) + 100, 300, 1400), c};
}

// the y range of a panel: from 0 for distances; fixed with a note when nothing was measured
// (gnuplot refuses to autoscale on no points)
std::string YRange(const std::vector<const std::vector<double>*>& columns, bool from_zero) {
  for (const std::vector<double>* column : columns) {
    for (double v : *column) {
      if (std::isfinite(v)) return from_zero ? "set yrange [0:*]\n" : "set yrange [*:*]\n";
    }
  }
  return "set yrange [0:1]\nset label 99 'not measured in this run' at graph 0.5, graph 0.5 "
         "center front\n";
}

page::GnuplotFigure SeriesFigure(const Episode& episode) {
  const Eigen::Vector3d& launch = episode.scenario().sim.start.p_W;
  std::vector<double> t, alt, est_alt, speed, est_speed, dist, err, sigma, charge;
  for (const TelemetryRow& row : episode.telemetry()) {
    const onboard::Telemetry& m = row.telemetry;
    const bool aligned = m.estimator_aligned;
    t.push_back(row.truth.t);
    alt.push_back(row.truth.p_W.z() - launch.z());
    est_alt.push_back(aligned ? m.estimate.p_W.z() - launch.z() : kNaN);
    speed.push_back(row.truth.v_W.norm());
    est_speed.push_back(aligned ? m.estimate.v_W.norm() : kNaN);
    dist.push_back(m.chosen_site_W.allFinite()
                       ? (row.truth.p_W.head<2>() - m.chosen_site_W.head<2>()).norm()
                       : kNaN);
    err.push_back(aligned ? (m.estimate.p_W - row.truth.p_W).norm() : kNaN);
    sigma.push_back(aligned ? m.estimate.sigma_p_W.norm() : kNaN);
    charge.push_back(100.0 * row.state_of_charge);
  }
  const double end = std::max(t.empty() ? 1.0 : t.back(), episode.observation().end_time);
  std::string c =
      page::Datablock("series", {t, alt, est_alt, speed, est_speed, dist, err, sigma, charge});
  // the states as bands behind every panel
  std::string bands;
  int id = 1;
  for (const StateSpan& s : StateSpans(episode.onboard().decisions(), end)) {
    bands += "set object " + std::to_string(id++) + " rect from " + N(s.start) + ", graph 0 to " +
             N(s.end) + ", graph 1 behind fc rgb '" + StateColour(s.state) +
             "' fs solid 0.35 noborder\n";
  }
  // the landing signal and the touchdown as vertical lines
  const double trigger = episode.stats().trigger_time;
  const double touchdown = episode.observation().touchdown_time;
  std::string marks;
  if (std::isfinite(trigger))
    marks += "set arrow 1 from " + N(trigger) + ", graph 0 to " + N(trigger) +
             ", graph 1 nohead front lc rgb '#9467bd' lw 1.5 dt 2\n";
  if (std::isfinite(touchdown))
    marks += "set arrow 2 from " + N(touchdown) + ", graph 0 to " + N(touchdown) +
             ", graph 1 nohead front lc rgb '#000000' lw 1.5 dt 3\n";

  struct Panel {
    const char* ylabel;
    std::vector<const std::vector<double>*> columns;  // what it draws, to tell an empty panel
    std::string plot;
  };
  const std::vector<Panel> panels = {
      {"altitude [m]",
       {&alt, &est_alt},
       "plot $series using 1:2 with lines lt 1 title 'truth', $series using 1:3 with lines lt 2 "
       "dt 2 title 'estimate'"},
      {"speed [m/s]",
       {&speed, &est_speed},
       "plot $series using 1:4 with lines lt 1 title 'truth', $series using 1:5 with lines lt 2 "
       "dt 2 title 'estimate'"},
      {"to chosen site [m]",
       {&dist},
       "plot $series using 1:6 with lines lt 3 title 'horizontal distance to the target'"},
      {"estimate error [m]",
       {&err, &sigma},
       "plot $series using 1:7 with lines lt 4 title '|p_est - p_true|', $series using 1:8 with "
       "lines lt 8 dt 2 title '1-sigma (norm)'"},
      {"battery [%]", {&charge}, "plot $series using 1:9 with lines lt 5 title 'state of charge'"},
  };
  c += "set multiplot layout " + std::to_string(panels.size()) +
       ",1 title 'Time series; bands: the mission state (legend below); dashed: landing signal, "
       "dotted: touchdown'\n";
  c += "set xrange [0:" + N(end) +
       "]\nset lmargin 12\nset rmargin 3\nset key top left opaque "
       "font ',10'\n" +
       bands + marks;
  for (size_t i = 0; i < panels.size(); ++i) {
    const bool last = i + 1 == panels.size();
    c += "unset label 99\nset tmargin " + std::string(i == 0 ? "2.5" : "0.6") + "\nset bmargin " +
         (last ? "3.5" : "0.6") + "\nset ylabel '" + panels[i].ylabel + "'\n" +
         (last ? "set xlabel 't [s]'\nset format x '%g'\n" : "unset xlabel\nset format x ''\n") +
         YRange(panels[i].columns, i == 2 || i == 3) + panels[i].plot + "\n";
  }
  c += "unset multiplot\n";
  return {1000, 860, c};
}

}  // namespace

std::vector<StateSpan> StateSpans(const std::vector<mission::DecisionLogEntry>& decisions,
                                  double end) {
  std::vector<StateSpan> spans;
  StateSpan current{MissionState::kIdle, 0.0, end};
  for (const mission::DecisionLogEntry& d : decisions) {
    if (d.from == d.to) continue;
    current.end = d.t;
    if (current.end > current.start) spans.push_back(current);
    current = {d.to, d.t, end};
  }
  if (end > current.start) spans.push_back(current);
  return spans;
}

std::string StateColour(MissionState state) {
  switch (state) {
    case MissionState::kIdle:
      return "#bdbdbd";
    case MissionState::kAligning:
      return "#d9d9d9";
    case MissionState::kTakeoff:
      return "#9ecae1";
    case MissionState::kSurvey:
      return "#c7e9c0";
    case MissionState::kSelectSite:
      return "#fdd0a2";
    case MissionState::kApproach:
      return "#fdae6b";
    case MissionState::kLanding:
      return "#fcbba1";
    case MissionState::kLanded:
      return "#dadaeb";
    case MissionState::kHoldUnhealthy:
      return "#fb6a4a";
    case MissionState::kReturnToLaunch:
      return "#bcbddc";
    case MissionState::kFailed:
      return "#969696";
  }
  return "#ffffff";
}

EpisodeFigures MakeEpisodeFigures(const Episode& episode) {
  EpisodeFigures out;
  out.figures.push_back(MapFigure(episode, &out.inputs));
  out.figures.push_back(SeriesFigure(episode));
  return out;
}

}  // namespace lander::run
