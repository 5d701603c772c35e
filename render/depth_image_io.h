#pragma once

#include <opencv2/core/mat.hpp>
#include <string>

namespace lander::render {

enum class WriteStatus { kOk, kBadImage, kWriteFailed };
const char* ToString(WriteStatus status);

struct WriteResult {
  WriteStatus status = WriteStatus::kOk;
  std::string message;  // names the file and the problem when not ok

  bool ok() const { return status == WriteStatus::kOk; }
};

// a depth image (CV_32F, m, NaN invalid) for people: turbo colours from red at d_min to blue at
// d_max, invalid pixels black; CV_8UC3 BGR
cv::Mat ColourMapDepth(const cv::Mat& depth, double d_min, double d_max);

// the depth image as a 32-bit float tiff, NaN kept, metres exact
WriteResult WriteDepthTiff(const std::string& path, const cv::Mat& depth);

// ColourMapDepth(depth, d_min, d_max) as a png
WriteResult WriteDepthPreviewPng(const std::string& path, const cv::Mat& depth, double d_min,
                                 double d_max);

// any 8-bit image (e.g. a stereo frame's left or right view) in the format its extension names
WriteResult WriteImage(const std::string& path, const cv::Mat& image);

}  // namespace lander::render
