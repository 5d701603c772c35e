// metric depth from the depth buffer against analytic scenes whose depth is known exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>

#include "render/camera_renderer.h"
#include "sim/vehicle_mjcf.h"
#include "tests/render/test_scene.h"

namespace lander::render {
namespace {

// the buffer holds d to 24 bits, and llvmpipe evaluates the projection in float32, whose
// rounding near d = 1 is also ~1 least-significant bit; 3 bits covers both with margin
constexpr double kBufferBits = 3.0;

double Tolerance(double z, const CameraRenderer& renderer) {
  return kBufferBits * DepthResolution(z, renderer.planes());
}

cv::Mat LeftDepth(TestScene& scene, CameraRenderer& renderer) {
  cv::Mat depth;
  const RenderResult r = renderer.Render(
      scene.data.get(), renderer.CameraId(sim::mjcf_names::kStereoLeft), nullptr, &depth);
  EXPECT_TRUE(r.ok()) << r.message;
  return depth;
}

TEST(RenderDepth, CameraFiveMetresAboveAPlaneReadsFiveEverywhere) {
  TestScene scene = MakeScene(sim::FlatWorld());
  CameraRenderer renderer(scene.model.get(), scene.camera.width, scene.camera.height);
  scene.PlaceLeftCamera(Eigen::Vector3d(0.3, -0.2, 5.0), 0.4);
  const cv::Mat depth = LeftDepth(scene, renderer);
  ASSERT_EQ(depth.type(), CV_32F);
  ASSERT_EQ(depth.size(), cv::Size(640, 480));
  // planar depth of a plane parallel to the image is the height in every pixel; nothing of the
  // vehicle itself is in view
  const double tolerance = Tolerance(5.0, renderer);
  EXPECT_LT(tolerance, 0.01);
  double worst = 0.0;
  for (int row = 0; row < depth.rows; ++row) {
    for (int col = 0; col < depth.cols; ++col) {
      const float z = depth.at<float>(row, col);
      ASSERT_TRUE(std::isfinite(z)) << row << "," << col;
      worst = std::max(worst, std::abs(z - 5.0));
    }
  }
  EXPECT_LE(worst, tolerance);
}

TEST(RenderDepth, DepthResolutionGrowsWithTheSquareOfDepth) {
  TestScene scene = MakeScene(sim::FlatWorld());
  CameraRenderer renderer(scene.model.get(), scene.camera.width, scene.camera.height);
  for (double h : {0.5, 2.0, 7.3, 12.0, 19.0}) {
    scene.PlaceLeftCamera(Eigen::Vector3d(-1.0, 2.0, h));
    const cv::Mat depth = LeftDepth(scene, renderer);
    double min_z, max_z;
    cv::minMaxLoc(depth, &min_z, &max_z);
    EXPECT_NEAR(min_z, h, Tolerance(h, renderer)) << "height " << h;
    EXPECT_NEAR(max_z, h, Tolerance(h, renderer)) << "height " << h;
  }
}

TEST(RenderDepth, BoxTopAtKnownHeightReadsExactly) {
  // top at 1.5 m, 2.4 m x 1.8 m; the camera above the top sees none of the box's sides, so every
  // pixel is either the top (3.5 m away) or the ground (5 m)
  TestScene scene =
      MakeScene(Geoms("<geom type=\"plane\" size=\"0 0 1\"/>\n"
                      "<geom type=\"box\" pos=\"0.4 -0.3 0.75\" size=\"1.2 0.9 0.75\"/>"));
  CameraRenderer renderer(scene.model.get(), scene.camera.width, scene.camera.height);
  scene.PlaceLeftCamera(Eigen::Vector3d(0.6, -0.4, 5.0));
  const cv::Mat depth = LeftDepth(scene, renderer);
  int top = 0, ground = 0;
  for (int row = 0; row < depth.rows; ++row) {
    for (int col = 0; col < depth.cols; ++col) {
      const float z = depth.at<float>(row, col);
      const bool on_top = z < 4.25;
      const double expected = on_top ? 3.5 : 5.0;
      ASSERT_NEAR(z, expected, Tolerance(expected, renderer)) << row << "," << col;
      ++(on_top ? top : ground);
    }
  }
  // the top covers (2 * 1.2 * f / 3.5) x (2 * 0.9 * f / 3.5) px with f = 415.7 px
  EXPECT_NEAR(top, (2.4 * 415.69 / 3.5) * (1.8 * 415.69 / 3.5), 0.02 * top);
  EXPECT_GT(ground, 0);
}

TEST(RenderDepth, NothingInViewIsNaN) {
  TestScene scene = MakeScene(Geoms(""));
  CameraRenderer renderer(scene.model.get(), scene.camera.width, scene.camera.height);
  scene.PlaceLeftCamera(Eigen::Vector3d(0, 0, 5));
  const cv::Mat depth = LeftDepth(scene, renderer);
  EXPECT_EQ(cv::countNonZero(depth == depth), 0);  // NaN is the only value unequal to itself
}

}  // namespace
}  // namespace lander::render
