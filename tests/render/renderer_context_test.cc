// several renderers in one process, each with its own gl context, taking turns.
#include <gtest/gtest.h>

#include <memory>
#include <opencv2/core.hpp>

#include "render/camera_renderer.h"
#include "sim/vehicle_mjcf.h"
#include "tests/render/test_scene.h"

namespace lander::render {
namespace {

double CentreDepth(TestScene& scene, CameraRenderer& renderer) {
  cv::Mat depth;
  const RenderResult r = renderer.Render(
      scene.data.get(), renderer.CameraId(sim::mjcf_names::kStereoLeft), nullptr, &depth);
  EXPECT_TRUE(r.ok()) << r.message;
  return depth.at<float>(240, 320);
}

TEST(RendererContexts, TwoRenderersOfTwoModelsTakeTurns) {
  // a box top at 2 m in one world, bare ground in the other
  TestScene plain = MakeScene(sim::FlatWorld());
  TestScene boxed =
      MakeScene(Geoms("<geom type=\"plane\" size=\"0 0 1\"/>\n"
                      "<geom type=\"box\" pos=\"0 0 1\" size=\"3 3 1\"/>"));
  plain.PlaceLeftCamera(Eigen::Vector3d(0, 0, 6));
  boxed.PlaceLeftCamera(Eigen::Vector3d(0, 0, 6));
  auto a = std::make_unique<CameraRenderer>(plain.model.get(), 640, 480);
  CameraRenderer b(boxed.model.get(), 640, 480);
  for (int turn = 0; turn < 3; ++turn) {
    EXPECT_NEAR(CentreDepth(plain, *a), 6.0, 1e-3);
    EXPECT_NEAR(CentreDepth(boxed, b), 4.0, 1e-3);
  }
  // one renderer going away leaves the other working
  a.reset();
  EXPECT_NEAR(CentreDepth(boxed, b), 4.0, 1e-3);
}

TEST(RendererContexts, ColourWithShadowsAndDepthWithoutAgree) {
  // a shadow-casting light: colour takes a separate pass, depth must still be the geometry
  TestScene scene = MakeScene(
      Geoms("<light directional=\"true\" pos=\"0 0 20\" dir=\"0.4 0 -1\" castshadow=\"true\"/>\n"
            "<geom type=\"plane\" size=\"0 0 1\"/>\n"
            "<geom type=\"box\" pos=\"0 0 0.5\" size=\"0.5 0.5 0.5\"/>"));
  scene.PlaceLeftCamera(Eigen::Vector3d(0, 0, 5));
  CameraRenderer renderer(scene.model.get(), 640, 480);
  cv::Mat bgr, depth, depth_only;
  const int camera = renderer.CameraId(sim::mjcf_names::kStereoLeft);
  ASSERT_TRUE(renderer.Render(scene.data.get(), camera, &bgr, &depth).ok());
  ASSERT_TRUE(renderer.Render(scene.data.get(), camera, nullptr, &depth_only).ok());
  EXPECT_EQ(cv::norm(depth, depth_only, cv::NORM_INF), 0.0);
  EXPECT_NEAR(depth.at<float>(240, 320), 4.0, 1e-3);
  EXPECT_EQ(bgr.type(), CV_8UC3);
  EXPECT_GT(cv::norm(bgr, cv::NORM_INF), 0.0);  // something lit was drawn
}

TEST(RendererContexts, UnknownCameraIsReportedNotThrown) {
  TestScene scene = MakeScene(sim::FlatWorld());
  CameraRenderer renderer(scene.model.get(), 640, 480);
  cv::Mat bgr;
  const RenderResult r = renderer.Render(scene.data.get(), scene.model->ncam, &bgr, nullptr);
  EXPECT_EQ(r.status, RenderStatus::kNoSuchCamera);
  EXPECT_FALSE(r.message.empty());
  EXPECT_THROW(renderer.CameraId("nope"), std::runtime_error);
}

}  // namespace
}  // namespace lander::render
