#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace lander::montecarlo {

// tick positions at 1, 2 or 5 times a power of ten, about `count` of them over [lo, hi]
std::vector<double> NiceTicks(double lo, double hi, int count = 6);

// the i-th colour (BGR) of a palette that stays distinguishable for a handful of series
cv::Scalar SeriesColour(int i);

// a 2-d plot on an OpenCV image: a framed data area with ticks, tick labels, axis labels and a
// title around it; data coordinates map linearly into it (y up)
class Axes {
 public:
  // the image is `size`; margins leave room for labels
  Axes(cv::Size size, const std::string& title, const std::string& x_label,
       const std::string& y_label);

  void SetLimits(double x_lo, double x_hi, double y_lo, double y_hi);
  cv::Point ToPixel(double x, double y) const;
  cv::Rect data_area() const { return area_; }

  // frame, grid, ticks and labels; x_ticks overrides the numeric x ticks with category names at
  // x = 0, 1, ...
  void DrawFrame(const std::vector<std::string>& x_categories = {});
  void Polyline(const std::vector<double>& xs, const std::vector<double>& ys, cv::Scalar colour,
                int thickness = 2);
  void Bar(double x_lo, double x_hi, double y, cv::Scalar colour, bool filled);
  void ErrorBar(double x, double y_lo, double y_hi, cv::Scalar colour);
  void Dot(double x, double y, cv::Scalar colour, int radius = 5);
  void Cross(double x, double y, cv::Scalar colour, int half = 5);
  void VerticalLine(double x, cv::Scalar colour, const std::string& label);
  void Legend(const std::vector<std::string>& names, const std::vector<cv::Scalar>& colours);
  // draws a picture (BGR) stretched over the data rectangle [x_lo, x_hi] x [y_lo, y_hi]
  void Picture(const cv::Mat& bgr, double x_lo, double x_hi, double y_lo, double y_hi);

  cv::Mat& image() { return image_; }

 private:
  cv::Mat image_;
  cv::Rect area_;
  std::string title_, x_label_, y_label_;
  double x_lo_ = 0, x_hi_ = 1, y_lo_ = 0, y_hi_ = 1;
};

// a tick label: at most 4 significant digits, no trailing zeros
std::string TickLabel(double value);

}  // namespace lander::montecarlo
