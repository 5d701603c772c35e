#include "app/montecarlo/report_html.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "app/montecarlo/check_report.h"
#include "app/montecarlo/summary.h"
#include "app/page/html.h"

namespace lander::montecarlo {
namespace {

using page::Escape;

std::string Percent(const nlohmann::json& rate) {
  if (!rate.is_number()) return "–";
  return FormatNumber(100.0 * rate.get<double>(), 1) + "%";
}

std::string ReadBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("reading " + path.string());
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

}  // namespace

std::string ReportHtml(const nlohmann::json& summary, const std::vector<PlotFile>& plots,
                       const std::filesystem::path& dir,
                       const std::vector<EpisodePage>& failed_pages) {
  std::ostringstream h;
  const std::string scenario = summary["scenario"].get<std::string>();
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>Monte Carlo: "
    << Escape(scenario) << "</title>\n<style>" << page::StyleSheet() << "</style></head><body>\n";
  h << "<h1>Monte Carlo landing statistics: " << Escape(scenario) << "</h1>\n";
  const uint64_t seed0 = summary["seed0"].get<uint64_t>();
  h << "<p class=\"note\">Seeds " << seed0 << " to " << seed0 + summary["runs"].get<uint64_t>() - 1
    << " per variant. Crashed, hung or killed episodes are errors and count as failures. "
       "Intervals are Wilson 95% score intervals.</p>\n";
  h << "<ul>\n";
  for (const nlohmann::json& v : summary["variants"])
    h << "<li><b>" << Escape(v["name"].get<std::string>()) << "</b>: " << Escape(Headline(v))
      << "</li>\n";
  h << "</ul>\n";
  h << ChecksHtml(summary);  // the gates and the baseline first: what a CI reader looks for

  h << "<h2>Success</h2>\n<table><tr><th class=\"l\">variant</th><th>episodes</th><th>success</th>"
       "<th>Wilson 95%</th><th>errors</th><th>chosen site GT-safe</th></tr>\n";
  for (const nlohmann::json& v : summary["variants"]) {
    const nlohmann::json& s = v["success"];
    h << "<tr><td class=\"l\">" << Escape(v["name"].get<std::string>()) << "</td><td>"
      << s["episodes"].get<int>() << "</td><td class=\"big\">" << Percent(s["rate"]) << "</td><td>"
      << Percent(s["wilson95"][0]) << " – " << Percent(s["wilson95"][1]) << "</td><td>"
      << v["errors"].get<int>() << "</td><td>" << Percent(v["site_gt_safe"]["rate"]) << " ("
      << v["site_gt_safe"]["successes"].get<int>() << "/"
      << v["site_gt_safe"]["episodes"].get<int>() << ")</td></tr>\n";
  }
  h << "</table>\n";

  // the kept failed episodes' own pages beside their reason
  const bool pages = !failed_pages.empty();
  h << "<h2>Failure reasons</h2>\n<table><tr><th class=\"l\">variant</th><th class=\"l\">reason"
       "</th><th>episodes</th>"
    << (pages ? "<th class=\"l\">episode pages</th>" : "") << "</tr>\n";
  for (const nlohmann::json& v : summary["variants"]) {
    const std::string name = v["name"].get<std::string>();
    for (const auto& [reason, count] : v["failure_reasons"].items()) {
      h << "<tr><td class=\"l\">" << Escape(name) << "</td><td class=\"l\">" << Escape(reason)
        << "</td><td>" << count.get<int>() << "</td>";
      if (pages) {
        h << "<td class=\"l\">";
        for (const EpisodePage& e : failed_pages) {
          if (e.variant == name && e.reason == reason)
            h << "<a href=\"" << Escape(e.href) << "\">seed " << e.seed << "</a> ";
        }
        h << "</td>";
      }
      h << "</tr>\n";
    }
  }
  h << "</table>\n";

  if (summary.contains("compare")) {
    h << "<h2>Paired comparison of " << Escape(summary["compare"]["path"].get<std::string>())
      << "</h2>\n<p class=\"note\">Same seeds for every variant; McNemar's exact test on the "
         "discordant pairs.</p>\n<table><tr><th class=\"l\">first</th><th class=\"l\">second</th>"
         "<th>pairs</th><th>both succeed</th><th>only first</th><th>only second</th><th>both "
         "fail</th><th>p (two-sided)</th></tr>\n";
    for (const nlohmann::json& p : summary["compare"]["pairs"])
      h << "<tr><td class=\"l\">" << Escape(p["first"].get<std::string>())
        << "</td><td class=\"l\">" << Escape(p["second"].get<std::string>()) << "</td><td>"
        << p["pairs"].get<int>() << "</td><td>" << p["both_success"].get<int>() << "</td><td>"
        << p["first_only"].get<int>() << "</td><td>" << p["second_only"].get<int>() << "</td><td>"
        << p["both_fail"].get<int>() << "</td><td>" << FormatNumber(p["mcnemar_exact_p"], 4)
        << "</td></tr>\n";
    h << "</table>\n";
  }
  if (summary.contains("sweep")) {
    h << "<h2>Sweep of " << Escape(summary["sweep"]["path"].get<std::string>())
      << "</h2>\n<table><tr><th>value</th><th>episodes</th><th>success</th><th>Wilson 95%</th>"
         "</tr>\n";
    for (const nlohmann::json& p : summary["sweep"]["points"])
      h << "<tr><td>" << FormatNumber(p["value"], 3) << "</td><td>" << p["episodes"].get<int>()
        << "</td><td>" << Percent(p["rate"]) << "</td><td>" << Percent(p["wilson95"][0]) << " – "
        << Percent(p["wilson95"][1]) << "</td></tr>\n";
    h << "</table>\n";
  }

  for (const nlohmann::json& v : summary["variants"]) {
    h << "<h2>Metrics: " << Escape(v["name"].get<std::string>())
      << "</h2>\n<table><tr><th class=\"l\">metric</th><th>n</th><th>median</th><th>p5</th>"
         "<th>p95</th><th>mean</th></tr>\n";
    for (const std::string& metric : SummaryMetrics()) {
      const nlohmann::json& d = v["metrics"][metric];
      h << "<tr><td class=\"l\">" << metric << "</td><td>" << d["n"].get<int>() << "</td><td>"
        << FormatNumber(d["median"], 3) << "</td><td>" << FormatNumber(d["p5"], 3) << "</td><td>"
        << FormatNumber(d["p95"], 3) << "</td><td>" << FormatNumber(d["mean"], 3) << "</td></tr>\n";
    }
    h << "</table>\n";
  }

  for (const PlotFile& plot : plots) {
    h << "<h2>" << Escape(plot.title) << "</h2>\n<figure><img alt=\"" << Escape(plot.title)
      << "\" src=\"" << page::DataUri(page::ImageMime(plot.file), ReadBytes(dir / plot.file))
      << "\"><figcaption>" << Escape(plot.caption) << "</figcaption></figure>\n";
  }

  const nlohmann::json& all = summary["timing"]["all"];
  h << "<h2>Timing</h2>\n<table>\n";
  h << "<tr><td class=\"l\">real-time factor per episode, median</td><td>"
    << FormatNumber(all["rtf"]["median"], 2) << "</td></tr>\n";
  h << "<tr><td class=\"l\">detector ms per frame (median of episode medians)</td><td>"
    << FormatNumber(all["detector_ms_median"]["median"], 1) << "</td></tr>\n";
  h << "<tr><td class=\"l\">episodes per worker-hour</td><td>"
    << FormatNumber(all["episodes_per_worker_hour"], 1) << "</td></tr>\n";
  if (all.contains("session")) {
    const nlohmann::json& s = all["session"];
    h << "<tr><td class=\"l\">last session: jobs, episodes, wall s</td><td>" << s["jobs"].get<int>()
      << ", " << s["episodes"].get<int>() << ", " << FormatNumber(s["wall_s"], 1) << "</td></tr>\n";
    h << "<tr><td class=\"l\">last session: episodes per hour</td><td>"
      << FormatNumber(s["episodes_per_hour"], 1) << "</td></tr>\n";
    h << "<tr><td class=\"l\">last session: aggregate real-time factor</td><td>"
      << FormatNumber(s["aggregate_rtf"], 2) << "</td></tr>\n";
  }
  h << "</table>\n</body></html>\n";
  return h.str();
}

}  // namespace lander::montecarlo
