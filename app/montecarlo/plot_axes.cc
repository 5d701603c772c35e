#include "app/montecarlo/plot_axes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace lander::montecarlo {
namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
const cv::Scalar kInk(40, 40, 40);
const cv::Scalar kGrid(225, 225, 225);

void Text(cv::Mat& image, const std::string& text, cv::Point anchor, double scale, double align_x,
          double align_y, int thickness = 1) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, scale, thickness, &baseline);
  const cv::Point origin(anchor.x - static_cast<int>(align_x * size.width),
                         anchor.y + static_cast<int>((1.0 - align_y) * size.height));
  cv::putText(image, text, origin, kFont, scale, kInk, thickness, cv::LINE_AA);
}

}  // namespace

std::vector<double> NiceTicks(double lo, double hi, int count) {
  std::vector<double> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return ticks;
  const double raw = (hi - lo) / std::max(1, count);
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = power;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * power;
    if (step >= raw) break;
  }
  const double first = std::ceil(lo / step - 1e-9) * step;
  for (double t = first; t <= hi + 1e-9 * step; t += step)
    ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  return ticks;
}

cv::Scalar SeriesColour(int i) {
  // tableau-like, BGR
  static const cv::Scalar palette[] = {{180, 119, 31},  {14, 127, 255},  {44, 160, 44},
                                       {40, 39, 214},   {189, 103, 148}, {75, 86, 140},
                                       {194, 119, 227}, {127, 127, 127}};
  return palette[i % 8];
}

std::string TickLabel(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.4g", value);
  return text;
}

Axes::Axes(cv::Size size, const std::string& title, const std::string& x_label,
           const std::string& y_label)
    : image_(size, CV_8UC3, cv::Scalar(255, 255, 255)),
      area_(90, 50, size.width - 90 - 30, size.height - 50 - 75),
      title_(title),
      x_label_(x_label),
      y_label_(y_label) {}

void Axes::SetLimits(double x_lo, double x_hi, double y_lo, double y_hi) {
  x_lo_ = x_lo;
  x_hi_ = x_hi > x_lo ? x_hi : x_lo + 1.0;
  y_lo_ = y_lo;
  y_hi_ = y_hi > y_lo ? y_hi : y_lo + 1.0;
}

cv::Point Axes::ToPixel(double x, double y) const {
  const double u = (x - x_lo_) / (x_hi_ - x_lo_), v = (y - y_lo_) / (y_hi_ - y_lo_);
  return {area_.x + static_cast<int>(std::lround(u * area_.width)),
          area_.y + area_.height - static_cast<int>(std::lround(v * area_.height))};
}

