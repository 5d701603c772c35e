#include "app/montecarlo/check_report.h"

#include <sstream>

#include "app/montecarlo/summary.h"

namespace lander::montecarlo {
namespace {

// the newly failing seeds listed on the console before "and N more"
constexpr size_t kListedSeeds = 20;

std::string Escape(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '&') {
      out += "&amp;";
    } else if (ch == '<') {
      out += "&lt;";
    } else if (ch == '>') {
      out += "&gt;";
    } else if (ch == '"') {
      out += "&quot;";
    } else {
      out += ch;
    }
  }
  return out;
}

std::string Str(const nlohmann::json& j, const char* key) { return j[key].get<std::string>(); }
int Int(const nlohmann::json& j, const char* key) { return j[key].get<int>(); }

// "seed 4: crash (body touched the world)"
std::string FailureText(const nlohmann::json& f) {
  std::string text =
      "seed " + std::to_string(f["seed"].get<uint64_t>()) + ": " + Str(f, "failure_reason");
  if (!Str(f, "detail").empty()) text += " (" + Str(f, "detail") + ")";
  return text;
}

std::string GateName(const nlohmann::json& result, bool several_variants) {
  std::string name = Str(result, "expression");
  if (several_variants) name += " [" + Str(result, "variant") + "]";
  return name;
}

bool SeveralVariants(const nlohmann::json& summary) { return summary["variants"].size() > 1; }

}  // namespace

std::string BaselineLines(const nlohmann::json& summary, const std::string& prefix) {
  if (!summary.contains("baseline")) return "";
  std::ostringstream out;
  const nlohmann::json& b = summary["baseline"];
  for (const nlohmann::json& v : b["variants"]) {
    out << prefix << ": paired with the baseline " << Str(b, "dir") << " (" << Str(v, "name")
        << "): " << Int(v, "pairs") << " pairs: both succeed " << Int(v, "both_success")
        << ", only baseline " << Int(v, "baseline_only") << ", only now " << Int(v, "now_only")
        << ", both fail " << Int(v, "both_fail")
        << "; McNemar exact p = " << FormatNumber(v["mcnemar_exact_p"], 4);
    if (Int(v, "unpaired") > 0) out << "; " << Int(v, "unpaired") << " seeds not in the baseline";
    out << "\n";
    const nlohmann::json& newly = v["newly_failing"];
    for (size_t i = 0; i < newly.size() && i < kListedSeeds; ++i)
      out << prefix << ":   newly failing " << FailureText(newly[i]) << "\n";
    if (newly.size() > kListedSeeds)
      out << prefix << ":   ... and " << newly.size() - kListedSeeds
          << " more newly failing seeds (summary.json baseline)\n";
  }
  return out.str();
}

std::string GateLines(const nlohmann::json& summary, const std::string& prefix) {
  if (!summary.contains("gates")) return "";
  std::ostringstream out;
  const nlohmann::json& gates = summary["gates"];
  for (const nlohmann::json& r : gates["results"])
    out << prefix << ": gate " << GateName(r, SeveralVariants(summary)) << ": measured "
        << Str(r, "measured_text") << ": " << (r["pass"].get<bool>() ? "PASS" : "FAIL") << "\n";
  const size_t total = gates["results"].size();
  if (gates["pass"].get<bool>()) {
    out << prefix << ": all " << total << " gates hold\n";
  } else {
    out << prefix << ": " << Int(gates, "failed") << " of " << total
        << " gates FAIL (exit status 3)\n";
  }
  return out.str();
}

