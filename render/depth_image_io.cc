#include "render/depth_image_io.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace lander::render {
namespace {

WriteResult Write(const std::string& path, const cv::Mat& image, const std::vector<int>& params) {
  try {
    if (cv::imwrite(path, image, params)) return {};
    return {WriteStatus::kWriteFailed, path + ": cannot write the image"};
  } catch (const std::exception& e) {
    // opencv throws for an unknown extension or a type the format cannot hold
    return {WriteStatus::kWriteFailed, path + ": " + e.what()};
  }
}

}  // namespace

const char* ToString(WriteStatus status) {
  switch (status) {
    case WriteStatus::kOk:
      return "ok";
    case WriteStatus::kBadImage:
      return "bad image";
    case WriteStatus::kWriteFailed:
      return "write failed";
  }
  return "unknown";
}

cv::Mat ColourMapDepth(const cv::Mat& depth, double d_min, double d_max) {
  cv::Mat scaled(depth.size(), CV_8U);
  cv::Mat invalid(depth.size(), CV_8U);
  const double span = d_max > d_min ? d_max - d_min : 1.0;
  for (int row = 0; row < depth.rows; ++row) {
    const float* z = depth.ptr<float>(row);
    uint8_t* s = scaled.ptr<uint8_t>(row);
    uint8_t* bad = invalid.ptr<uint8_t>(row);
    for (int col = 0; col < depth.cols; ++col) {
      const double u = (z[col] - d_min) / span;
      bad[col] = std::isnan(u) ? 255 : 0;
      // turbo runs blue (0) to red (255): near is red
      s[col] = bad[col] ? 0 : cv::saturate_cast<uint8_t>(255.0 * (1.0 - std::clamp(u, 0.0, 1.0)));
    }
  }
  cv::Mat colour;
  cv::applyColorMap(scaled, colour, cv::COLORMAP_TURBO);
  colour.setTo(cv::Scalar::all(0), invalid);
  return colour;
}

WriteResult WriteDepthTiff(const std::string& path, const cv::Mat& depth) {
  if (depth.empty() || depth.type() != CV_32F) {
    return {WriteStatus::kBadImage, path + ": a depth image must be non-empty CV_32F"};
  }
  // lossless: no compression keeps every float and needs no codec option
  return Write(path, depth, {cv::IMWRITE_TIFF_COMPRESSION, 1});
}

WriteResult WriteDepthPreviewPng(const std::string& path, const cv::Mat& depth, double d_min,
                                 double d_max) {
  if (depth.empty() || depth.type() != CV_32F) {
    return {WriteStatus::kBadImage, path + ": a depth image must be non-empty CV_32F"};
  }
  return Write(path, ColourMapDepth(depth, d_min, d_max), {});
}

WriteResult WriteImage(const std::string& path, const cv::Mat& image) {
  if (image.empty() || image.depth() != CV_8U) {
    return {WriteStatus::kBadImage, path + ": an image must be non-empty 8-bit"};
  }
  return Write(path, image, {});
}

}  // namespace lander::render
