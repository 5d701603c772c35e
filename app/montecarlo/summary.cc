#include "app/montecarlo/summary.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "app/montecarlo/check_report.h"
#include "app/montecarlo/episode_record.h"
#include "app/montecarlo/statistics.h"

namespace lander::montecarlo {
namespace {

nlohmann::json ToJson(const Distribution& d) {
  return {{"n", d.n}, {"mean", d.mean}, {"median", d.median}, {"p5", d.p5}, {"p95", d.p95}};
}

nlohmann::json RateJson(int successes, int n) {
  const Interval ci = WilsonInterval(successes, n);
  return {{"successes", successes},
          {"episodes", n},
          {"rate", n > 0 ? static_cast<double>(successes) / n : std::nan("")},
          {"wilson95", {ci.lo, ci.hi}}};
}

std::vector<double> Values(const std::vector<const nlohmann::json*>& records,
                           const std::string& path) {
  std::vector<double> values;
  for (const nlohmann::json* r : records) values.push_back(NumberAt(*r, path));
  return values;
}

double Sum(const std::vector<double>& values) {
  double sum = 0.0;
  for (double v : values) {
    if (std::isfinite(v)) sum += v;
  }
  return sum;
}

nlohmann::json TimingJson(const std::vector<const nlohmann::json*>& records) {
  return {{"episodes", records.size()},
          {"sim_s_total", Sum(Values(records, "timing.sim_s"))},
          {"episode_wall_s_total", Sum(Values(records, "timing.episode_wall_s"))},
          {"rtf", ToJson(Describe(Values(records, "timing.rtf")))},
          {"detector_ms_median", ToJson(Describe(Values(records, "timing.detector_ms_median")))}};
}

std::string Percent(const nlohmann::json& rate) {
  if (!rate.is_number()) return "–";
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f%%", 100.0 * rate.get<double>());
  return text;
}

std::string RateCell(const nlohmann::json& rate) {
  return Percent(rate["rate"]) + " (" + std::to_string(rate["successes"].get<int>()) + "/" +
         std::to_string(rate["episodes"].get<int>()) + ")";
}

std::string IntervalCell(const nlohmann::json& rate) {
  return Percent(rate["wilson95"][0]) + " – " + Percent(rate["wilson95"][1]);
}

}  // namespace

const std::vector<std::string>& SummaryMetrics() {
  static const std::vector<std::string> metrics = {"landing.slope_deg",
                                                   "landing.roughness_m",
                                                   "landing.protrusion_m",
                                                   "landing.tilt_deg",
                                                   "landing.impact_speed_mps",
                                                   "landing.max_bounce_m",
                                                   "landing.touchdown_error_m",
                                                   "mission.time_to_land_s",
                                                   "mission.energy_wh",
                                                   "detection.precision",
                                                   "detection.recall",
                                                   "estimation.rmse_m",
                                                   "estimation.initial_error_m",
                                                   "estimation.initial_yaw_error_deg",
                                                   "autopilot.attitude_error_deg.rms",
                                                   "physics.peak_contacts"};
  return metrics;
}

std::string FormatNumber(const nlohmann::json& value, int decimals) {
  if (!value.is_number() || !std::isfinite(value.get<double>())) return "–";
  char text[48];
  std::snprintf(text, sizeof(text), "%.*f", decimals, value.get<double>());
  return text;
}

nlohmann::json Summarize(const Manifest& manifest, const std::vector<nlohmann::json>& records,
                         const std::optional<SessionTiming>& session) {
  // records by variant, each sorted by seed
  std::vector<std::map<uint64_t, const nlohmann::json*>> by_variant(manifest.variants.size());
  for (const nlohmann::json& record : records) {
    const std::optional<EpisodeKey> key = RecordKey(manifest, record);
    if (key) by_variant[key->variant][key->seed] = &record;
  }

  nlohmann::json summary;
  summary["scenario"] = manifest.scenario;
  summary["seed0"] = manifest.seed0;
  summary["runs"] = manifest.runs;
  summary["sets"] = manifest.sets;
  summary["variants"] = nlohmann::json::array();
  nlohmann::json timing;
  timing["variants"] = nlohmann::json::array();
  std::vector<const nlohmann::json*> everything;

  for (size_t v = 0; v < manifest.variants.size(); ++v) {
    std::vector<const nlohmann::json*> list;
    for (const auto& [seed, record] : by_variant[v]) list.push_back(record);
    everything.insert(everything.end(), list.begin(), list.end());
    int successes = 0, errors = 0, site_safe = 0, site_known = 0;
    std::map<std::string, int> reasons, triggers;
    for (const nlohmann::json* r : list) {
      successes += Succeeded(*r);
      errors += IsError(*r);
      ++reasons[StringAt(*r, "failure_reason", Succeeded(*r) ? "none" : "unknown")];
      if (!IsError(*r)) ++triggers[StringAt(*r, "mission.trigger", "unknown")];
      const nlohmann::json& landing = r->contains("landing") ? (*r)["landing"] : nlohmann::json();
      if (landing.is_object() && landing.contains("site_gt_safe") &&
          landing["site_gt_safe"].is_boolean()) {
        ++site_known;
        site_safe += landing["site_gt_safe"].get<bool>();
      }
    }
    nlohmann::json metrics;
    for (const std::string& metric : SummaryMetrics())
      metrics[metric] = ToJson(Describe(Values(list, metric)));
    const Variant& variant = manifest.variants[v];
    nlohmann::json entry = {{"name", variant.name},
                            {"sets", variant.sets},
                            {"success", RateJson(successes, static_cast<int>(list.size()))},
                            {"errors", errors},
                            {"failure_reasons", reasons},
                            {"triggers", triggers},
                            {"site_gt_safe", RateJson(site_safe, site_known)},
                            {"metrics", metrics}};
    if (variant.value) entry["value"] = *variant.value;
    summary["variants"].push_back(entry);
    nlohmann::json variant_timing = TimingJson(list);
    variant_timing["name"] = variant.name;
    timing["variants"].push_back(variant_timing);
  }

  if (manifest.axis_kind == "compare") {
    nlohmann::json pairs = nlohmann::json::array();
    for (size_t v = 1; v < manifest.variants.size(); ++v) {
      int both = 0, first_only = 0, second_only = 0, neither = 0;
      for (const auto& [seed, first] : by_variant[0]) {
        const auto second = by_variant[v].find(seed);
        if (second == by_variant[v].end()) continue;
        const bool a = Succeeded(*first), b = Succeeded(*second->second);
        both += a && b;
        first_only += a && !b;
        second_only += !a && b;
        neither += !a && !b;
      }
      pairs.push_back({{"first", manifest.variants[0].name},
                       {"second", manifest.variants[v].name},
                       {"pairs", both + first_only + second_only + neither},
                       {"both_success", both},
                       {"first_only", first_only},
                       {"second_only", second_only},
                       {"both_fail", neither},
                       {"mcnemar_exact_p", McNemarExactP(first_only, second_only)}});
    }
    summary["compare"] = {{"path", manifest.axis_path}, {"pairs", pairs}};
  }
  if (manifest.axis_kind == "sweep") {
    nlohmann::json points = nlohmann::json::array();
    for (const nlohmann::json& entry : summary["variants"]) {
      nlohmann::json point = entry["success"];
      point["value"] = entry["value"];
      points.push_back(point);
    }
    summary["sweep"] = {{"path", manifest.axis_path}, {"points", points}};
  }

  nlohmann::json all = TimingJson(everything);
  if (session) {
    const double hours = session->wall_s / 3600.0;
    all["session"] = {
        {"jobs", session->jobs},
        {"wall_s", session->wall_s},
        {"episodes", session->episodes},
        {"sim_s", session->sim_s},
        {"episodes_per_hour", hours > 0 ? session->episodes / hours : std::nan("")},
        // simulated seconds per wall-clock second, all workers together
        {"aggregate_rtf", session->wall_s > 0 ? session->sim_s / session->wall_s : std::nan("")}};
  }
  // one worker's pace, from the episodes' own clocks (known after a merge too)
  const double wall = all["episode_wall_s_total"].get<double>();
  all["episodes_per_worker_hour"] = wall > 0 ? 3600.0 * everything.size() / wall : std::nan("");
  timing["all"] = all;
  summary["timing"] = timing;
  return summary;
}

std::string Headline(const nlohmann::json& v) {
  const nlohmann::json& s = v["success"];
  return Percent(s["rate"]) + " success over " + std::to_string(s["episodes"].get<int>()) +
         " seeded episodes (95% CI " + FormatNumber(100.0 * s["wilson95"][0].get<double>(), 1) +
         "-" + Percent(s["wilson95"][1]) + "), median slope at touchdown " +
         FormatNumber(v["metrics"]["landing.slope_deg"]["median"], 1) + " deg";
}

std::string SummaryMarkdown(const nlohmann::json& summary) {
  std::ostringstream md;
  md << "# Monte Carlo summary: " << summary["scenario"].get<std::string>() << "\n\n";
  md << "Seeds " << summary["seed0"].get<uint64_t>() << " to "
     << summary["seed0"].get<uint64_t>() + summary["runs"].get<uint64_t>() - 1
     << " per variant. Errors (crashed, hung or killed episodes) count as failures.\n\n";
  for (const nlohmann::json& v : summary["variants"])
    md << "- **" << v["name"].get<std::string>() << "**: " << Headline(v) << "\n";
  md << ChecksMarkdown(summary) << "\n";

  md << "## Success\n\n| variant | episodes | success | Wilson 95% | errors | site GT-safe |\n"
        "|---|---:|---:|---|---:|---:|\n";
  for (const nlohmann::json& v : summary["variants"]) {
    md << "| " << v["name"].get<std::string>() << " | " << v["success"]["episodes"].get<int>()
       << " | " << RateCell(v["success"]) << " | " << IntervalCell(v["success"]) << " | "
       << v["errors"].get<int>() << " | " << RateCell(v["site_gt_safe"]) << " |\n";
  }

  md << "\n## Failure reasons\n\n| variant | reason | episodes |\n|---|---|---:|\n";
  for (const nlohmann::json& v : summary["variants"]) {
    for (const auto& [reason, count] : v["failure_reasons"].items())
      md << "| " << v["name"].get<std::string>() << " | " << reason << " | " << count.get<int>()
         << " |\n";
  }

  for (const nlohmann::json& v : summary["variants"]) {
    md << "\n## Metrics: " << v["name"].get<std::string>()
       << "\n\n| metric | n | median | p5 | p95 | mean |\n|---|---:|---:|---:|---:|---:|\n";
    for (const std::string& metric : SummaryMetrics()) {
      const nlohmann::json& d = v["metrics"][metric];
      md << "| " << metric << " | " << d["n"].get<int>() << " | " << FormatNumber(d["median"], 3)
         << " | " << FormatNumber(d["p5"], 3) << " | " << FormatNumber(d["p95"], 3) << " | "
         << FormatNumber(d["mean"], 3) << " |\n";
    }
  }

  if (summary.contains("compare")) {
    md << "\n## Paired comparison on " << summary["compare"]["path"].get<std::string>()
       << " (McNemar exact test)\n\n| first | second | pairs | both succeed | only first | only "
          "second | both fail | p |\n|---|---|---:|---:|---:|---:|---:|---:|\n";
    for (const nlohmann::json& p : summary["compare"]["pairs"]) {
      md << "| " << p["first"].get<std::string>() << " | " << p["second"].get<std::string>()
         << " | " << p["pairs"].get<int>() << " | " << p["both_success"].get<int>() << " | "
         << p["first_only"].get<int>() << " | " << p["second_only"].get<int>() << " | "
         << p["both_fail"].get<int>() << " | " << FormatNumber(p["mcnemar_exact_p"], 4) << " |\n";
    }
  }
  if (summary.contains("sweep")) {
    md << "\n## Sweep of " << summary["sweep"]["path"].get<std::string>()
       << "\n\n| value | success | Wilson 95% |\n|---:|---:|---|\n";
    for (const nlohmann::json& p : summary["sweep"]["points"])
      md << "| " << FormatNumber(p["value"], 3) << " | " << RateCell(p) << " | " << IntervalCell(p)
         << " |\n";
  }

  const nlohmann::json& all = summary["timing"]["all"];
  md << "\n## Timing\n\n| | value |\n|---|---:|\n";
  md << "| real-time factor per episode, median | " << FormatNumber(all["rtf"]["median"], 2)
     << " |\n";
  md << "| detector ms per frame, median of episode medians | "
     << FormatNumber(all["detector_ms_median"]["median"], 1) << " |\n";
  md << "| simulated s, all episodes | " << FormatNumber(all["sim_s_total"], 1) << " |\n";
  md << "| episodes per worker-hour | " << FormatNumber(all["episodes_per_worker_hour"], 1)
     << " |\n";
  if (all.contains("session")) {
    const nlohmann::json& s = all["session"];
    md << "| this session: jobs / episodes / wall s | " << s["jobs"].get<int>() << " / "
       << s["episodes"].get<int>() << " / " << FormatNumber(s["wall_s"], 1) << " |\n";
    md << "| this session: episodes per hour | " << FormatNumber(s["episodes_per_hour"], 1)
       << " |\n";
    md << "| this session: aggregate real-time factor | " << FormatNumber(s["aggregate_rtf"], 2)
       << " |\n";
  }
  return md.str();
}

}  // namespace lander::montecarlo
