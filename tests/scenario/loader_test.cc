// loading scenarios: the shipped files, defaults, --set overrides, the derived options
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/scenario/schema_docs.h"
#include "tests/scenario/scenario_test_util.h"

namespace lander::scenario {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path kScenarios = std::filesystem::path(LANDER_SOURCE_DIR) / "scenarios";

// every scenario file shipped, the hard suite's folder included
std::vector<std::filesystem::path> ShippedScenarios() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(kScenarios)) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

const std::vector<std::string> kHardSuite = {"building_top",           "debris_pile",
                                             "tilted_slabs",           "parapet_roof",
                                             "pile_fine_debris_noisy", "low_battery_pile"};

TEST(ScenarioLoader, EveryShippedScenarioValidates) {
  const std::vector<std::filesystem::path> files = ShippedScenarios();
  for (const char* name : {"collapsed_block_sim", "collapsed_block_stereo", "rubble_field",
                           "low_battery", "comms_loss", "gps_dropout", "windy", "px4_baseline"}) {
    EXPECT_TRUE(std::filesystem::exists(kScenarios / (std::string(name) + ".yaml"))) << name;
  }
  for (const std::string& name : kHardSuite) {
    EXPECT_TRUE(std::filesystem::exists(kScenarios / "hard" / (name + ".yaml"))) << name;
  }
  EXPECT_GE(files.size(), 8u + kHardSuite.size());
  for (const std::filesystem::path& file : files) {
    const LoadResult plain = LoadScenario(file.string());
    EXPECT_TRUE(plain.ok()) << All(plain);
    if (plain.ok()) {
      EXPECT_EQ(plain.scenario->name, file.stem().string());
    }
    for (uint64_t seed : {0ull, 1ull, 12345ull}) {
      const LoadResult seeded = LoadScenario(file.string(), {}, seed);
      EXPECT_TRUE(seeded.ok()) << file << " seed " << seed << "\n" << All(seeded);
    }
  }
}

TEST(ScenarioLoader, ShippedScenariosAreWhatTheirNamesSay) {
  auto load = [](const char* name) {
    LoadResult r = LoadScenario((kScenarios / (std::string(name) + ".yaml")).string());
    EXPECT_TRUE(r.ok()) << All(r);
    return r.ok() ? *r.scenario : Scenario{};
  };
  using perception::DetectorKind;
  using render::DepthMode;
  const Scenario sim = load("collapsed_block_sim");
  EXPECT_EQ(sim.depth.depth_mode, DepthMode::kGroundTruth);
  EXPECT_EQ(sim.onboard.perception.paper.threshold, 0.72);
  EXPECT_EQ(sim.onboard.perception.paper.weight_flatness, 0.40);
  const Scenario stereo = load("collapsed_block_stereo");
  EXPECT_EQ(stereo.depth.depth_mode, DepthMode::kStereo);
  EXPECT_EQ(stereo.onboard.perception.paper.threshold, 0.70);
  EXPECT_EQ(stereo.onboard.perception.paper.weight_depth_accuracy, 0.15);
  EXPECT_EQ(load("rubble_field").world.preset, "rubble_field");
  EXPECT_EQ(load("low_battery").trigger, TriggerKind::kLowBattery);
  const Scenario comms = load("comms_loss");
  EXPECT_EQ(comms.trigger, TriggerKind::kCommsLoss);
  ASSERT_EQ(comms.sim.link.losses.size(), 1u);
  EXPECT_EQ(comms.sim.link.losses[0].start, 55.0);
  EXPECT_FALSE(comms.planned);
  EXPECT_EQ(load("gps_dropout").sim.gps.dropouts.size(), 1u);
  EXPECT_NEAR(load("windy").sim.wind.steady_W.head<2>().norm(), 4.0, 1e-12);
  EXPECT_EQ(load("px4_baseline").onboard.perception.detector, DetectorKind::kPx4);
  ASSERT_TRUE(sim.planned);
  EXPECT_EQ(sim.planned->time_s, 60.0);
  EXPECT_EQ(sim.planned->point_W, Eigen::Vector3d(3, 3, 0));
}

