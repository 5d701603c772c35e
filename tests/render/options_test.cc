// every options struct of the module: defaults valid, and an invalid field is named.
#include <gtest/gtest.h>

#include <string>

#include "render/depth_mode.h"
#include "render/stereo_rig.h"
#include "tests/render/test_scene.h"

namespace lander::render {
namespace {

// the message starts with the field's name (and path)
void ExpectNames(const std::string& message, const std::string& field) {
  EXPECT_EQ(message.rfind(field + " = ", 0), 0u) << "'" << message << "' should name " << field;
}

TEST(Options, DefaultsAreValid) {
  EXPECT_EQ(StereoRigOptions{}.Validate(), "");
  EXPECT_EQ(StereoMatcherOptions{}.Validate(), "");
  EXPECT_EQ(DepthNoiseOptions{}.Validate(), "");
  EXPECT_EQ(RenderOptions{}.Validate(), "");
  EXPECT_EQ(SubpixelRefinerOptions{}.Validate(), "");
}

TEST(Options, InvalidFieldIsNamedWithItsPath) {
  StereoRigOptions o;
  o.d_min = -1.0;
  ExpectNames(o.Validate(), "d_min");
  o = {};
  o.d_max = 0.01;  // below d_min
  ExpectNames(o.Validate(), "d_max");
  o = {};
  o.noise.sigma_quadratic = -0.1;
  ExpectNames(o.Validate(), "noise.sigma_quadratic");
  o = {};
  o.matcher.block_size = 4;
  ExpectNames(o.Validate(), "matcher.block_size");
  o = {};
  o.matcher.num_disparities = 40;
  ExpectNames(o.Validate(), "matcher.num_disparities");
  o = {};
  o.matcher.p2 = o.matcher.p1;
  ExpectNames(o.Validate(), "matcher.p2");
  o = {};
  o.matcher.refine.window = 0;
  ExpectNames(o.Validate(), "matcher.refine.window");
  o = {};
  o.matcher.refine.max_step = std::nan("");
  ExpectNames(o.Validate(), "matcher.refine.max_step");
  o = {};
  o.render.max_geoms = 0;
  ExpectNames(o.Validate(), "render.max_geoms");
}

TEST(Options, RigRejectsInvalidOptionsNamingTheField) {
  TestScene scene = MakeScene(sim::FlatWorld());
  StereoRigOptions o;
  o.matcher.uniqueness_ratio = 101;
  try {
    StereoRig rig(scene.model.get(), scene.camera, o, 0);
    FAIL() << "accepted invalid options";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("matcher.uniqueness_ratio = 101"), std::string::npos)
        << e.what();
  }
  sim::StereoCameraOptions camera = scene.camera;
  camera.fovy_deg = -5.0;
  EXPECT_THROW(StereoRig(scene.model.get(), camera, StereoRigOptions{}, 0), std::invalid_argument);
}

TEST(Options, DepthModeNamesRoundTrip) {
  for (DepthMode mode :
       {DepthMode::kGroundTruth, DepthMode::kGroundTruthNoise, DepthMode::kStereo}) {
    EXPECT_EQ(ParseDepthMode(DepthModeName(mode)), mode);
  }
  EXPECT_EQ(DepthModeName(DepthMode::kGroundTruthNoise), "gt_noise");
  EXPECT_FALSE(ParseDepthMode("lidar").has_value());
}

}  // namespace
}  // namespace lander::render