std::string ChecksMarkdown(const nlohmann::json& summary) {
  std::ostringstream md;
  if (summary.contains("gates")) {
    const nlohmann::json& gates = summary["gates"];
    md << "\n## Gates: " << (gates["pass"].get<bool>() ? "all hold" : "FAILED")
       << "\n\n| gate | variant | measured | verdict |\n|---|---|---:|---|\n";
    for (const nlohmann::json& r : gates["results"])
      md << "| `" << Str(r, "expression") << "` | " << Str(r, "variant") << " | "
         << Str(r, "measured_text") << " | " << (r["pass"].get<bool>() ? "pass" : "**FAIL**")
         << " |\n";
  }
  if (summary.contains("baseline")) {
    const nlohmann::json& b = summary["baseline"];
    md << "\n## Paired with the baseline " << Str(b, "dir")
       << " (McNemar exact test)\n\n| variant | pairs | both succeed | only baseline | only now | "
          "both fail | p | newly failing |\n|---|---:|---:|---:|---:|---:|---:|---|\n";
    for (const nlohmann::json& v : b["variants"]) {
      std::string seeds;
      for (const nlohmann::json& f : v["newly_failing"])
        seeds += (seeds.empty() ? "" : ", ") + std::to_string(f["seed"].get<uint64_t>()) + " (" +
                 Str(f, "failure_reason") + ")";
      md << "| " << Str(v, "name") << " | " << Int(v, "pairs") << " | " << Int(v, "both_success")
         << " | " << Int(v, "baseline_only") << " | " << Int(v, "now_only") << " | "
         << Int(v, "both_fail") << " | " << FormatNumber(v["mcnemar_exact_p"], 4) << " | "
         << (seeds.empty() ? "none" : seeds) << " |\n";
    }
  }
  return md.str();
}

std::string ChecksHtml(const nlohmann::json& summary) {
  std::ostringstream h;
  if (summary.contains("gates")) {
    const nlohmann::json& gates = summary["gates"];
    h << "<h2>Gates: " << (gates["pass"].get<bool>() ? "all hold" : "FAILED")
      << "</h2>\n<table><tr><th class=\"l\">gate</th><th class=\"l\">variant</th><th>measured"
         "</th><th class=\"l\">verdict</th></tr>\n";
    for (const nlohmann::json& r : gates["results"]) {
      const bool pass = r["pass"].get<bool>();
      h << "<tr><td class=\"l\"><code>" << Escape(Str(r, "expression"))
        << "</code></td><td class=\"l\">" << Escape(Str(r, "variant")) << "</td><td>"
        << Escape(Str(r, "measured_text"))
        << "</td><td class=\"l\" style=\"color:" << (pass ? "#070\">pass" : "#b00\"><b>FAIL</b>")
        << "</td></tr>\n";
    }
    h << "</table>\n";
  }
  if (summary.contains("baseline")) {
    const nlohmann::json& b = summary["baseline"];
    h << "<h2>Paired with the baseline " << Escape(Str(b, "dir"))
      << "</h2>\n<p class=\"note\">Episodes paired by seed with the earlier batch; McNemar's "
         "exact test on the discordant pairs.</p>\n<table><tr><th class=\"l\">variant</th>"
         "<th>pairs</th><th>both succeed</th><th>only baseline</th><th>only now</th><th>both "
         "fail</th><th>p (two-sided)</th></tr>\n";
    for (const nlohmann::json& v : b["variants"])
      h << "<tr><td class=\"l\">" << Escape(Str(v, "name")) << "</td><td>" << Int(v, "pairs")
        << "</td><td>" << Int(v, "both_success") << "</td><td>" << Int(v, "baseline_only")
        << "</td><td>" << Int(v, "now_only") << "</td><td>" << Int(v, "both_fail") << "</td><td>"
        << FormatNumber(v["mcnemar_exact_p"], 4) << "</td></tr>\n";
    h << "</table>\n";
    for (const nlohmann::json& v : b["variants"]) {
      if (v["newly_failing"].empty()) continue;
      h << "<p>Newly failing in " << Escape(Str(v, "name"))
        << ":</p>\n<table><tr><th>seed</th><th class=\"l\">reason</th><th class=\"l\">detail"
           "</th></tr>\n";
      for (const nlohmann::json& f : v["newly_failing"])
        h << "<tr><td>" << f["seed"].get<uint64_t>() << "</td><td class=\"l\">"
          << Escape(Str(f, "failure_reason")) << "</td><td class=\"l\">" << Escape(Str(f, "detail"))
          << "</td></tr>\n";
      h << "</table>\n";
    }
  }
  return h.str();
}

}  // namespace lander::montecarlo
