// the stereo rig's frame: geometry read from the model, depth modes, clipping, noise, seeds.
#include "render/stereo_rig.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <opencv2/core.hpp>

#include "sim/vehicle_mjcf.h"
#include "tests/render/test_scene.h"
#include "tests/render/textured_world.h"

namespace lander::render {
namespace {

StereoRigOptions Mode(DepthMode mode) {
  StereoRigOptions options;
  options.depth_mode = mode;
  return options;
}

int CountValid(const cv::Mat& depth) { return cv::countNonZero(depth == depth); }

TEST(StereoRig, FrameCarriesTheModelsGeometry) {
  sim::StereoCameraOptions camera;
  camera.baseline = 0.15;
  camera.fovy_deg = 50.0;
  TestScene scene = MakeScene(sim::FlatWorld(), camera);
  scene.PlaceLeftCamera(Eigen::Vector3d(1, 2, 6), 0.7);
  StereoRig rig(scene.model.get(), camera, StereoRigOptions{}, 0);
  const StereoRenderResult result = rig.Render(scene.data.get(), 1.25);
  ASSERT_TRUE(result.status.ok()) << result.status.message;
  const msgs::StereoFrame& f = result.frame;
  EXPECT_EQ(f.t, 1.25);
  EXPECT_EQ(f.left.type(), CV_8UC3);
  EXPECT_EQ(f.right.type(), CV_8UC3);
  EXPECT_EQ(f.left.size(), cv::Size(640, 480));
  EXPECT_EQ(f.right.size(), cv::Size(640, 480));
  EXPECT_EQ(f.depth.type(), CV_32F);
  EXPECT_EQ(f.depth.size(), cv::Size(640, 480));
  EXPECT_NEAR(f.baseline, 0.15, 1e-12);
  EXPECT_NEAR(f.intrinsics.fy, 240.0 / std::tan(25.0 * M_PI / 180.0), 1e-9);
  EXPECT_EQ(f.intrinsics.fx, f.intrinsics.fy);
  EXPECT_EQ(f.intrinsics.width, 640);
  EXPECT_EQ(f.intrinsics.height, 480);

  // T_B_C is the left site in the body: composing it with the body pose gives the site in W
  const int body = sim::RequireId(scene.model.get(), mjOBJ_BODY, sim::mjcf_names::kVehicleBody);
  Eigen::Isometry3d T_W_B = Eigen::Isometry3d::Identity();
  T_W_B.linear() =
      Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(scene.data->xmat + 9 * body);
  T_W_B.translation() = Eigen::Map<const Eigen::Vector3d>(scene.data->xpos + 3 * body);
  const Eigen::Isometry3d T_W_C = scene.SiteInWorld(sim::mjcf_names::kStereoLeft);
  EXPECT_LT(((T_W_B * f.T_B_C).matrix() - T_W_C.matrix()).cwiseAbs().maxCoeff(), 1e-12);
  // the optical axis of the downward camera points down, and the right camera is +B along x_C
  EXPECT_NEAR(T_W_C.linear().col(2).z(), -1.0, 1e-12);
  const Eigen::Vector3d right_C =
      T_W_C.inverse() * scene.SiteInWorld(sim::mjcf_names::kStereoRight).translation();
  EXPECT_LT((right_C - Eigen::Vector3d(0.15, 0, 0)).norm(), 1e-12);
}

TEST(StereoRig, GroundTruthDepthIsClippedToTheValidRange) {
  TestScene scene = MakeScene(sim::FlatWorld());
  StereoRig rig(scene.model.get(), scene.camera, StereoRigOptions{}, 0);
  scene.PlaceLeftCamera(Eigen::Vector3d(0, 0, 25.0));  // beyond d_max = 20 m
  EXPECT_EQ(CountValid(rig.Render(scene.data.get(), 0).frame.depth), 0);
  scene.PlaceLeftCamera(Eigen::Vector3d(0, 0, 19.0));
  EXPECT_EQ(CountValid(rig.Render(scene.data.get(), 0).frame.depth), 640 * 480);

  StereoRigOptions near;
  near.d_min = 3.0;
  StereoRig near_rig(scene.model.get(), scene.camera, near, 0);
  scene.PlaceLeftCamera(Eigen::Vector3d(0, 0, 2.0));  // closer than d_min
  EXPECT_EQ(CountValid(near_rig.Render(scene.data.get(), 0).frame.depth), 0);
}

// sample mean and standard deviation of the valid pixels
std::pair<double, double> Moments(const cv::Mat& depth) {
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (int row = 0; row < depth.rows; ++row) {
    for (int col = 0; col < depth.cols; ++col) {
      const double z = depth.at<float>(row, col);
      if (std::isnan(z)) continue;
      sum += z;
      sum2 += z * z;
      ++n;
    }
  }
  const double mean = sum / n;
  return {mean, std::sqrt((sum2 - n * mean * mean) / (n - 1))};
}

TEST(StereoRig, GroundTruthNoiseHasTheModelsStatistics) {
  TestScene scene = MakeScene(sim::FlatWorld());
  StereoRig rig(scene.model.get(), scene.camera, Mode(DepthMode::kGroundTruthNoise), 11);
  const DepthNoiseOptions model;
  const double n = 640.0 * 480.0;
  for (double h : {1.5, 5.0, 9.0}) {
    scene.PlaceLeftCamera(Eigen::Vector3d(0, 0, h));
    const auto [mean, sd] = Moments(rig.Render(scene.data.get(), 0).frame.depth);
    const double sigma = model.Sigma(h);
    // unbiased, and spread as Nguyen's sigma_z: 5 standard errors of the estimates
    EXPECT_NEAR(mean, h, 5.0 * sigma / std::sqrt(n)) << "height " << h;
    EXPECT_NEAR(sd, sigma, 5.0 * sigma / std::sqrt(2.0 * n)) << "height " << h;
  }
  EXPECT_NEAR(model.Sigma(0.4), 0.0012, 1e-15);
  EXPECT_NEAR(model.Sigma(5.0), 0.0012 + 0.0019 * 4.6 * 4.6, 1e-15);
}

TEST(StereoRig, GroundTruthNoiseIsGaussian) {
  TestScene scene = MakeScene(sim::FlatWorld());
  StereoRig rig(scene.model.get(), scene.camera, Mode(DepthMode::kGroundTruthNoise), 5);
  scene.PlaceLeftCamera(Eigen::Vector3d(0, 0, 4.0));
  const cv::Mat depth = rig.Render(scene.data.get(), 0).frame.depth;
  const double sigma = DepthNoiseOptions{}.Sigma(4.0);
  int within_one = 0, within_two = 0;
  for (int row = 0; row < depth.rows; ++row) {
    for (int col = 0; col < depth.cols; ++col) {
      const double k = std::abs(depth.at<float>(row, col) - 4.0) / sigma;
      within_one += k <= 1.0;
      within_two += k <= 2.0;
    }
  }
  const double n = depth.total();
  EXPECT_NEAR(within_one / n, 0.6827, 0.005);
  EXPECT_NEAR(within_two / n, 0.9545, 0.003);
}

bool SameBytes(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && a.isContinuous() && b.isContinuous() &&
         std::memcmp(a.data, b.data, a.total() * a.elemSize()) == 0;
}

TEST(StereoRig, SameSeedSameBytesOtherSeedOtherNoise) {
  TestScene scene = MakeScene(sim::FlatWorld());
  scene.PlaceLeftCamera(Eigen::Vector3d(0.5, 0.5, 6.0), 0.2);
  const StereoRigOptions options = Mode(DepthMode::kGroundTruthNoise);
  StereoRig a(scene.model.get(), scene.camera, options, 42);
  StereoRig b(scene.model.get(), scene.camera, options, 42);
  StereoRig c(scene.model.get(), scene.camera, options, 43);
  for (int frame = 0; frame < 2; ++frame) {
    const msgs::StereoFrame fa = a.Render(scene.data.get(), 0).frame;
    const msgs::StereoFrame fb = b.Render(scene.data.get(), 0).frame;
    const msgs::StereoFrame fc = c.Render(scene.data.get(), 0).frame;
    EXPECT_TRUE(SameBytes(fa.left, fb.left));
    EXPECT_TRUE(SameBytes(fa.right, fb.right));
    EXPECT_TRUE(SameBytes(fa.depth, fb.depth));
    EXPECT_FALSE(SameBytes(fa.left, fc.left));  // the image noise is seeded too
    EXPECT_FALSE(SameBytes(fa.depth, fc.depth));
  }
}

// without image noise the views are the render alone, whatever the seed; the depth noise still
// draws from the seed
TEST(StereoRig, WithoutImageNoiseTheViewsDoNotDependOnTheSeed) {
  TestScene scene = MakeScene(sim::FlatWorld());
  scene.PlaceLeftCamera(Eigen::Vector3d(0.5, 0.5, 6.0), 0.2);
  StereoRigOptions options = Mode(DepthMode::kGroundTruthNoise);
  options.image_noise.enabled = false;
  StereoRig a(scene.model.get(), scene.camera, options, 42);
  StereoRig c(scene.model.get(), scene.camera, options, 43);
  const msgs::StereoFrame fa = a.Render(scene.data.get(), 0).frame;
  const msgs::StereoFrame fc = c.Render(scene.data.get(), 0).frame;
  EXPECT_TRUE(SameBytes(fa.left, fc.left));
  EXPECT_FALSE(SameBytes(fa.depth, fc.depth));
}

TEST(StereoRig, FramesDoNotShareImageMemory) {
  TestScene scene = MakeScene(sim::FlatWorld());
  scene.PlaceLeftCamera(Eigen::Vector3d(0, 0, 3.0));
  StereoRig rig(scene.model.get(), scene.camera, StereoRigOptions{}, 0);
  const msgs::StereoFrame first = rig.Render(scene.data.get(), 0).frame;
  const cv::Mat kept = first.depth.clone();
  scene.PlaceLeftCamera(Eigen::Vector3d(0, 0, 7.0));
  const msgs::StereoFrame second = rig.Render(scene.data.get(), 0).frame;
  EXPECT_NE(first.left.data, second.left.data);
  EXPECT_TRUE(SameBytes(first.depth, kept));  // a later frame leaves an earlier one alone
  EXPECT_NEAR(second.depth.at<float>(240, 320), 7.0, 1e-3);
}

// without right_view the gt modes render the left view alone; the stereo mode needs the pair and
// renders it anyway
TEST(StereoRig, RightViewOnlyWhenNeeded) {
  TestScene scene = MakeScene(StereoTestWorld());
  scene.PlaceLeftCamera(Eigen::Vector3d(0.0, 0.0, 10.0));
  for (DepthMode mode :
       {DepthMode::kGroundTruth, DepthMode::kGroundTruthNoise, DepthMode::kStereo}) {
    StereoRigOptions options;
    options.depth_mode = mode;
    options.right_view = false;
    StereoRig rig(scene.model.get(), scene.camera, options, 0);
    const StereoRenderResult r = rig.Render(scene.data.get(), 0.0);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_EQ(r.frame.right.empty(), mode != DepthMode::kStereo) << static_cast<int>(mode);
    EXPECT_FALSE(r.frame.left.empty());
    EXPECT_FALSE(r.frame.depth.empty());
  }
}

TEST(StereoRig, ModelWithoutTheRigIsRejected) {
  const sim::ModelPtr model = sim::LoadMjcf(
      "<mujoco><visual><global offwidth=\"640\" offheight=\"480\"/></visual>"
      "<worldbody><camera name=\"other\"/></worldbody></mujoco>",
      {}, "no rig");
  try {
    StereoRig rig(model.get(), sim::StereoCameraOptions{}, StereoRigOptions{}, 0);
    FAIL() << "accepted a model without a stereo rig";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(sim::mjcf_names::kStereoLeft), std::string::npos)
        << e.what();
  }
}

TEST(StereoRig, CameraOptionsThatDisagreeWithTheModelAreRejected) {
  TestScene scene = MakeScene(sim::FlatWorld());
  sim::StereoCameraOptions other = scene.camera;
  other.baseline = 0.2;
  EXPECT_THROW(StereoRig(scene.model.get(), other, StereoRigOptions{}, 0), std::runtime_error);
  other = scene.camera;
  other.width = 800;  // larger than the model's off-screen buffer
  EXPECT_THROW(StereoRig(scene.model.get(), other, StereoRigOptions{}, 0), std::invalid_argument);
}

}  // namespace
}  // namespace lander::render
