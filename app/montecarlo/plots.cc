#include "app/montecarlo/plots.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "app/montecarlo/episode_record.h"
#include "app/montecarlo/results_log.h"
#include "app/page/gnuplot.h"
#include "core/number_text.h"

namespace lander::montecarlo {
namespace {

constexpr double kSlopeLimitDeg = 15.0;  // the paper's theta_th, drawn on the histogram

// per variant, the finite values of a metric, in seed order
std::vector<std::vector<double>> ValuesByVariant(const Manifest& manifest,
                                                 const std::vector<nlohmann::json>& records,
                                                 const std::string& path) {
  std::vector<std::map<uint64_t, double>> sorted(manifest.variants.size());
  for (const nlohmann::json& r : records) {
    const std::optional<EpisodeKey> key = RecordKey(manifest, r);
    const double v = NumberAt(r, path);
    if (key && std::isfinite(v)) sorted[key->variant][key->seed] = v;
  }
  std::vector<std::vector<double>> values(sorted.size());
  for (size_t i = 0; i < sorted.size(); ++i) {
    for (const auto& [seed, v] : sorted[i]) values[i].push_back(v);
  }
  return values;
}

std::vector<std::string> Names(const Manifest& manifest) {
  std::vector<std::string> names;
  for (const Variant& v : manifest.variants) names.push_back(v.name);
  return names;
}

page::GnuplotFigure SlopeHistogram(const Manifest& manifest,
                                   const std::vector<nlohmann::json>& records) {
  const std::vector<std::vector<double>> values =
      ValuesByVariant(manifest, records, "landing.slope_deg");
  double top = 2.0 * kSlopeLimitDeg;
  for (const auto& list : values) {
    for (double v : list) top = std::max(top, std::ceil(v));
  }
  const double bin = top > 45.0 ? 2.0 : 1.0;  // deg
  const int bins = static_cast<int>(std::ceil(top / bin));
  std::vector<std::vector<double>> columns(1 + values.size(), std::vector<double>(bins, 0.0));
  double highest = 1.0;
  for (int b = 0; b < bins; ++b) columns[0][b] = (b + 0.5) * bin;
  for (size_t s = 0; s < values.size(); ++s) {
    for (double v : values[s]) {
      const int b = std::clamp(static_cast<int>(std::floor(std::max(0.0, v) / bin)), 0, bins - 1);
      highest = std::max(highest, ++columns[s + 1][b]);
    }
  }
  const bool single = values.size() == 1;
  std::string c = page::Datablock("slope", columns);
  c += "set title 'Terrain slope under the footprint at touchdown'\n"
       "set xlabel 'slope at touchdown [deg]'\nset ylabel 'episodes'\n"
       "set xrange [0:" +
       NumberText(bins * bin) + "]\nset yrange [0:" + NumberText(std::ceil(highest * 1.15)) +
       "]\nset boxwidth " + NumberText(bin * 0.9) + " absolute\n";
  c += "set arrow from " + NumberText(kSlopeLimitDeg) + ", graph 0 to " +
       NumberText(kSlopeLimitDeg) + ", graph 1 nohead dt 2 lw 2 lc rgb '" + page::SeriesColour(3) +
       "'\n" + "set label '15 deg limit' at " + NumberText(kSlopeLimitDeg) +
       ", graph 0.95 offset 0.5,0 left\n";
  c += "plot ";
  for (size_t s = 0; s < values.size(); ++s) {
    c +=
        std::string(s ? ", " : "") + "$slope using 1:" + std::to_string(s + 2) + " with boxes lt " +
        std::to_string(s + 1) +
        (single ? " fs solid 0.65 notitle" : " fs empty title " + page::Quoted(Names(manifest)[s]));
  }
  return {900, 460, c};
}

page::GnuplotFigure ErrorCdf(const Manifest& manifest, const std::vector<nlohmann::json>& records) {
  std::vector<std::vector<double>> values =
      ValuesByVariant(manifest, records, "landing.touchdown_error_m");
  double right = 0.5;
  for (auto& list : values) {
    std::sort(list.begin(), list.end());
    if (!list.empty()) right = std::max(right, list.back() * 1.05);
  }
  std::string c;
  std::string plot;
  for (size_t s = 0; s < values.size(); ++s) {
    const std::vector<double>& list = values[s];
    if (list.empty()) continue;
    // the empirical CDF as steps: 0 at the origin, i/n from the i-th value on, 1 to the right
    std::vector<double> xs = {0.0}, ys = {0.0};
    for (size_t i = 0; i < list.size(); ++i) {
      xs.push_back(list[i]);
      ys.push_back(static_cast<double>(i + 1) / list.size());
    }
    xs.push_back(right);
    ys.push_back(1.0);
    const std::string name = "cdf" + std::to_string(s);
    c += page::Datablock(name, {xs, ys});
    plot += std::string(plot.empty() ? "plot " : ", ") + "$" + name + " using 1:2 with steps lt " +
            std::to_string(s + 1) + " title " + page::Quoted(Names(manifest)[s]);
  }
  c += "set title 'Touchdown error: distance from the chosen site'\n"
       "set xlabel 'touchdown error [m]'\nset ylabel 'share of episodes'\n"
       "set key bottom right\nset xrange [0:" +
       NumberText(right) + "]\nset yrange [0:1.05]\n";
  // no episode touched down: an empty frame says so rather than no figure
  c += plot.empty() ? "set label 'no touchdowns' at graph 0.5, graph 0.5 center\n"
                      "plot 2 notitle lc rgb '#ffffff'\n"
                    : plot + "\n";
  return {900, 460, c};
}

page::GnuplotFigure SuccessPlot(const Manifest& manifest, const nlohmann::json& summary) {
  const bool sweep = manifest.axis_kind == "sweep";
  std::vector<double> xs, rates, los, his;
  std::string tics;
  for (size_t i = 0; i < manifest.variants.size(); ++i) {
    const nlohmann::json& success = summary["variants"][i]["success"];
    xs.push_back(sweep ? *manifest.variants[i].value : static_cast<double>(i));
    rates.push_back(NumberAt(success, "rate"));
    los.push_back(success["wilson95"][0].get<double>());
    his.push_back(success["wilson95"][1].get<double>());
    const std::string& name = manifest.variants[i].name;
    tics += std::string(tics.empty() ? "" : ", ") + page::Quoted(name.substr(name.find('=') + 1)) +
            " " + std::to_string(i);
  }
  const std::string title = sweep ? "Success rate against " + manifest.axis_path
                                  : "Success rate per variant of " + manifest.axis_path;
  const auto [lo, hi] = std::minmax_element(xs.begin(), xs.end());
  const double pad = sweep ? 0.08 * std::max(*hi - *lo, 1e-9) : 0.5;
  std::string c = page::Datablock("rate", {xs, rates, los, his});
  c += "set title " + page::Quoted(title + " (Wilson 95% intervals)") + "\nset xlabel " +
       page::Quoted(manifest.axis_path) +
       "\nset ylabel 'success rate'\nunset key\nset yrange [0:1]\nset xrange [" +
       NumberText(*lo - pad) + ":" + NumberText(*hi + pad) + "]\n";
  if (!sweep) c += "set xtics (" + tics + ")\n";
  c += "plot $rate using 1:2:3:4 with yerrorbars lt 1 ps 1.2 notitle";
  if (sweep) c += ", $rate using 1:2 with lines lt 1 lw 1 notitle";
  return {900, 460, c};
}

// series colours without the green of safe cells
std::string MapColour(int variant) {
  return page::SeriesColour(variant >= 2 ? variant + 1 : variant);
}

// the safety map as a picture: safe cells green, unsafe grey, both shaded by height so the
// rubble reads; north up
cv::Mat BackdropPicture(const SafetyBackdrop& backdrop) {
  double h_lo = 0.0, h_hi = 1.0;
  if (!backdrop.height.empty()) {
    const cv::Mat valid = backdrop.height == backdrop.height;  // NaN is unequal to itself
    cv::minMaxIdx(backdrop.height, &h_lo, &h_hi, nullptr, nullptr, valid);
  }
  cv::Mat picture(backdrop.safe.size(), CV_8UC3);
  for (int r = 0; r < picture.rows; ++r) {
    for (int c = 0; c < picture.cols; ++c) {
      double shade = 0.8;
      if (!backdrop.height.empty()) {
        const float h = backdrop.height.at<float>(r, c);
        shade = std::isfinite(h) && h_hi > h_lo ? 0.55 + 0.45 * (h - h_lo) / (h_hi - h_lo) : 0.3;
      }
      const bool safe = backdrop.safe.at<uchar>(r, c) != 0;
      const cv::Vec3d base = safe ? cv::Vec3d(120, 210, 120) : cv::Vec3d(200, 200, 200);
      picture.at<cv::Vec3b>(r, c) = cv::Vec3b(cv::saturate_cast<uchar>(base[0] * shade),
                                              cv::saturate_cast<uchar>(base[1] * shade),
                                              cv::saturate_cast<uchar>(base[2] * shade));
    }
  }
  return picture;
}

page::GnuplotFigure TouchdownMap(const Manifest& manifest,
                                 const std::vector<nlohmann::json>& records,
                                 const SafetyBackdrop& backdrop, int* shown) {
  const worlds::MapFrame& f = backdrop.frame;
  const double x_lo = f.x_min, x_hi = f.x_min + f.cols * f.cell;
  const double y_hi = f.y_max, y_lo = f.y_max - f.rows * f.cell;
  const bool single = manifest.variants.size() == 1;
  // per variant (one: successes and failures) the touchdown points
  const size_t groups = single ? 2 : manifest.variants.size();
  std::vector<std::vector<double>> gx(groups), gy(groups);
  *shown = 0;
  for (const nlohmann::json& r : records) {
    const std::optional<EpisodeKey> key = RecordKey(manifest, r);
    const std::optional<Eigen::Vector2d> p = TouchdownXY(r);
    if (!key || !p || (backdrop.seeds && !backdrop.seeds->count(key->seed))) continue;
    const size_t g = single ? (Succeeded(r) ? 0 : 1) : static_cast<size_t>(key->variant);
    gx[g].push_back(p->x());
    gy[g].push_back(p->y());
    ++*shown;
  }
  std::string c;
  for (size_t g = 0; g < groups; ++g)
    c += page::Datablock("td" + std::to_string(g), {gx[g], gy[g]});
  c += "set title 'Touchdown points over the ground-truth safety map'\n"
       "set xlabel 'x (east) [m]'\nset ylabel 'y (north) [m]'\nset size ratio -1\n"
       "set key outside right top\nset xrange [" +
       NumberText(x_lo) + ":" + NumberText(x_hi) + "]\nset yrange [" + NumberText(y_lo) + ":" +
       NumberText(y_hi) + "]\nset grid front\n";
  c += "plot 'backdrop.png' binary filetype=png origin=(" + NumberText(x_lo + 0.5 * f.cell) + "," +
       NumberText(y_lo + 0.5 * f.cell) + ") dx=" + NumberText(f.cell) +
       " dy=" + NumberText(f.cell) + " with rgbimage notitle";
  for (size_t g = 0; g < groups; ++g) {
    const std::string data = ", $td" + std::to_string(g) + " using 1:2 with points ";
    if (single) {
      // successes as blue dots, failures as red crosses
      c += data + (g == 0
                       ? "pt 7 ps 1.1 lc rgb '" + page::SeriesColour(0) + "' title 'success'"
                       : "pt 2 ps 1.3 lw 2 lc rgb '" + page::SeriesColour(3) + "' title 'failure'");
    } else {
      c += data + "pt 7 ps 1.1 lc rgb '" + MapColour(static_cast<int>(g)) + "' title " +
           page::Quoted(Names(manifest)[g]);
    }
  }
  const int side = 760;
  const double aspect = (y_hi - y_lo) / (x_hi - x_lo);
  return {side + 260, static_cast<int>(side * aspect) + 110, c};
}

std::string PngBytes(const cv::Mat& image) {
  std::vector<uchar> bytes;
  if (!cv::imencode(".png", image, bytes)) throw std::runtime_error("encoding the backdrop");
  return std::string(bytes.begin(), bytes.end());
}

}  // namespace

std::optional<Eigen::Vector2d> TouchdownXY(const nlohmann::json& record) {
  if (!record.contains("landing") || !record["landing"].is_object()) return std::nullopt;
  const nlohmann::json& landing = record["landing"];
  for (const char* name : {"touchdown_W", "touchdown_p_W"}) {
    const auto p = landing.find(name);
    if (p != landing.end() && p->is_array() && p->size() >= 2 && (*p)[0].is_number() &&
        (*p)[1].is_number())
      return Eigen::Vector2d((*p)[0].get<double>(), (*p)[1].get<double>());
  }
  const double x = NumberAt(landing, "touchdown_x_m"), y = NumberAt(landing, "touchdown_y_m");
  if (std::isfinite(x) && std::isfinite(y)) return Eigen::Vector2d(x, y);
  return std::nullopt;
}

std::vector<PlotFile> WritePlots(const Manifest& manifest,
                                 const std::vector<nlohmann::json>& records,
                                 const nlohmann::json& summary,
                                 const std::optional<SafetyBackdrop>& backdrop,
                                 const std::filesystem::path& out) {
  std::vector<PlotFile> files;
  std::vector<page::GnuplotFigure> figures;
  std::vector<page::GnuplotInput> inputs;
  figures.push_back(SlopeHistogram(manifest, records));
  files.push_back({"slope_hist.svg", "Slope at touchdown",
                   "Plane-fit slope of the ground-truth surface under the footprint, episodes that "
                   "touched down; the dashed line is the 15 deg limit."});
  figures.push_back(ErrorCdf(manifest, records));
  files.push_back({"touchdown_error_cdf.svg", "Touchdown error",
                   "Empirical CDF of the distance between touchdown and the chosen site."});
  if (manifest.variants.size() > 1) {
    figures.push_back(SuccessPlot(manifest, summary));
    files.push_back({"success_rate.svg", "Success rate",
                     manifest.axis_kind == "sweep"
                         ? "Success rate against the swept value, with Wilson 95% intervals."
                         : "Success rate of each compared variant on the same seeds, with Wilson "
                           "95% intervals."});
  }
  if (backdrop && !backdrop->safe.empty()) {
    int shown = 0;
    figures.push_back(TouchdownMap(manifest, records, *backdrop, &shown));
    inputs.push_back({"backdrop.png", PngBytes(BackdropPicture(*backdrop))});
    files.push_back({"touchdown_map.svg", "Touchdown points",
                     backdrop->caption +
                         ": green cells are safe by ground truth. Dots mark successful "
                         "landings, crosses failed ones (" +
                         std::to_string(shown) + " episodes shown" +
                         (backdrop->seeds ? ", those whose seed flew this world" : "") + ")."});
  }
  const std::vector<std::string> svgs = page::RenderSvg(figures, inputs);
  for (size_t i = 0; i < files.size(); ++i) WriteFileAtomically(out / files[i].file, svgs[i]);
  return files;
}

}  // namespace lander::montecarlo
