// the depth-buffer arithmetic, on values whose depth is known in closed form.
#include "render/depth_buffer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "render/depth_clip.h"

namespace lander::render {
namespace {

const DepthPlanes kPlanes{0.04, 60.0};

// what OpenGL stores for planar depth z
double BufferValue(double z) {
  return (1.0 / kPlanes.near - 1.0 / z) / (1.0 / kPlanes.near - 1.0 / kPlanes.far);
}

TEST(DepthBuffer, PlanarDepthInvertsTheProjection) {
  EXPECT_DOUBLE_EQ(PlanarDepth(0.0, kPlanes), kPlanes.near);
  EXPECT_NEAR(PlanarDepth(1.0, kPlanes), kPlanes.far, 1e-9);
  for (double z : {0.05, 0.5, 3.0, 10.0, 20.0, 59.0}) {
    EXPECT_NEAR(PlanarDepth(BufferValue(z), kPlanes), z, 1e-12 * z * z / kPlanes.near);
  }
}

TEST(DepthBuffer, ResolutionIsTheDerivativeTimesOneBit) {
  for (double z : {1.0, 5.0, 10.0, 20.0}) {
    const double d = BufferValue(z);
    const double numeric = PlanarDepth(d + kDepthBufferStep, kPlanes) - PlanarDepth(d, kPlanes);
    EXPECT_NEAR(DepthResolution(z, kPlanes), numeric, 1e-3 * numeric);
  }
  // a 24-bit buffer with these planes resolves 5 m to better than 0.1 mm, 20 m to ~0.6 mm
  EXPECT_LT(DepthResolution(5.0, kPlanes), 1e-4);
  EXPECT_LT(DepthResolution(20.0, kPlanes), 6e-4);
}

TEST(DepthBuffer, LinearizeFlipsRowsAndMarksTheFarPlaneInvalid) {
  // 2 x 3 buffer, bottom row first as gl reads it
  const std::vector<float> buffer = {static_cast<float>(BufferValue(2.0)), 1.0f, 0.0f,
                                     static_cast<float>(BufferValue(7.0)), 0.5f, 1.0f};
  const cv::Mat depth = LinearizeDepth(buffer.data(), 3, 2, kPlanes);
  ASSERT_EQ(depth.type(), CV_32F);
  EXPECT_NEAR(depth.at<float>(0, 0), 7.0, 1e-4);  // top row is the buffer's last row
  EXPECT_NEAR(depth.at<float>(0, 1), PlanarDepth(0.5, kPlanes), 1e-6);
  EXPECT_TRUE(std::isnan(depth.at<float>(0, 2)));
  EXPECT_NEAR(depth.at<float>(1, 0), 2.0, 1e-5);
  EXPECT_TRUE(std::isnan(depth.at<float>(1, 1)));
  EXPECT_FLOAT_EQ(depth.at<float>(1, 2), 0.04f);
}

TEST(DepthBuffer, ClipMarksOutOfRangeAndKeepsNaN) {
  cv::Mat depth = (cv::Mat_<float>(1, 5) << 0.01f, 0.05f, 10.0f, 20.0f, 20.5f);
  depth.at<float>(0, 2) = std::nanf("");
  ClipDepth(0.05, 20.0, &depth);
  EXPECT_TRUE(std::isnan(depth.at<float>(0, 0)));
  EXPECT_EQ(depth.at<float>(0, 1), 0.05f);
  EXPECT_TRUE(std::isnan(depth.at<float>(0, 2)));
  EXPECT_EQ(depth.at<float>(0, 3), 20.0f);
  EXPECT_TRUE(std::isnan(depth.at<float>(0, 4)));
}

}  // namespace
}  // namespace lander::render
