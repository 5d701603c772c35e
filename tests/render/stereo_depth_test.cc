// stereo matching of the rendered pair against the depth buffer, on a textured scene with relief.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "render/stereo_rig.h"
#include "tests/render/test_scene.h"
#include "tests/render/textured_world.h"
#include "worlds/generator.h"
#include "worlds/world_spec.h"

namespace lander::render {
namespace {

struct Agreement {
  double valid_fraction = 0.0;           // of all pixels, valid in stereo
  double median_relative_error = 1e300;  // |stereo - gt| / gt over pixels valid in both
};

Agreement Compare(const cv::Mat& stereo, const cv::Mat& gt) {
  std::vector<double> errors;
  int valid = 0;
  for (int row = 0; row < gt.rows; ++row) {
    for (int col = 0; col < gt.cols; ++col) {
      const float s = stereo.at<float>(row, col), g = gt.at<float>(row, col);
      if (std::isnan(s)) continue;
      ++valid;
      if (!std::isnan(g)) errors.push_back(std::abs(s - g) / g);
    }
  }
  Agreement a;
  a.valid_fraction = static_cast<double>(valid) / gt.total();
  if (!errors.empty()) {
    std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
    a.median_relative_error = errors[errors.size() / 2];
  }
  return a;
}

// renders the same pose in gt and stereo mode; with the sensors' image noise (the default, a
// ZED's order) or without it (noise-free views, what the matcher saw before issue #15)
class StereoDepth : public ::testing::Test {
 protected:
  Agreement From(const Eigen::Vector3d& p_W, double yaw,
                 const sim::WorldMjcf& world = StereoTestWorld(), bool image_noise = true) {
    TestScene scene = MakeScene(world);
    scene.PlaceLeftCamera(p_W, yaw);
    StereoRigOptions gt_options, stereo_options;
    gt_options.image_noise.enabled = image_noise;
    stereo_options.image_noise.enabled = image_noise;
    stereo_options.depth_mode = DepthMode::kStereo;
    StereoRig gt(scene.model.get(), scene.camera, gt_options, 1);
    StereoRig stereo(scene.model.get(), scene.camera, stereo_options, 1);
    const StereoRenderResult g = gt.Render(scene.data.get(), 0.0);
    const StereoRenderResult s = stereo.Render(scene.data.get(), 0.0);
    EXPECT_TRUE(g.status.ok() && s.status.ok());
    // the colour views are the same in both modes: the matcher saw the pair gt was rendered with
    EXPECT_EQ(cv::norm(g.frame.left, s.frame.left, cv::NORM_INF), 0.0);
    return Compare(s.frame.depth, g.frame.depth);
  }

  // both, printed side by side; the bars hold for both
  void ExpectAgreement(const char* what, const Eigen::Vector3d& p_W, double yaw,
                       const sim::WorldMjcf& world, double max_median_error) {
    const Agreement clean = From(p_W, yaw, world, false);
    const Agreement noisy = From(p_W, yaw, world, true);
    std::printf(
        "  measured: %s: noise-free views %.1f%% valid, median relative error %.2f%%; with image "
        "noise %.1f%% valid, %.2f%%\n",
        what, 100.0 * clean.valid_fraction, 100.0 * clean.median_relative_error,
        100.0 * noisy.valid_fraction, 100.0 * noisy.median_relative_error);
    for (const Agreement& a : {clean, noisy}) {
      EXPECT_GE(a.valid_fraction, 0.85);
      EXPECT_LE(a.median_relative_error, max_median_error);
    }
  }
};

TEST_F(StereoDepth, TexturedReliefFromTenMetres) {
  ExpectAgreement("textured relief", Eigen::Vector3d(0.0, 0.0, 10.0), 0.0, StereoTestWorld(), 0.02);
}

TEST_F(StereoDepth, TexturedReliefFromTenMetresTurnedAndShifted) {
  ExpectAgreement("textured relief, turned", Eigen::Vector3d(0.8, -1.1, 10.0), 0.6,
                  StereoTestWorld(), 0.02);
}

// the case: the procedural rubble presets, seen from 10 m above the centre
TEST_F(StereoDepth, CollapsedBlockPresetFromTenMetres) {
  worlds::WorldSpec spec = worlds::Preset("collapsed_block");
  spec.seed = 5;
  ExpectAgreement("collapsed_block", Eigen::Vector3d(0.0, 0.0, 10.0), 0.0,
                  worlds::Generate(spec).mjcf, 0.02);
}

TEST_F(StereoDepth, RubbleFieldPresetFromTenMetres) {
  worlds::WorldSpec spec = worlds::Preset("rubble_field");
  spec.seed = 5;
  ExpectAgreement("rubble_field", Eigen::Vector3d(3.0, -2.0, 10.0), 0.4,
                  worlds::Generate(spec).mjcf, 0.02);
}

TEST_F(StereoDepth, TexturedSlopeFromTenMetresHasNoPixelLocking) {
  // 4.4..5.6 px of disparity across the view: sgbm alone is off by up to ~0.2 px where
  // the true disparity is between whole pixels (median error 2.6% without refinement)
  ExpectAgreement("textured slope", Eigen::Vector3d(0.0, 0.0, 10.0), 0.3,
                  TexturedSlopeWorld(3, 0.15), 0.01);
}

}  // namespace
}  // namespace lander::render