// the hard suite: each designates a structure and asks to land on it; each world has what its
// name says
TEST(ScenarioLoader, TheHardSuiteDesignatesStructuresAndLandsOnThem) {
  for (const std::string& name : kHardSuite) {
    const LoadResult r = LoadScenario((kScenarios / "hard" / (name + ".yaml")).string());
    ASSERT_TRUE(r.ok()) << name << "\n" << All(r);
    const Scenario& s = *r.scenario;
    ASSERT_TRUE(s.planned && s.planned->target) << name;
    EXPECT_GE(s.planned->target->structure_id, 0) << name;
    EXPECT_GT(s.planned->target->radius, 2.0) << name;
    EXPECT_TRUE(s.success.on_target) << name;
    const bool noisy = name == "pile_fine_debris_noisy";
    EXPECT_EQ(s.depth.depth_mode,
              noisy ? render::DepthMode::kGroundTruthNoise : render::DepthMode::kGroundTruth)
        << name;
  }
  const auto load = [](const std::string& name) {
    return *LoadScenario((kScenarios / "hard" / (name + ".yaml")).string()).scenario;
  };
  const Scenario tilted = load("tilted_slabs");
  EXPECT_EQ(tilted.world.spec.pile_slab_tilt_min_deg, 10.0);
  EXPECT_EQ(tilted.world.spec.pile_slab_tilt_max_deg, 25.0);
  EXPECT_EQ(load("parapet_roof").world.spec.building_standing_fraction, 1.0);
  EXPECT_GT(load("building_top").world.spec.storey_height, 0.0);
  const Scenario fine = load("pile_fine_debris_noisy");
  EXPECT_EQ(fine.world.spec.pile_fine_size_min, 0.1);
  EXPECT_EQ(fine.world.spec.pile_fine_size_max, 0.2);
  EXPECT_EQ(load("debris_pile").world.preset, "debris_pile");
  const Scenario battery = load("low_battery_pile");
  EXPECT_GT(battery.sim.battery.initial_state_of_charge,
            battery.onboard.mission.low_battery_threshold);
}

TEST(ScenarioLoader, EmptyMappingGivesTheDefaultsAndTheyValidate) {
  const LoadResult result = LoadScenarioText("{}\n", "dir/defaults.yaml");
  ASSERT_TRUE(result.ok()) << All(result);
  const Scenario& s = *result.scenario;
  EXPECT_EQ(s.name, "defaults");
  EXPECT_EQ(s.world.kind, WorldSource::Kind::kPreset);
  EXPECT_EQ(s.world.preset, "collapsed_block");
  EXPECT_EQ(s.sim.Validate(), "");
  EXPECT_EQ(s.depth.Validate(), "");
  EXPECT_EQ(s.onboard.Validate(), "");
  EXPECT_EQ(SuccessCriteria{}.Validate(), "");
  EXPECT_EQ(Outputs{}.Validate(), "");
  EXPECT_EQ(Randomize{}.Validate(), "");
  EXPECT_EQ(s.success.max_slope_deg, 15.0);
  EXPECT_EQ(s.trigger, TriggerKind::kPlanned);
  ASSERT_TRUE(s.planned);
}

TEST(ScenarioLoader, SetOverridesApplyBeforeValidation) {
  const std::string text =
      "detector:\n  kind: paper\n  preset: real\nwind:\n  speed: 1\n  direction_deg: 90\n";
  const LoadResult result =
      LoadScenarioText(text, "s.yaml",
                       {"wind.speed=4", "detector=px4", "mission.survey.altitude=8", "depth=stereo",
                        "faults.gps_dropouts=[[5, 9]]"});
  ASSERT_TRUE(result.ok()) << All(result);
  const Scenario& s = *result.scenario;
  // 4 m/s towards the north, the direction kept from the file
  EXPECT_NEAR(s.sim.wind.steady_W.x(), 0.0, 1e-12);
  EXPECT_NEAR(s.sim.wind.steady_W.y(), 4.0, 1e-12);
  EXPECT_EQ(s.onboard.perception.detector, perception::DetectorKind::kPx4);
  EXPECT_EQ(s.onboard.perception.paper.threshold, 0.70);  // the rest of detector: kept
  EXPECT_EQ(s.onboard.mission.survey_altitude, 8.0);
  EXPECT_EQ(s.depth.depth_mode, render::DepthMode::kStereo);
  ASSERT_EQ(s.sim.gps.dropouts.size(), 1u);
  EXPECT_EQ(s.sim.gps.dropouts[0].end, 9.0);
}

TEST(ScenarioLoader, SetOverridesAnOutOfRangeValueIsReportedAtTheArgument) {
  const LoadResult result = LoadScenarioText("name: x\n", "s.yaml", {"camera.width=4"});
  ASSERT_EQ(result.diagnostics.size(), 1u) << All(result);
  EXPECT_EQ(result.diagnostics[0].file, "--set #1");
  EXPECT_EQ(result.diagnostics[0].column, 14);
  EXPECT_THAT(result.diagnostics[0].message, HasSubstr("camera.width = 4"));
}

TEST(ScenarioLoader, ShorthandOnASetKeepsTheScalarFormOfTheFile) {
  // the file writes detector as a scalar; --set reaches into it
  const LoadResult result = LoadScenarioText("detector: px4\n", "s.yaml", {"detector.preset=real"});
  ASSERT_TRUE(result.ok()) << All(result);
  EXPECT_EQ(result.scenario->onboard.perception.detector, perception::DetectorKind::kPx4);
  EXPECT_EQ(result.scenario->onboard.perception.paper.threshold, 0.70);
}

