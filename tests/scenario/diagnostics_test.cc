// broken scenario files: every kind of mistake gives its message at the right line and column
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/scenario/scenario_test_util.h"

namespace lander::scenario {
namespace {

using ::testing::HasSubstr;

// the one diagnostic of a file with one mistake, at the place of `needle`
void ExpectOne(const std::string& text, const std::string& needle, const std::string& message,
               const std::vector<std::string>& sets = {}) {
  const LoadResult result = LoadScenarioText(text, "broken.yaml", sets);
  ASSERT_FALSE(result.ok());
  ASSERT_EQ(result.diagnostics.size(), 1u) << All(result);
  const Diagnostic& d = result.diagnostics[0];
  const auto [line, column] = Find(text, needle);
  EXPECT_EQ(d.file, "broken.yaml");
  EXPECT_EQ(d.line, line) << d.ToString();
  EXPECT_EQ(d.column, column) << d.ToString();
  EXPECT_THAT(d.message, HasSubstr(message));
}

TEST(ScenarioDiagnostics, UnknownKeyWithDidYouMean) {
  ExpectOne("wind:\n  sped: 3\n", "sped", "unknown key 'wind.sped' (did you mean wind.speed?)");
  ExpectOne("name: x\nsensrs:\n  gps:\n    rate: 5\n", "sensrs",
            "unknown key 'sensrs' (did you mean sensors?)");
}

TEST(ScenarioDiagnostics, KeyInTheWrongSectionNamesWhereItBelongs) {
  ExpectOne("gps:\n  rate: 5\n", "gps", "did you mean sensors.gps?");
}

TEST(ScenarioDiagnostics, UnknownKeyWithoutACloseMatch) {
  const LoadResult result = LoadScenarioText("zzzzqqq: 1\n", "broken.yaml");
  ASSERT_EQ(result.diagnostics.size(), 1u);
  EXPECT_EQ(result.diagnostics[0].message, "unknown key 'zzzzqqq'");
}

TEST(ScenarioDiagnostics, WrongType) {
  ExpectOne("sensors:\n  gps:\n    sigma_horizontal: abc\n", "abc",
            "wrong type: sensors.gps.sigma_horizontal: expected a number, got 'abc'");
  ExpectOne("camera:\n  width: 640.5\n", "640.5", "expected an integer");
  ExpectOne("mission:\n  survey:\n    min: [1, 2, 3]\n", "[1, 2, 3]", "expected a list [x, y]");
  ExpectOne("outputs:\n  mesh: maybe\n", "maybe", "expected true or false");
  ExpectOne("depth: lidar\n", "lidar", "expected one of gt, gt_noise, stereo, got 'lidar'");
  ExpectOne("detector: px5\n", "px5", "(did you mean px4?)");
  ExpectOne("wind: [1, 2]\n", "[1, 2]", "wind is a section: expected a mapping");
  ExpectOne("seed: -3\n", "-3", "expected a non-negative integer");
  ExpectOne("success:\n  max_protrusion: .nan\n", ".nan", "expected a number, got '.nan'");
  ExpectOne("success:\n  max_bounce_height: high\n", "high", "expected a number, got 'high'");
}

// a world too big to hold is refused before anything is made, at the first key that sets its
// size, with its estimate and the keys to change
TEST(ScenarioDiagnostics, AWorldTooBigToHoldIsRefusedWithItsEstimatedSize) {
  ExpectOne("world:\n  size_x: 1000\n  size_y: 800\n  ground_cell: 0.1\n", "1000",
            "out of range: world.size_x = 1000: with size_y = 800 and ground_cell = 0.1 the world "
            "needs about ");
  ExpectOne("world:\n  size_x: 1000\n  size_y: 800\n  ground_cell: 0.1\n", "1000",
            "more than the 3 GB a world may take: shrink size_x or size_y, or raise ground_cell");
}

TEST(ScenarioDiagnostics, OutOfRangeFromTheOptionsValidate) {
  ExpectOne("sensors:\n  gps:\n    sigma_horizontal: -1\n", "-1",
            "out of range: sensors.gps.sigma_horizontal = -1: must be >= 0");
  ExpectOne("detector:\n  paper:\n    threshold: 1.5\n", "1.5",
            "out of range: detector.paper.threshold = 1.5");
  ExpectOne("camera:\n  width: 8\n", "8", "out of range: camera.width = 8: must be in [16, 4096]");
  ExpectOne("world:\n  size_x: -4\n", "-4", "out of range: world.size_x = -4");
  ExpectOne("success:\n  max_slope_deg: 95\n", "95", "out of range: success.max_slope_deg = 95");
  ExpectOne("success:\n  max_roughness: -0.1\n", "-0.1",
            "out of range: success.max_roughness = -0.1: must be > 0");
  ExpectOne("success:\n  max_protrusion: 0\n", "0",
            "out of range: success.max_protrusion = 0: must be > 0");
  ExpectOne("success:\n  max_bounce_height: -0.01\n", "-0.01",
            "out of range: success.max_bounce_height = -0.01: must be >= 0");
  ExpectOne("simulation:\n  max_contacts: 0\n", "0",
            "out of range: simulation.max_contacts = 0: must be >= 1");
  ExpectOne("wind:\n  speed: -2\n", "-2", "out of range: wind.speed = -2");
  ExpectOne("mission:\n  survey:\n    max: [100, 5]\n", "[100, 5]", "outside the world");
}

// issue #15's keys: latencies, image noise, the compass and the autopilot's filter are checked
// like every other field, each at its place
TEST(ScenarioDiagnostics, LatenciesNoiseAndCompassAreValidated) {
  ExpectOne("onboard:\n  latency:\n    detector: -0.1\n", "-0.1",
            "out of range: onboard.latency.detector = -0.1: must be >= 0");
  ExpectOne("onboard:\n  latency:\n    planner: nan\n", "nan",
            "wrong type: onboard.latency.planner: expected a finite number, got 'nan'");
  ExpectOne("onboard:\n  latency:\n    mpc: soon\n", "soon",
            "wrong type: onboard.latency.mpc: expected a number, got 'soon'");
  ExpectOne("onboard:\n  latency:\n    vo: 2\n", "2",
            "onboard.latency.vo = 2: must be <= estimation.replay_window");
  ExpectOne("camera:\n  noise:\n    read_noise: -1\n", "-1",
            "out of range: camera.noise.read_noise = -1: must be >= 0");
  ExpectOne("camera:\n  noise:\n    conversion_gain: nan\n", "nan",
            "wrong type: camera.noise.conversion_gain: expected a finite number, got 'nan'");
  ExpectOne("camera:\n  noise:\n    auto_exposure: sometimes\n", "sometimes",
            "expected true or false");
  ExpectOne("camera:\n  noise:\n    max_gain: 0.1\n", "0.1",
            "out of range: camera.noise.max_gain = 0.1: must be >= min_gain");
  ExpectOne("sensors:\n  mag:\n    noise_sigma: -0.3\n", "-0.3",
            "out of range: sensors.mag.noise_sigma = -0.3: must be >= 0");
  ExpectOne("sensors:\n  mag:\n    rate: 0\n", "0", "out of range: sensors.mag.rate = 0");
  ExpectOne("sensors:\n  mag:\n    heading_error_deg: north\n", "north",
            "wrong type: sensors.mag.heading_error_deg: expected a number");
  ExpectOne("sensors:\n  mag:\n    inclination_deg: 90\n", "90",
            "out of range: sensors.mag.inclination_deg = 90");
  ExpectOne("faults:\n  mag_dropouts: [[10, 5]]\n", "[10, 5]",
            "out of range: faults.mag_dropouts[0].end = 5");
  ExpectOne("randomize:\n  mag_heading_error_deg: -2\n", "-2",
            "out of range: randomize.mag_heading_error_deg = -2");
  ExpectOne("flight_controller:\n  attitude_filter:\n    accel_gain: -1\n", "-1",
            "out of range: flight_controller.attitude_filter.accel_gain = -1: must be >= 0");
  ExpectOne("estimation:\n  alignment_min_gps_fixes: 0\n", "0",
            "out of range: estimation.alignment_min_gps_fixes = 0: must be >= 1");
}

TEST(ScenarioDiagnostics, OutOfRangeInAListPointsAtTheElement) {
  ExpectOne("faults:\n  gps_dropouts: [[10, 20], [30, 25]]\n", "[30, 25]",
            "out of range: faults.gps_dropouts[1].end = 25: must be > start (30)");
}

TEST(ScenarioDiagnostics, MissingFile) {
  ExpectOne("world:\n  mesh:\n    file: no_such_mesh.obj\n", "no_such_mesh.obj",
            "missing file: world.mesh.file: no such file");
  ExpectOne("world:\n  mjcf:\n    file: nope.xml\n", "nope.xml", "missing file: world.mjcf.file");
  const LoadResult result = LoadScenario("/no/such/scenario.yaml");
  ASSERT_EQ(result.diagnostics.size(), 1u);
  EXPECT_THAT(result.diagnostics[0].message, HasSubstr("missing file"));
}

TEST(ScenarioDiagnostics, MeshPathIsRelativeToTheScenarioFile) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "lander_scn_mesh";
  std::filesystem::create_directories(dir / "meshes");
  std::ofstream(dir / "meshes" / "block.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  std::ofstream(dir / "s.yaml") << "world:\n  mesh:\n    file: meshes/block.obj\n";
  const LoadResult result = LoadScenario((dir / "s.yaml").string());
  ASSERT_TRUE(result.ok()) << All(result);
  EXPECT_EQ(result.scenario->world.kind, WorldSource::Kind::kMesh);
  EXPECT_EQ(result.scenario->world.mesh_path, (dir / "meshes" / "block.obj").string());
  EXPECT_EQ(result.scenario->world.preset, "flat_control");
  std::filesystem::remove_all(dir);
}

TEST(ScenarioDiagnostics, BadSetPathWithDidYouMean) {
  const LoadResult result = LoadScenarioText("name: x\n", "s.yaml", {"seed=2", "wind.sped=4"});
  ASSERT_EQ(result.diagnostics.size(), 1u) << All(result);
  const Diagnostic& d = result.diagnostics[0];
  EXPECT_EQ(d.file, "--set #2");
  EXPECT_EQ(d.line, 1);
  EXPECT_EQ(d.column, 6);  // where "sped" begins in the argument
  EXPECT_EQ(d.message, "unknown key 'wind.sped' (did you mean wind.speed?)");

  const LoadResult no_value = LoadScenarioText("name: x\n", "s.yaml", {"wind.speed"});
  ASSERT_EQ(no_value.diagnostics.size(), 1u);
  EXPECT_THAT(no_value.diagnostics[0].message, HasSubstr("expected path=value"));

  const LoadResult below_leaf = LoadScenarioText("name: x\n", "s.yaml", {"seed.x=1"});
  ASSERT_EQ(below_leaf.diagnostics.size(), 1u);
  EXPECT_THAT(below_leaf.diagnostics[0].message, HasSubstr("'seed' is a value"));
}

TEST(ScenarioDiagnostics, BadSetValueIsLocatedInTheArgument) {
  const LoadResult result = LoadScenarioText("name: x\n", "s.yaml", {"wind.speed=fast"});
  ASSERT_EQ(result.diagnostics.size(), 1u) << All(result);
  EXPECT_EQ(result.diagnostics[0].file, "--set #1");
  EXPECT_EQ(result.diagnostics[0].column, 12);
  EXPECT_THAT(result.diagnostics[0].message, HasSubstr("wrong type: wind.speed"));
}

TEST(ScenarioDiagnostics, EveryMistakeOfOneFileInOnePass) {
  const std::string text =
      "name: several\n"
      "wind:\n"
      "  speeed: 3\n"
      "camera:\n"
      "  width: wide\n"
      "sensors:\n"
      "  gps:\n"
      "    sigma_horizontal: -1\n"
      "    sigma_vertical: -2\n"
      "world:\n"
      "  mesh:\n"
      "    file: missing.obj\n"
      "success:\n"
      "  time_limit: 0\n";
  const LoadResult result = LoadScenarioText(text, "several.yaml");
  ASSERT_EQ(result.diagnostics.size(), 6u) << All(result);
  const std::pair<std::string, std::string> expected[] = {
      {"speeed", "did you mean wind.speed?"},
      {"wide", "wrong type: camera.width"},
      {"-1", "sensors.gps.sigma_horizontal = -1"},
      {"-2", "sensors.gps.sigma_vertical = -2"},
      {"missing.obj", "missing file"},
      {"0\n", "success.time_limit = 0"}};
  for (size_t i = 0; i < 6; ++i) {
    const auto [line, column] = Find(text, expected[i].first);
    EXPECT_EQ(result.diagnostics[i].line, line) << result.diagnostics[i].ToString();
    EXPECT_EQ(result.diagnostics[i].column, column) << result.diagnostics[i].ToString();
    EXPECT_THAT(result.diagnostics[i].message, HasSubstr(expected[i].second));
  }
}

TEST(ScenarioDiagnostics, YamlSyntaxErrorHasItsPlace) {
  const LoadResult result = LoadScenarioText("name: x\nwind: {speed: 3\n", "bad.yaml");
  ASSERT_EQ(result.diagnostics.size(), 1u);
  EXPECT_THAT(result.diagnostics[0].message, HasSubstr("YAML syntax error"));
  EXPECT_GE(result.diagnostics[0].line, 2);
}

TEST(ScenarioDiagnostics, DuplicateKey) {
  ExpectOne("seed: 1\nname: a\nseed: 2\n", "seed: 2",
            "duplicate key 'seed' (first given at line 1)");
}

TEST(ScenarioDiagnostics, EmptyAndNonMappingFiles) {
  EXPECT_FALSE(LoadScenarioText("", "e.yaml").ok());
  EXPECT_FALSE(LoadScenarioText("- 1\n- 2\n", "e.yaml").ok());
  EXPECT_FALSE(LoadScenarioText("just text", "e.yaml").ok());
}

TEST(ScenarioDiagnostics, HostileNestingAndAliasesAreRefused) {
  std::string deep;
  for (int i = 0; i < 200; ++i) deep += "[";
  EXPECT_FALSE(LoadScenarioText(deep, "deep.yaml").ok());
  // a billion laughs: every level doubles the aliases
  std::ostringstream laughs;
  laughs << "b0: &b0 [x, x]\n";
  for (int i = 1; i < 40; ++i) {
    laughs << "b" << i << ": &b" << i << " [*b" << i - 1 << ", *b" << i - 1 << "]\n";
  }
  const LoadResult result = LoadScenarioText(laughs.str(), "laughs.yaml");
  ASSERT_FALSE(result.ok());
  EXPECT_THAT(result.diagnostics[0].message, HasSubstr("too large"));
}

}  // namespace
}  // namespace lander::scenario
