#include "app/montecarlo/plots.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "app/montecarlo/episode_record.h"
#include "app/montecarlo/plot_axes.h"
#include "app/montecarlo/results_log.h"

namespace lander::montecarlo {
namespace {

constexpr double kSlopeLimitDeg = 15.0;  // the paper's theta_th, drawn on the histogram

void WritePng(const cv::Mat& image, const std::filesystem::path& path) {
  std::vector<uchar> bytes;
  if (!cv::imencode(".png", image, bytes)) throw std::runtime_error("encoding " + path.string());
  WriteFileAtomically(path, std::string(bytes.begin(), bytes.end()));
}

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

std::vector<cv::Scalar> Colours(size_t n) {
  std::vector<cv::Scalar> colours;
  for (size_t i = 0; i < n; ++i) colours.push_back(SeriesColour(static_cast<int>(i)));
  return colours;
}

cv::Mat SlopeHistogram(const Manifest& manifest, const std::vector<nlohmann::json>& records) {
  const std::vector<std::vector<double>> values =
      ValuesByVariant(manifest, records, "landing.slope_deg");
  double top = 2.0 * kSlopeLimitDeg;
  for (const auto& list : values) {
    for (double v : list) top = std::max(top, std::ceil(v));
  }
  const double bin = top > 45.0 ? 2.0 : 1.0;  // deg
  const int bins = static_cast<int>(std::ceil(top / bin));
  std::vector<std::vector<int>> counts(values.size(), std::vector<int>(bins, 0));
  int highest = 1;
  for (size_t s = 0; s < values.size(); ++s) {
    for (double v : values[s]) {
      const int b = std::clamp(static_cast<int>(std::floor(std::max(0.0, v) / bin)), 0, bins - 1);
      highest = std::max(highest, ++counts[s][b]);
    }
  }
  Axes axes({900, 500}, "Terrain slope under the footprint at touchdown",
            "slope at touchdown [deg]", "episodes");
  axes.SetLimits(0.0, bins * bin, 0.0, std::ceil(highest * 1.15));
  axes.DrawFrame();
  const bool single = values.size() == 1;
  for (size_t s = 0; s < values.size(); ++s) {
    for (int b = 0; b < bins; ++b) {
      if (counts[s][b] > 0)
        axes.Bar(b * bin, (b + 1) * bin, counts[s][b], SeriesColour(static_cast<int>(s)), single);
    }
  }
  axes.VerticalLine(kSlopeLimitDeg, cv::Scalar(40, 39, 214), "15 deg limit");
  if (!single) axes.Legend(Names(manifest), Colours(values.size()));
  return axes.image();
}

cv::Mat ErrorCdf(const Manifest& manifest, const std::vector<nlohmann::json>& records) {
  std::vector<std::vector<double>> values =
      ValuesByVariant(manifest, records, "landing.touchdown_error_m");
  double right = 0.5;
  for (auto& list : values) {
    std::sort(list.begin(), list.end());
    if (!list.empty()) right = std::max(right, list.back() * 1.05);
  }
  Axes axes({900, 500}, "Touchdown error: distance from the chosen site", "touchdown error [m]",
            "share of episodes");
  axes.SetLimits(0.0, right, 0.0, 1.0);
  axes.DrawFrame();
  for (size_t s = 0; s < values.size(); ++s) {
    const std::vector<double>& list = values[s];
    if (list.empty()) continue;
    std::vector<double> xs = {0.0}, ys = {0.0};
    for (size_t i = 0; i < list.size(); ++i) {
      xs.push_back(list[i]);
      ys.push_back(static_cast<double>(i) / list.size());
      xs.push_back(list[i]);
      ys.push_back(static_cast<double>(i + 1) / list.size());
    }
    xs.push_back(right);
    ys.push_back(1.0);
    axes.Polyline(xs, ys, SeriesColour(static_cast<int>(s)));
  }
  axes.Legend(Names(manifest), Colours(values.size()));
  return axes.image();
}

cv::Mat SuccessPlot(const Manifest& manifest, const nlohmann::json& summary) {
  const bool sweep = manifest.axis_kind == "sweep";
  std::vector<double> xs, rates, los, his;
  std::vector<std::string> categories;
  for (size_t i = 0; i < manifest.variants.size(); ++i) {
    const nlohmann::json& success = summary["variants"][i]["success"];
    xs.push_back(sweep ? *manifest.variants[i].value : static_cast<double>(i));
    const double rate = NumberAt(success, "rate");
    rates.push_back(rate);
    los.push_back(success["wilson95"][0].get<double>());
    his.push_back(success["wilson95"][1].get<double>());
    const std::string& name = manifest.variants[i].name;
    categories.push_back(name.substr(name.find('=') + 1));
  }
  const std::string title = sweep ? "Success rate against " + manifest.axis_path
                                  : "Success rate per variant of " + manifest.axis_path;
  Axes axes({900, 500}, title + " (Wilson 95% intervals)", manifest.axis_path, "success rate");
  const auto [lo, hi] = std::minmax_element(xs.begin(), xs.end());
  const double pad = sweep ? 0.08 * (*hi - *lo) : 0.5;
  axes.SetLimits(*lo - pad, *hi + pad, 0.0, 1.0);
  axes.DrawFrame(sweep ? std::vector<std::string>{} : categories);
  const cv::Scalar colour = SeriesColour(0);
  if (sweep) {
    std::vector<double> fx, fy;
    for (size_t i = 0; i < xs.size(); ++i) {
      if (std::isfinite(rates[i])) {
        fx.push_back(xs[i]);
        fy.push_back(rates[i]);
      }
    }
    axes.Polyline(fx, fy, colour, 1);
  }
  for (size_t i = 0; i < xs.size(); ++i) {
    axes.ErrorBar(xs[i], los[i], his[i], colour);
    if (std::isfinite(rates[i])) axes.Dot(xs[i], rates[i], colour);
  }
  return axes.image();
}

// series colours without the green of safe cells
cv::Scalar MapColour(int variant) { return SeriesColour(variant >= 2 ? variant + 1 : variant); }

cv::Mat TouchdownMap(const Manifest& manifest, const std::vector<nlohmann::json>& records,
                     const SafetyBackdrop& backdrop, int* shown) {
  const worlds::MapFrame& f = backdrop.frame;
  const double x_lo = f.x_min, x_hi = f.x_min + f.cols * f.cell;
  const double y_hi = f.y_max, y_lo = f.y_max - f.rows * f.cell;
  // safe cells green, unsafe grey, both shaded by height so the rubble reads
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
  const int side = 760;
  const double aspect = (y_hi - y_lo) / (x_hi - x_lo);
  Axes axes({side + 120, static_cast<int>(side * aspect) + 125},
            "Touchdown points over the ground-truth safety map", "x (east) [m]", "y (north) [m]");
  axes.SetLimits(x_lo, x_hi, y_lo, y_hi);
  axes.Picture(picture, x_lo, x_hi, y_lo, y_hi);
  axes.DrawFrame();
  *shown = 0;
  for (const nlohmann::json& r : records) {
    const std::optional<EpisodeKey> key = RecordKey(manifest, r);
    const std::optional<Eigen::Vector2d> p = TouchdownXY(r);
    if (!key || !p || (backdrop.seeds && !backdrop.seeds->count(key->seed))) continue;
    // one variant: blue dots, red crosses; several: the variant's colour (never the map's green)
    const bool single = manifest.variants.size() == 1;
    const cv::Scalar colour = single ? SeriesColour(Succeeded(r) ? 0 : 3) : MapColour(key->variant);
    if (Succeeded(r)) {
      axes.Dot(p->x(), p->y(), colour, 5);
    } else {
      axes.Cross(p->x(), p->y(), colour, 6);
    }
    ++*shown;
  }
  if (manifest.variants.size() > 1) {
    std::vector<cv::Scalar> colours;
    for (size_t i = 0; i < manifest.variants.size(); ++i)
      colours.push_back(MapColour(static_cast<int>(i)));
    axes.Legend(Names(manifest), colours);
  }
  return axes.image();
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
  WritePng(SlopeHistogram(manifest, records), out / "slope_hist.png");
  files.push_back({"slope_hist.png", "Slope at touchdown",
                   "Plane-fit slope of the ground-truth surface under the footprint, episodes that "
                   "touched down; the dashed line is the 15 deg limit."});
  WritePng(ErrorCdf(manifest, records), out / "touchdown_error_cdf.png");
  files.push_back({"touchdown_error_cdf.png", "Touchdown error",
                   "Empirical CDF of the distance between touchdown and the chosen site."});
  if (manifest.variants.size() > 1) {
    WritePng(SuccessPlot(manifest, summary), out / "success_rate.png");
    files.push_back({"success_rate.png", "Success rate",
                     manifest.axis_kind == "sweep"
                         ? "Success rate against the swept value, with Wilson 95% intervals."
                         : "Success rate of each compared variant on the same seeds, with Wilson "
                           "95% intervals."});
  }
  if (backdrop && !backdrop->safe.empty()) {
    int shown = 0;
    WritePng(TouchdownMap(manifest, records, *backdrop, &shown), out / "touchdown_map.png");
    files.push_back({"touchdown_map.png", "Touchdown points",
                     backdrop->caption +
                         ": green cells are safe by ground truth. Dots mark successful "
                         "landings, crosses failed ones (" +
                         std::to_string(shown) + " episodes shown" +
                         (backdrop->seeds ? ", those whose seed flew this world" : "") + ")."});
  }
  return files;
}

}  // namespace lander::montecarlo
