#include "app/run/costmap_images.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

namespace lander::run {

cv::Mat Colourise(const cv::Mat& map, bool image_aligned) {
  cv::Mat finite = map == map;  // NaN != NaN
  double lo = 0.0, hi = 0.0;
  if (cv::countNonZero(finite) > 0) cv::minMaxLoc(map, &lo, &hi, nullptr, nullptr, finite);
  cv::Mat grey;
  const double scale = hi > lo ? 255.0 / (hi - lo) : 0.0;
  map.convertTo(grey, CV_8U, scale, hi > lo ? -lo * scale : 255.0);
  cv::Mat colour;
  cv::applyColorMap(grey, colour, cv::COLORMAP_JET);
  colour.setTo(cv::Scalar::all(0), ~finite);
  if (!image_aligned) cv::resize(colour, colour, cv::Size(), 8.0, 8.0, cv::INTER_NEAREST);
  return colour;
}

cv::Mat DrawSites(const cv::Mat& depth, const perception::FrameInput& in,
                  const perception::PipelineResult& result) {
  cv::Mat finite = depth == depth, grey, canvas;
  double lo = 0.0, hi = 1.0;
  if (cv::countNonZero(finite) > 0) cv::minMaxLoc(depth, &lo, &hi, nullptr, nullptr, finite);
  const double scale = hi > lo ? -200.0 / (hi - lo) : 0.0;
  depth.convertTo(grey, CV_8U, scale, 230.0 - lo * scale);
  grey.setTo(0, ~finite);
  cv::cvtColor(grey, canvas, cv::COLOR_GRAY2BGR);
  for (const perception::DenseSite& d : result.frame.dense)
    if (std::isfinite(d.pixel.x))
      cv::circle(canvas, d.pixel, 1, cv::Scalar(255, 160, 0), cv::FILLED);
  const Eigen::Isometry3d T_C_W = in.T_W_C.inverse();
  const double f = std::max(in.intrinsics.fx, in.intrinsics.fy);
  for (const perception::LandingSite& s : result.clusters.sites) {
    const Eigen::Vector3d p_C = T_C_W * s.p_W;
    if (p_C.z() <= 0.0) continue;
    const cv::Point2d pixel(in.intrinsics.fx * p_C.x() / p_C.z() + in.intrinsics.cx,
                            in.intrinsics.fy * p_C.y() / p_C.z() + in.intrinsics.cy);
    const int radius =
        std::max(2, static_cast<int>(std::lround(f * in.footprint_radius / p_C.z())));
    cv::circle(canvas, pixel, radius, cv::Scalar(0, 0, 255), 2, cv::LINE_AA);
    cv::putText(canvas, std::to_string(s.id), pixel + cv::Point2d(radius + 2, 0),
                cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 255, 255), 1, cv::LINE_AA);
  }
  return canvas;
}

}  // namespace lander::run
