#include "autonomy/estimation/stereo_vo.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "tests/estimation/textured_ground.h"

namespace lander::estimation {
namespace {

using testing::TexturedGround;

// a downward camera (image top towards +x) at p_W
Eigen::Isometry3d DownwardCamera(const Eigen::Vector3d& p_W) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = -Eigen::Vector3d::UnitY();
  T.linear().col(1) = -Eigen::Vector3d::UnitX();
  T.linear().col(2) = -Eigen::Vector3d::UnitZ();
  T.translation() = p_W;
  return T;
}

msgs::StereoFrame Frame(const TexturedGround& ground, const Eigen::Isometry3d& T_W_C,
                        double baseline) {
  return ground.Frame(0.0, T_W_C, Eigen::Isometry3d::Identity(), baseline);
}

std::string SourceName(const ::testing::TestParamInfo<VoPointSource>& info) {
  return info.param == VoPointSource::kDepthImage ? "DepthImage" : "RowSearch";
}

StereoVoOptions WithSource(VoPointSource source) {
  StereoVoOptions options;
  options.point_source = source;
  return options;
}

class StereoVoSource : public ::testing::TestWithParam<VoPointSource> {};

TEST(StereoVo, OptionsValidation) {
  EXPECT_EQ(StereoVoOptions{}.Validate(), "");
  StereoVoOptions o;
  o.min_inliers = 2;
  EXPECT_NE(o.Validate().find("min_inliers"), std::string::npos);
  o = StereoVoOptions{};
  o.ratio = 0.0;
  EXPECT_NE(o.Validate().find("ratio"), std::string::npos);
  o = StereoVoOptions{};
  o.max_disparity = 300;
  EXPECT_NE(o.Validate().find("max_disparity"), std::string::npos);
  o = StereoVoOptions{};
  o.search_radius = -1.0;
  EXPECT_NE(o.Validate().find("search_radius"), std::string::npos);
  o = StereoVoOptions{};
  o.max_depth_spread = 0.0;
  EXPECT_NE(o.Validate().find("max_depth_spread"), std::string::npos);
}

// a 10 m flight at 10 m altitude (twice the paper's 0.5 m/s survey speed at 20 Hz): chaining the
// keyframe-relative poses must reproduce the travelled distance within 2%
TEST_P(StereoVoSource, RelativeTranslationErrorOverTexturedGroundIsBelowTwoPercent) {
  const TexturedGround ground(true);
  StereoVo vo{WithSource(GetParam())};
  const double step = 0.05;  // m per frame: 1 m/s at 20 Hz
  const int frames = 200;
  Eigen::Isometry3d T_W_Ckf = DownwardCamera({0, 0, 10});  // world pose of the current keyframe
  Eigen::Isometry3d T_W_C_estimate = T_W_Ckf;
  int tracked = 0;
  for (int k = 0; k <= frames; ++k) {
    const Eigen::Isometry3d T_W_C = DownwardCamera({k * step, 0.3 * std::sin(0.04 * k), 10.0});
    const VoResult r = vo.Track(Frame(ground, T_W_C, 0.12));
    ASSERT_NE(r.status, VoStatus::kFailed) << k << ": " << r.message;
    if (r.status == VoStatus::kTracking) {
      ++tracked;
      T_W_C_estimate = T_W_Ckf * r.T_Ckf_C;
      if (r.became_keyframe >= 0) T_W_Ckf = T_W_C_estimate;
    }
  }
  const Eigen::Isometry3d T_W_C_true =
      DownwardCamera({frames * step, 0.3 * std::sin(0.04 * frames), 10.0});
  const double distance = frames * step;
  const double error = (T_W_C_estimate.translation() - T_W_C_true.translation()).norm();
  std::printf("  measured: %d frames tracked, end-point error %.3f m over %.1f m (%.2f%%)\n",
              tracked, error, distance, 100.0 * error / distance);
  EXPECT_EQ(tracked, frames);
  EXPECT_LT(error, 0.02 * distance);
}

TEST_P(StereoVoSource, TexturelessGroundIsAFailureNotAWrongPose) {
  const TexturedGround ground(false);
  StereoVo vo{WithSource(GetParam())};
  for (int k = 0; k < 5; ++k) {
    const VoResult r = vo.Track(Frame(ground, DownwardCamera({0.025 * k, 0, 10}), 0.12));
    EXPECT_EQ(r.status, VoStatus::kFailed) << r.message;
  }
}

TEST_P(StereoVoSource, RecoversWithANewKeyframeAfterLosingTexture) {
  const TexturedGround textured(true), blank(false);
  StereoVo vo{WithSource(GetParam())};
  EXPECT_EQ(vo.Track(Frame(textured, DownwardCamera({0, 0, 10}), 0.12)).status,
            VoStatus::kNewKeyframe);
  EXPECT_EQ(vo.Track(Frame(blank, DownwardCamera({0.025, 0, 10}), 0.12)).status, VoStatus::kFailed);
  EXPECT_EQ(vo.Track(Frame(textured, DownwardCamera({0.05, 0, 10}), 0.12)).status,
            VoStatus::kNewKeyframe);
  // then it tracks again from the new keyframe at x = 0.05 m
  VoResult r;
  for (int k = 3; k <= 12; ++k)
    r = vo.Track(Frame(textured, DownwardCamera({0.025 * k, 0, 10}), 0.12));
  ASSERT_EQ(r.status, VoStatus::kTracking) << r.message;
  // 0.25 m along +x_W, which is -y of the downward camera (its image top points along +x_W)
  EXPECT_NEAR(r.T_Ckf_C.translation().y(), -0.25, 0.02);
  EXPECT_NEAR(r.T_Ckf_C.translation().x(), 0.0, 0.02);
  EXPECT_NEAR(r.T_Ckf_C.translation().z(), 0.0, 0.02);
}

// the source the frame lacks is a failure with its reason, not a crash or a wrong pose
TEST_P(StereoVoSource, AFrameWithoutItsPointSourceFails) {
  const TexturedGround ground(true);
  StereoVo vo{WithSource(GetParam())};
  msgs::StereoFrame frame = Frame(ground, DownwardCamera({0, 0, 10}), 0.12);
  if (GetParam() == VoPointSource::kDepthImage) {
    frame.depth.release();
  } else {
    frame.right.release();
  }
  const VoResult r = vo.Track(frame);
  EXPECT_EQ(r.status, VoStatus::kFailed);
  EXPECT_NE(r.message.find(GetParam() == VoPointSource::kDepthImage ? "depth" : "right"),
            std::string::npos)
      << r.message;
}

// a keypoint on an occlusion edge has no single depth: a step of 2 m under half the image
// leaves the keypoints along it without points, the rest keep theirs
TEST(StereoVo, DepthImageSkipsKeypointsOnOcclusionEdges) {
  const TexturedGround ground(true);
  msgs::StereoFrame frame = Frame(ground, DownwardCamera({0, 0, 10}), 0.12);
  StereoVo flat{WithSource(VoPointSource::kDepthImage)};
  const VoResult plain = flat.Track(frame);
  ASSERT_EQ(plain.status, VoStatus::kNewKeyframe) << plain.message;
  frame.depth(cv::Rect(0, 0, frame.depth.cols / 2, frame.depth.rows)) -= 2.0f;
  StereoVo stepped{WithSource(VoPointSource::kDepthImage)};
  const VoResult r = stepped.Track(frame);
  ASSERT_EQ(r.status, VoStatus::kNewKeyframe) << r.message;
  EXPECT_EQ(r.features, plain.features);  // the same image: the same keypoints
  std::printf("  measured: %d of %d keypoints have a point, %d with the step\n",
              plain.keyframe_points, plain.features, r.keyframe_points);
  EXPECT_LT(r.keyframe_points, plain.keyframe_points);
  // the edge's 3 px strip is half a percent of the image; keypoints may crowd there a little
  EXPECT_GE(r.keyframe_points, 0.97 * plain.keyframe_points);
}

INSTANTIATE_TEST_SUITE_P(Sources, StereoVoSource,
                         ::testing::Values(VoPointSource::kDepthImage, VoPointSource::kRowSearch),
                         SourceName);

}  // namespace
}  // namespace lander::estimation
