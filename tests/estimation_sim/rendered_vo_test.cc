// stereo VO on rendered frames of analytic scenes, posed by hand: over a flat floor without
// texture it must report failure, not a pose; over the textured relief the same motion tracks.
#include <gtest/gtest.h>

#include "autonomy/estimation/stereo_vo.h"
#include "render/stereo_rig.h"
#include "tests/render/test_scene.h"
#include "tests/render/textured_world.h"

namespace lander::estimation {
namespace {

// renders the left camera at 10 m moving 2.5 cm per frame along x_W (0.5 m/s at 20 Hz) and
// tracks every frame, with the keyframe points from `source`
std::vector<VoResult> FlyOver(const sim::WorldMjcf& world, int frames,
                              VoPointSource source = VoPointSource::kDepthImage) {
  render::TestScene scene = render::MakeScene(world);
  render::StereoRig rig(scene.model.get(), scene.camera, render::StereoRigOptions{}, 1);
  StereoVoOptions options;
  options.point_source = source;
  StereoVo vo(options);
  std::vector<VoResult> results;
  for (int k = 0; k < frames; ++k) {
    scene.PlaceLeftCamera(Eigen::Vector3d(0.025 * k, 0.0, 10.0));
    const render::StereoRenderResult r = rig.Render(scene.data.get(), 0.05 * k);
    EXPECT_TRUE(r.status.ok()) << r.status.message;
    results.push_back(vo.Track(r.frame));
  }
  return results;
}

TEST(StereoVoRendered, TexturelessFloorIsAFailureNotAWrongPose) {
  // a matte grey plane under a directional light: every pixel the same shade
  const sim::WorldMjcf floor = render::Geoms(
      "    <geom name=\"floor\" type=\"plane\" size=\"60 60 5\" rgba=\".55 .55 .5 1\"/>\n");
  for (const VoResult& r : FlyOver(floor, 8)) {
    EXPECT_EQ(r.status, VoStatus::kFailed) << r.message;
    EXPECT_EQ(r.keyframe_id, -1);
    EXPECT_LT(r.features, StereoVoOptions{}.min_inliers);
  }
}

class StereoVoRenderedSource : public ::testing::TestWithParam<VoPointSource> {};

TEST_P(StereoVoRenderedSource, TexturedReliefTracksTheSameMotion) {
  const std::vector<VoResult> results = FlyOver(render::StereoTestWorld(), 8, GetParam());
  EXPECT_EQ(results.front().status, VoStatus::kNewKeyframe) << results.front().message;
  for (size_t k = 1; k < results.size(); ++k) {
    ASSERT_EQ(results[k].status, VoStatus::kTracking) << k << ": " << results[k].message;
    // 2.5 cm per frame along +x_W is -y of the left camera (its image top points along +x_W)
    const Eigen::Vector3d t = results[k].T_Ckf_C.translation();
    EXPECT_NEAR(t.y(), -0.025 * k, 0.01) << k;
    EXPECT_NEAR(t.x(), 0.0, 0.01) << k;
    EXPECT_NEAR(t.z(), 0.0, 0.01) << k;
  }
}

INSTANTIATE_TEST_SUITE_P(Sources, StereoVoRenderedSource,
                         ::testing::Values(VoPointSource::kDepthImage, VoPointSource::kRowSearch),
                         [](const ::testing::TestParamInfo<VoPointSource>& info) {
                           return info.param == VoPointSource::kDepthImage ? "DepthImage"
                                                                           : "RowSearch";
                         });

}  // namespace
}  // namespace lander::estimation
