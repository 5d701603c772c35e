// a stand-in for `lander run` in the montecarlo unit tests: `fake_episode run SCENARIO --seed N
// --out DIR [--set k=v]...`. SCENARIO is JSON: {"crash": [seeds], "hang": [seeds], "bad_input":
// [seeds], "fail": [seeds], "sleep_ms": n, "report": true (write a stand-in report.html)}. writes
// DIR/result.json as a pure function of the seed and the overrides (timing aside), so batches can
// be compared episode for episode
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

namespace {

uint64_t SplitMix(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// the k-th uniform draw in [0, 1) of a seed
double Draw(uint64_t seed, int k) {
  return static_cast<double>(SplitMix(seed * 16 + k) >> 11) / 9007199254740992.0;
}

bool Listed(const nlohmann::json& config, const char* key, uint64_t seed) {
  if (!config.contains(key)) return false;
  for (const auto& s : config[key])
    if (s.get<uint64_t>() == seed) return true;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3 || std::string(argv[1]) != "run") return 2;
  const std::string scenario = argv[2];
  uint64_t seed = 0;
  std::string out;
  std::vector<std::string> sets;
  for (int i = 3; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--seed") seed = std::strtoull(value.c_str(), nullptr, 10);
    if (flag == "--out") out = value;
    if (flag == "--set") sets.push_back(value);
  }
  std::ifstream in(scenario);
  const nlohmann::json config = nlohmann::json::parse(in, nullptr, false);
  if (config.is_discarded() || out.empty()) {
    std::fprintf(stderr, "fake_episode: %s: not a fake scenario\n", scenario.c_str());
    return 2;
  }
  std::printf("fake_episode: seed %llu\n", static_cast<unsigned long long>(seed));
  std::fflush(stdout);
  if (config.contains("sleep_ms"))
    std::this_thread::sleep_for(std::chrono::milliseconds(config["sleep_ms"].get<int>()));
  if (Listed(config, "bad_input", seed)) {
    std::fprintf(stderr, "fake_episode: bad option\n");
    return 2;
  }
  if (Listed(config, "crash", seed)) std::raise(SIGSEGV);
  if (Listed(config, "hang", seed)) {
    while (true) std::this_thread::sleep_for(std::chrono::seconds(1));
  }

  // a better detector (set detector=better) succeeds on more seeds; the same seeds fail hardest
  double p = 0.6;
  for (const std::string& s : sets) {
    if (s == "detector=better") p = 0.9;
    if (s.rfind("wind=", 0) == 0) p = 0.9 - 0.1 * std::atof(s.c_str() + 5);
  }
  const double u = Draw(seed, 0);
  const bool success = u < p && !Listed(config, "fail", seed);
  const double slope = success ? 14.0 * Draw(seed, 1) : 10.0 + 20.0 * Draw(seed, 1);
  nlohmann::json result = {
      {"scenario", scenario},
      {"seed", seed},
      {"success", success},
      {"failure_reason", success ? "none" : (slope > 15.0 ? "slope" : "off_target")},
      {"detail", success ? "" : "fake: slope " + std::to_string(slope) + " deg"},
      {"landing",
       {{"slope_deg", slope},
        {"tilt_deg", 4.0 * Draw(seed, 2)},
        {"impact_speed_mps", 0.2 + 0.6 * Draw(seed, 3)},
        {"touchdown_error_m", 1.5 * Draw(seed, 4)},
        {"touchdown_p_W", {-10.0 + 20.0 * Draw(seed, 5), -10.0 + 20.0 * Draw(seed, 6), 0.0}},
        {"site_gt_safe", success}}},
      {"mission",
       {{"trigger", "planned"},
        {"time_to_land_s", 60.0 + 30.0 * Draw(seed, 7)},
        {"energy_wh", 5.0 + Draw(seed, 8)}}},
      {"detection",
       {{"precision", 0.8 + 0.2 * Draw(seed, 9)}, {"recall", 0.5 + 0.5 * Draw(seed, 10)}}},
      {"estimation", {{"rmse_m", 0.1 * Draw(seed, 11)}}},
      {"timing",
       {{"sim_s", 90.0}, {"wall_s", 0.05}, {"rtf", 1800.0}, {"detector_ms_median", 3.0}}}};
  // like `lander run`, an episode page beside the result (when the fake scenario asks)
  if (config.is_object() && config.value("report", false))
    std::ofstream(out + "/report.html") << "<!DOCTYPE html><title>seed " << seed << "</title>\n";
  std::ofstream(out + "/result.json") << result.dump(2) << "\n";
  return 0;
}
