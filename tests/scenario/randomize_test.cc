// randomize: a seed decides every draw; different seeds draw differently; keys draw independently
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "app/scenario/as_run.h"
#include "tests/scenario/scenario_test_util.h"

namespace lander::scenario {
namespace {

const std::string kText =
    "world:\n  preset: collapsed_block\n  seed: 7\n"
    "wind:\n  speed: 3\n  direction_deg: 90\n"
    "faults:\n  gps_dropouts: [[30, 40]]\n  comms_losses: [[50, 60]]\n  mag_dropouts: [[20, 25]]\n"
    "mission:\n  trigger: {kind: planned, time: 60}\n"
    "randomize:\n"
    "  world_seed: true\n"
    "  start_position: 1.0\n"
    "  start_yaw_deg: 90\n"
    "  wind_speed: [2, 6]\n"
    "  initial_charge: [0.4, 0.6]\n"
    "  fault_time: 5\n"
    "  trigger_time: 8\n"
    "  mag_heading_error_deg: 4\n";

Scenario Load(std::optional<uint64_t> seed, const std::string& text = kText) {
  const LoadResult result = LoadScenarioText(text, "r.yaml", {}, seed);
  EXPECT_TRUE(result.ok()) << All(result);
  return result.ok() ? *result.scenario : Scenario{};
}

// the randomized quantities of a scenario, for comparison
std::vector<double> Drawn(const Scenario& s) {
  return {static_cast<double>(s.world.spec.seed),
          static_cast<double>(s.sim.seed),
          s.sim.start.p_W.x(),
          s.sim.start.p_W.y(),
          s.sim.start.yaw,
          s.sim.mag.heading_error_deg,
          s.sim.wind.steady_W.x(),
          s.sim.wind.steady_W.y(),
          s.sim.battery.initial_state_of_charge,
          s.sim.gps.dropouts[0].start,
          s.sim.link.losses[0].start,
          s.planned->time_s,
          s.sim.mag.dropouts[0].start};
}

TEST(ScenarioRandomize, WithoutASeedNothingIsDrawn) {
  const Scenario s = Load(std::nullopt);
  EXPECT_EQ(s.world.spec.seed, 7u);
  EXPECT_EQ(s.sim.start.p_W, Eigen::Vector3d::Zero());
  EXPECT_NEAR(s.sim.wind.steady_W.y(), 3.0, 1e-12);
  EXPECT_EQ(s.sim.gps.dropouts[0].start, 30.0);
  EXPECT_EQ(s.planned->time_s, 60.0);
}

TEST(ScenarioRandomize, SameSeedSameDraws) {
  for (uint64_t seed : {0ull, 1ull, 99ull}) EXPECT_EQ(Drawn(Load(seed)), Drawn(Load(seed)));
}

TEST(ScenarioRandomize, DifferentSeedsDrawDifferently) {
  const std::vector<double> a = Drawn(Load(1)), b = Drawn(Load(2));
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_NE(a[i], b[i]) << "quantity " << i;
}

TEST(ScenarioRandomize, DrawsStayInTheirRanges) {
  for (uint64_t seed = 0; seed < 200; ++seed) {
    const Scenario s = Load(seed);
    EXPECT_EQ(s.seed, seed);
    EXPECT_EQ(s.sim.seed, seed);
    EXPECT_LE(std::abs(s.sim.start.p_W.x()), 1.0);
    EXPECT_LE(std::abs(s.sim.start.p_W.y()), 1.0);
    EXPECT_LE(std::abs(s.sim.start.yaw), M_PI / 2 + 1e-12);
    // the compass's error, not the start heading, is what the vehicle starts with
    EXPECT_LE(std::abs(s.sim.mag.heading_error_deg), 4.0);
    const double speed = s.sim.wind.steady_W.head<2>().norm();
    EXPECT_GE(speed, 2.0);
    EXPECT_LE(speed, 6.0);
    // the direction is not randomized: the file's (towards north) is kept
    EXPECT_NEAR(s.sim.wind.steady_W.x(), 0.0, 1e-9);
    EXPECT_GE(s.sim.battery.initial_state_of_charge, 0.4);
    EXPECT_LE(s.sim.battery.initial_state_of_charge, 0.6);
    EXPECT_LE(std::abs(s.sim.gps.dropouts[0].start - 30.0), 5.0);
    EXPECT_DOUBLE_EQ(s.sim.gps.dropouts[0].end - s.sim.gps.dropouts[0].start, 10.0);
    EXPECT_LE(std::abs(s.sim.mag.dropouts[0].start - 20.0), 5.0);
    EXPECT_DOUBLE_EQ(s.sim.mag.dropouts[0].end - s.sim.mag.dropouts[0].start, 5.0);
    EXPECT_LE(std::abs(s.planned->time_s - 60.0), 8.0);
  }
}

TEST(ScenarioRandomize, EachKeyDrawsFromItsOwnStream) {
  // turning the wind draw off changes nothing else
  std::string no_wind = kText;
  no_wind.erase(no_wind.find("  wind_speed: [2, 6]\n"),
                std::string("  wind_speed: [2, 6]\n").size());
  std::vector<double> a = Drawn(Load(5)), b = Drawn(Load(5, no_wind));
  EXPECT_NEAR(b[7], 3.0, 1e-12);  // the file's wind
  a.erase(a.begin() + 6, a.begin() + 8);
  b.erase(b.begin() + 6, b.begin() + 8);
  EXPECT_EQ(a, b);
}

TEST(ScenarioRandomize, SensorNoiseCanStayWithTheFileSeed) {
  const Scenario s = Load(9, "seed: 3\nrandomize:\n  sensor_noise: false\n");
  EXPECT_EQ(s.seed, 9u);
  EXPECT_EQ(s.sim.seed, 3u);
}

TEST(ScenarioRandomize, RangesAreValidated) {
  const LoadResult result =
      LoadScenarioText("randomize:\n  initial_charge: [0.5, 1.5]\n  start_yaw_deg: -1\n", "r.yaml");
  ASSERT_EQ(result.diagnostics.size(), 2u) << All(result);
  EXPECT_EQ(result.diagnostics[0].line, 2);
  EXPECT_EQ(result.diagnostics[1].line, 3);
}

TEST(ScenarioRandomize, StartJitterMustKeepTheFeetOnThePad) {
  const LoadResult result = LoadScenarioText("randomize:\n  start_position: 5\n", "r.yaml");
  ASSERT_EQ(result.diagnostics.size(), 1u) << All(result);
  EXPECT_EQ(result.diagnostics[0].line, 2);
}

TEST(ScenarioRandomize, DebugFaultAppliesToItsSeeds) {
  const Scenario s = Load(std::nullopt, "debug:\n  fault: crash\n  seeds: [3, 5]\n  at: 2\n");
  EXPECT_EQ(s.debug.kind, DebugFault::Kind::kCrash);
  EXPECT_TRUE(s.debug.AppliesTo(3));
  EXPECT_FALSE(s.debug.AppliesTo(4));
  EXPECT_EQ(s.debug.at_s, 2.0);
  EXPECT_TRUE(Load(std::nullopt, "debug: hang\n").debug.AppliesTo(17));
  EXPECT_FALSE(Load(std::nullopt, "{}").debug.AppliesTo(17));
}

}  // namespace
}  // namespace lander::scenario