TEST(ScenarioLoader, PresetsComeBeforeOverridesWhateverTheOrderInTheFile) {
  const LoadResult result = LoadScenarioText(
      "world:\n  building_count: 2\n  preset: rubble_field\ndetector:\n  paper:\n    "
      "threshold: 0.5\n  preset: real\n",
      "s.yaml");
  ASSERT_TRUE(result.ok()) << All(result);
  EXPECT_EQ(result.scenario->world.spec.building_count, 2);
  EXPECT_EQ(result.scenario->world.spec.debris_density,
            worlds::Preset("rubble_field").debris_density);
  EXPECT_EQ(result.scenario->onboard.perception.paper.threshold, 0.5);
  EXPECT_EQ(result.scenario->onboard.perception.paper.weight_depth_accuracy, 0.15);
}

TEST(ScenarioLoader, WhatTheVehicleKnowsFollowsTheAirframe) {
  const LoadResult result = LoadScenarioText(
      "vehicle:\n  mass: 3.0\n  gear_height: 0.3\n  start:\n    yaw: 0.5\n    position: [1, 2, "
      "0]\n",
      "s.yaml");
  ASSERT_TRUE(result.ok()) << All(result);
  const onboard::OnboardOptions& onboard = result.scenario->onboard;
  EXPECT_EQ(onboard.control.mass, 3.0);
  EXPECT_EQ(onboard.mission.energy.mass, 3.0);
  EXPECT_EQ(onboard.estimation.alignment.gear_height, 0.3);
  EXPECT_EQ(onboard.mission.touchdown_height, 0.3);
  // but not where it was put: no option of the on-board stack holds the start pose
  EXPECT_EQ(onboard.estimation.alignment.prior_p_W, Eigen::Vector3d::Zero());
}

// the right view costs a render per frame: a row-searching vo reads it (and the stereo mode)
TEST(ScenarioLoader, TheRightViewIsRenderedOnlyWhenSomethingReadsIt) {
  const auto right_view = [](const std::string& text) {
    const LoadResult r = LoadScenarioText(text, "s.yaml");
    EXPECT_TRUE(r.ok()) << All(r);
    return r.ok() && r.scenario->depth.right_view;
  };
  EXPECT_FALSE(right_view("depth: gt\n"));
  EXPECT_FALSE(right_view("depth: gt_noise\n"));
  EXPECT_TRUE(right_view("depth: gt\nestimation:\n  vo_points: row_search\n"));
  EXPECT_FALSE(right_view("estimation:\n  vo_points: row_search\n  use_vo: false\n"));
  // (the stereo mode renders it whatever right_view says: StereoRig.RightViewOnlyWhenNeeded)
}

TEST(ScenarioLoader, TriggerKinds) {
  const LoadResult low = LoadScenarioText(
      "mission:\n  trigger:\n    kind: low_battery\n    threshold: 0.25\n", "s.yaml");
  ASSERT_TRUE(low.ok()) << All(low);
  EXPECT_FALSE(low.scenario->planned);
  EXPECT_EQ(low.scenario->onboard.mission.low_battery_threshold, 0.25);
  EXPECT_TRUE(low.scenario->sim.link.losses.empty());

  const LoadResult site =
      LoadScenarioText("mission:\n  trigger: {kind: planned, time: 30, site: 2}\n", "s.yaml");
  ASSERT_TRUE(site.ok()) << All(site);
  ASSERT_TRUE(site.scenario->planned);
  EXPECT_EQ(site.scenario->planned->site_id, 2);
  EXPECT_EQ(site.scenario->planned->time_s, 30.0);

  const LoadResult negative = LoadScenarioText("mission:\n  trigger:\n    time: -5\n", "s.yaml");
  ASSERT_EQ(negative.diagnostics.size(), 1u);
  EXPECT_EQ(negative.diagnostics[0].line, 3);
  EXPECT_THAT(negative.diagnostics[0].message, HasSubstr("mission.trigger.time = -5"));
}

TEST(ScenarioLoader, ReadmeDocumentsEveryKey) {
  std::ifstream in(kScenarios / "README.md");
  std::stringstream readme;
  readme << in.rdbuf();
  const std::string text = readme.str();
  ASSERT_FALSE(text.empty());
  for (const std::string& key : SchemaKeys()) {
    EXPECT_THAT(text, HasSubstr("`" + key + "`")) << "scenarios/README.md lacks " << key;
  }
  // and each key's row as the schema writes it (type, unit, default, range, meaning): a stale
  // default is a wrong document. `lander validate --schema` prints the tables to paste
  std::istringstream rows(SchemaMarkdown());
  for (std::string row; std::getline(rows, row);) {
    if (row.rfind("| `", 0) != 0) continue;
    EXPECT_THAT(text, HasSubstr(row))
        << "scenarios/README.md has an outdated row; the schema's is\n"
        << row;
  }
}

TEST(ScenarioLoader, SchemaCoversEveryWorldOverride) {
  const std::vector<std::string> keys = SchemaKeys();
  for (const std::string& field : worlds::OverrideKeys()) {
    EXPECT_NE(std::find(keys.begin(), keys.end(), "world." + field), keys.end()) << field;
  }
}

}  // namespace
}  // namespace lander::scenario
