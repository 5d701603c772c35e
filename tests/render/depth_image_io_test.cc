// writing depth for people and for tools: float tiff round trip, colour map.
#include "render/depth_image_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

namespace lander::render {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("lander_render_" + name)).string();
}

TEST(DepthImageIo, FloatTiffRoundTripsExactlyWithNaN) {
  cv::Mat depth(48, 64, CV_32F);
  for (int r = 0; r < depth.rows; ++r) {
    for (int c = 0; c < depth.cols; ++c) depth.at<float>(r, c) = 0.05f + 0.123457f * (r * 64 + c);
  }
  depth.at<float>(3, 4) = std::nanf("");
  const std::string path = TempPath("depth.tiff");
  ASSERT_TRUE(WriteDepthTiff(path, depth).ok());
  cv::Mat back = cv::imread(path, cv::IMREAD_UNCHANGED);
  std::filesystem::remove(path);
  ASSERT_EQ(back.type(), CV_32F);
  ASSERT_EQ(back.size(), depth.size());
  EXPECT_TRUE(std::isnan(back.at<float>(3, 4)));
  back.at<float>(3, 4) = depth.at<float>(3, 4) = 0.0f;
  EXPECT_EQ(cv::norm(back, depth, cv::NORM_INF), 0.0);
}

TEST(DepthImageIo, ColourMapShowsNearWarmFarCoolInvalidBlack) {
  const cv::Mat depth = (cv::Mat_<float>(1, 3) << 0.5f, 19.0f, std::nanf(""));
  const cv::Mat colour = ColourMapDepth(depth, 0.05, 20.0);
  ASSERT_EQ(colour.type(), CV_8UC3);
  const cv::Vec3b near = colour.at<cv::Vec3b>(0, 0), far = colour.at<cv::Vec3b>(0, 1);
  EXPECT_GT(near[2], near[0]);  // red over blue
  EXPECT_GT(far[0], far[2]);    // blue over red
  EXPECT_EQ(colour.at<cv::Vec3b>(0, 2), cv::Vec3b(0, 0, 0));
}

TEST(DepthImageIo, BadInputsAndPathsAreReported) {
  EXPECT_EQ(WriteDepthTiff(TempPath("x.tiff"), cv::Mat(4, 4, CV_8U)).status,
            WriteStatus::kBadImage);
  const WriteResult r =
      WriteDepthPreviewPng("/nonexistent_dir/depth.png", cv::Mat(4, 4, CV_32F, 1.0f), 0.05, 20);
  EXPECT_EQ(r.status, WriteStatus::kWriteFailed);
  EXPECT_NE(r.message.find("/nonexistent_dir/depth.png"), std::string::npos);
  const std::string png = TempPath("left.png");
  EXPECT_TRUE(WriteImage(png, cv::Mat(4, 4, CV_8UC3, cv::Scalar(1, 2, 3))).ok());
  EXPECT_EQ(cv::imread(png).at<cv::Vec3b>(0, 0), cv::Vec3b(1, 2, 3));
  std::filesystem::remove(png);
}

}  // namespace
}  // namespace lander::render