namespace lander::scenario {
namespace {

std::string WriteText(const std::string& name, const std::string& text) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path.string();
}

TEST(ScenarioAsRun, ReloadedWithoutASeedItDrawsNothingAndFliesTheSameOptions) {
  const std::string path = WriteText("lander_as_run.yaml", kText);
  const std::vector<std::string> sets = {"wind.vertical=0.5", "success.time_limit=90"};
  for (uint64_t seed : {1ull, 42ull}) {
    const LoadResult ran = LoadScenario(path, sets, seed);
    ASSERT_TRUE(ran.ok()) << All(ran);
    const std::string yaml = ScenarioAsRunYaml(path, sets, *ran.scenario, true);
    ASSERT_FALSE(yaml.empty());
    const LoadResult again = LoadScenarioText(yaml, "as_run.yaml");
    ASSERT_TRUE(again.ok()) << All(again) << "\n" << yaml;
    const std::vector<double> a = Drawn(*ran.scenario), b = Drawn(*again.scenario);
    ASSERT_EQ(a.size(), b.size());
    // exact numbers in the text; the wind goes through speed and direction, a few ulp
    for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-12 * (1 + std::abs(a[i])));
    EXPECT_EQ(again.scenario->sim.seed, seed);
    EXPECT_DOUBLE_EQ(again.scenario->sim.wind.steady_W.z(), 0.5);
    EXPECT_DOUBLE_EQ(again.scenario->success.time_limit_s, 90.0);
    // the changed keys say where they came from
    EXPECT_NE(yaml.find("# --set"), std::string::npos) << yaml;
    EXPECT_NE(yaml.find("# randomize: drawn from seed " + std::to_string(seed)), std::string::npos)
        << yaml;
  }
}

TEST(ScenarioAsRun, WithoutASeedItIsTheFileWithItsOverrides) {
  const std::string path = WriteText("lander_as_run_plain.yaml", kText);
  const LoadResult ran = LoadScenario(path, {"world.seed=9"});
  ASSERT_TRUE(ran.ok()) << All(ran);
  const std::string yaml = ScenarioAsRunYaml(path, {"world.seed=9"}, *ran.scenario, false);
  EXPECT_EQ(yaml.find("randomize: drawn"), std::string::npos) << yaml;
  const LoadResult again = LoadScenarioText(yaml, "as_run.yaml");
  ASSERT_TRUE(again.ok()) << All(again) << "\n" << yaml;
  EXPECT_EQ(again.scenario->world.spec.seed, 9u);
  EXPECT_EQ(Drawn(*again.scenario), Drawn(*ran.scenario));
}

}  // namespace
}  // namespace lander::scenario