void Axes::DrawFrame(const std::vector<std::string>& x_categories) {
  const int bottom = area_.y + area_.height;
  if (x_categories.empty()) {
    for (double t : NiceTicks(x_lo_, x_hi_)) {
      const int x = ToPixel(t, y_lo_).x;
      cv::line(image_, {x, area_.y}, {x, bottom}, kGrid, 1);
      cv::line(image_, {x, bottom}, {x, bottom + 5}, kInk, 1);
      Text(image_, TickLabel(t), {x, bottom + 9}, 0.45, 0.5, 0.0);
    }
  } else {
    for (size_t i = 0; i < x_categories.size(); ++i) {
      const int x = ToPixel(static_cast<double>(i), y_lo_).x;
      cv::line(image_, {x, bottom}, {x, bottom + 5}, kInk, 1);
      Text(image_, x_categories[i], {x, bottom + 9}, 0.45, 0.5, 0.0);
    }
  }
  for (double t : NiceTicks(y_lo_, y_hi_)) {
    const int y = ToPixel(x_lo_, t).y;
    cv::line(image_, {area_.x, y}, {area_.x + area_.width, y}, kGrid, 1);
    cv::line(image_, {area_.x - 5, y}, {area_.x, y}, kInk, 1);
    Text(image_, TickLabel(t), {area_.x - 9, y}, 0.45, 1.0, 0.5);
  }
  cv::rectangle(image_, area_, kInk, 1);
  Text(image_, title_, {image_.cols / 2, 14}, 0.6, 0.5, 0.0, 1);
  Text(image_, x_label_, {area_.x + area_.width / 2, bottom + 40}, 0.5, 0.5, 0.0);
  // the y label runs upwards: draw it on its side and turn it
  int baseline = 0;
  const cv::Size size = cv::getTextSize(y_label_, kFont, 0.5, 1, &baseline);
  cv::Mat label(size.height + baseline + 4, size.width + 4, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(label, y_label_, {2, size.height + 2}, kFont, 0.5, kInk, 1, cv::LINE_AA);
  cv::Mat turned;
  cv::rotate(label, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  const int top = std::max(0, area_.y + area_.height / 2 - turned.rows / 2);
  const cv::Rect where(12, top, turned.cols, std::min(turned.rows, image_.rows - top));
  turned(cv::Rect(0, 0, where.width, where.height)).copyTo(image_(where));
}

void Axes::Polyline(const std::vector<double>& xs, const std::vector<double>& ys, cv::Scalar colour,
                    int thickness) {
  std::vector<cv::Point> points;
  for (size_t i = 0; i < xs.size() && i < ys.size(); ++i) points.push_back(ToPixel(xs[i], ys[i]));
  if (points.size() >= 2) cv::polylines(image_, points, false, colour, thickness, cv::LINE_AA);
}

void Axes::Bar(double x_lo, double x_hi, double y, cv::Scalar colour, bool filled) {
  const cv::Point a = ToPixel(x_lo, y_lo_), b = ToPixel(x_hi, y);
  const cv::Rect bar(cv::Point(std::min(a.x, b.x) + 1, std::min(a.y, b.y)),
                     cv::Point(std::max(a.x, b.x) - 1, std::max(a.y, b.y)));
  if (filled) cv::rectangle(image_, bar, colour, cv::FILLED);
  cv::rectangle(image_, bar, filled ? kInk : colour, filled ? 1 : 2);
}

void Axes::ErrorBar(double x, double y_lo, double y_hi, cv::Scalar colour) {
  const cv::Point lo = ToPixel(x, y_lo), hi = ToPixel(x, y_hi);
  cv::line(image_, lo, hi, colour, 2, cv::LINE_AA);
  cv::line(image_, lo - cv::Point(6, 0), lo + cv::Point(6, 0), colour, 2, cv::LINE_AA);
  cv::line(image_, hi - cv::Point(6, 0), hi + cv::Point(6, 0), colour, 2, cv::LINE_AA);
}

void Axes::Dot(double x, double y, cv::Scalar colour, int radius) {
  cv::circle(image_, ToPixel(x, y), radius, colour, cv::FILLED, cv::LINE_AA);
  cv::circle(image_, ToPixel(x, y), radius, kInk, 1, cv::LINE_AA);
}

void Axes::Cross(double x, double y, cv::Scalar colour, int half) {
  const cv::Point p = ToPixel(x, y);
  cv::line(image_, p + cv::Point(-half, -half), p + cv::Point(half, half), colour, 2, cv::LINE_AA);
  cv::line(image_, p + cv::Point(-half, half), p + cv::Point(half, -half), colour, 2, cv::LINE_AA);
}

void Axes::VerticalLine(double x, cv::Scalar colour, const std::string& label) {
  const int px = ToPixel(x, y_lo_).x;
  for (int y = area_.y; y < area_.y + area_.height; y += 10)
    cv::line(image_, {px, y}, {px, std::min(y + 5, area_.y + area_.height)}, colour, 2);
  Text(image_, label, {px + 5, area_.y + 6}, 0.45, 0.0, 0.0);
}

void Axes::Legend(const std::vector<std::string>& names, const std::vector<cv::Scalar>& colours) {
  int y = area_.y + 12;
  const int x = area_.x + area_.width - 12;
  for (size_t i = 0; i < names.size() && i < colours.size(); ++i, y += 20) {
    int baseline = 0;
    const cv::Size size = cv::getTextSize(names[i], kFont, 0.45, 1, &baseline);
    cv::rectangle(image_, cv::Rect(x - size.width - 30, y - 6, 16, 12), colours[i], cv::FILLED);
    Text(image_, names[i], {x, y}, 0.45, 1.0, 0.5);
  }
}

void Axes::Picture(const cv::Mat& bgr, double x_lo, double x_hi, double y_lo, double y_hi) {
  const cv::Point a = ToPixel(x_lo, y_hi), b = ToPixel(x_hi, y_lo);
  const cv::Rect target = cv::Rect(a, b) & cv::Rect(0, 0, image_.cols, image_.rows);
  if (target.empty() || bgr.empty()) return;
  cv::Mat scaled;
  cv::resize(bgr, scaled, target.size(), 0, 0, cv::INTER_AREA);
  scaled.copyTo(image_(target));
}

}  // namespace lander::montecarlo
