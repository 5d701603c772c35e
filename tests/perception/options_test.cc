#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "autonomy/perception/paper_detector.h"
#include "autonomy/perception/presets.h"
#include "autonomy/perception/px4_detector.h"

namespace lander::perception {
namespace {

bool Names(const std::string& error, const std::string& field) {
  return error.find(field) != std::string::npos;
}

TEST(PerceptionOptions, DefaultsAndPresetsAreValid) {
  EXPECT_EQ(PaperDetectorOptions{}.Validate(), "");
  EXPECT_EQ(Px4DetectorOptions{}.Validate(), "");
  EXPECT_EQ(SiteMapOptions{}.Validate(), "");
  EXPECT_EQ(PerceptionOptions{}.Validate(), "");
  for (const char* name : {"sim", "real"}) {
    const auto preset = Preset(name);
    ASSERT_TRUE(preset) << name;
    EXPECT_EQ(preset->Validate(), "") << name;
  }
  EXPECT_FALSE(Preset("moon"));
}

TEST(PerceptionOptions, PresetsCarryThePapersTable) {
  const PerceptionOptions sim = *Preset("sim"), real = *Preset("real");
  EXPECT_DOUBLE_EQ(sim.paper.weight_depth_accuracy, 0.05);
  EXPECT_DOUBLE_EQ(sim.paper.weight_flatness, 0.40);
  EXPECT_DOUBLE_EQ(sim.paper.weight_steepness, 0.40);
  EXPECT_DOUBLE_EQ(sim.paper.weight_energy, 0.15);
  EXPECT_DOUBLE_EQ(sim.paper.threshold, 0.72);
  EXPECT_DOUBLE_EQ(sim.sites.cluster_distance, 0.50);
  EXPECT_DOUBLE_EQ(sim.sites.cluster_dz, 0.01);
  EXPECT_DOUBLE_EQ(real.paper.weight_depth_accuracy, 0.15);
  EXPECT_DOUBLE_EQ(real.paper.weight_flatness, 0.35);
  EXPECT_DOUBLE_EQ(real.paper.weight_steepness, 0.40);
  EXPECT_DOUBLE_EQ(real.paper.weight_energy, 0.10);
  EXPECT_DOUBLE_EQ(real.paper.threshold, 0.70);
  EXPECT_DOUBLE_EQ(real.sites.cluster_dz, 0.05);
  for (const PerceptionOptions* p : {&sim, &real}) {
    EXPECT_DOUBLE_EQ(p->paper.max_slope_deg, 15.0);
    EXPECT_DOUBLE_EQ(p->paper.min_depth, 0.05);
    EXPECT_DOUBLE_EQ(p->paper.max_depth, 20.0);
  }
}

TEST(PerceptionOptions, PresetsCanBeOverridden) {
  PerceptionOptions o = *Preset("real");
  o.paper.threshold = 0.8;
  o.detector = DetectorKind::kPx4;
  EXPECT_EQ(o.Validate(), "");
  EXPECT_EQ(MakeDetector(o)->Name(), "px4");
  EXPECT_EQ(*ParseDetectorKind("paper"), DetectorKind::kPaper);
  EXPECT_FALSE(ParseDetectorKind("sift"));
}

TEST(PaperDetectorOptions, WeightsNotSummingToOneAreRejected) {
  PaperDetectorOptions o;
  o.weight_energy = 0.25;  // sum 1.1
  EXPECT_TRUE(Names(o.Validate(), "weights")) << o.Validate();
  EXPECT_TRUE(Names(o.Validate(), "sum to 1")) << o.Validate();
  o = {};
  o.weight_flatness = 1.2;
  EXPECT_TRUE(Names(o.Validate(), "weight_flatness")) << o.Validate();
  o = {};
  o.weight_steepness = -0.4;
  o.weight_flatness = 1.2;
  EXPECT_TRUE(Names(o.Validate(), "weight_flatness")) << o.Validate();
  o = {};
  o.weight_depth_accuracy = std::nan("");
  EXPECT_TRUE(Names(o.Validate(), "weight_depth_accuracy")) << o.Validate();
}

TEST(PaperDetectorOptions, NegativeThresholdsAreRejectedByName) {
  const struct {
    double PaperDetectorOptions::*field;
    const char* name;
  } fields[] = {{&PaperDetectorOptions::threshold, "threshold"},
                {&PaperDetectorOptions::canny_low_step, "canny_low_step"},
                {&PaperDetectorOptions::canny_high_step, "canny_high_step"},
                {&PaperDetectorOptions::max_slope_deg, "max_slope_deg"},
                {&PaperDetectorOptions::min_depth, "min_depth"},
                {&PaperDetectorOptions::dense_cell_size, "dense_cell_size"},
                {&PaperDetectorOptions::quantisation_min_step, "quantisation_min_step"},
                {&PaperDetectorOptions::max_slope_noise_deg, "max_slope_noise_deg"}};
  for (const auto& f : fields) {
    PaperDetectorOptions o;
    o.*f.field = -0.1;
    EXPECT_EQ(o.Validate().rfind(f.name, 0), 0u) << o.Validate();
  }
  PaperDetectorOptions o;
  o.normal_window = 4;
  EXPECT_TRUE(Names(o.Validate(), "normal_window"));
  o = {};
  o.max_depth = 0.01;
  EXPECT_TRUE(Names(o.Validate(), "max_depth"));
  o = {};
  o.canny_high_step = 0.01;  // below the low step
  EXPECT_TRUE(Names(o.Validate(), "canny_high_step"));
  o = {};
  o.max_slope_noise_deg = o.max_slope_deg;  // noise as large as the limit it is to resolve
  EXPECT_TRUE(Names(o.Validate(), "max_slope_noise_deg"));
  o.max_slope_noise_deg = 0.0;  // off
  EXPECT_EQ(o.Validate(), "");
}

TEST(Px4DetectorOptions, BadFieldsAreRejectedByName) {
  Px4DetectorOptions o;
  o.std_dev_threshold = -0.2;
  EXPECT_TRUE(Names(o.Validate(), "std_dev_threshold"));
  o = {};
  o.alpha = 1.5;
  EXPECT_TRUE(Names(o.Validate(), "alpha"));
  o = {};
  o.can_land_threshold = -0.4;
  EXPECT_TRUE(Names(o.Validate(), "can_land_threshold"));
  o = {};
  o.cell_size = 0.0;
  EXPECT_TRUE(Names(o.Validate(), "cell_size"));
}

TEST(SiteMapOptions, BadFieldsAreRejectedByName) {
  SiteMapOptions o;
  o.cluster_distance = -0.5;
  EXPECT_TRUE(Names(o.Validate(), "cluster_distance"));
  o = {};
  o.dedup_distance = 1.0;  // above the cluster distance
  EXPECT_TRUE(Names(o.Validate(), "dedup_distance"));
  PerceptionOptions p;
  p.sites.cluster_dz = 0.0;
  EXPECT_EQ(p.Validate().rfind("sites.cluster_dz", 0), 0u) << p.Validate();
  p = {};
  p.paper.threshold = -1.0;
  EXPECT_EQ(p.Validate().rfind("paper.threshold", 0), 0u) << p.Validate();
}

TEST(PerceptionOptions, DetectorsRefuseInvalidOptions) {
  PaperDetectorOptions paper;
  paper.threshold = -0.5;
  EXPECT_THROW(PaperDetector{paper}, std::invalid_argument);
  Px4DetectorOptions px4;
  px4.beta = 2.0;
  EXPECT_THROW(Px4Detector{px4}, std::invalid_argument);
}

}  // namespace
}  // namespace lander::perception
