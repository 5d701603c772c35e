#pragma once

#include <opencv2/core/mat.hpp>
#include <string>

namespace lander::render {

// semi-global matching interpolates its subpixel disparity from costs that are V-shaped about
// the integer minimum, which pulls estimates towards whole pixels ("pixel locking": ~0.2 px,
// or 4% of depth at 5 px disparity). this refines a disparity map by gauss-newton on the
// intensities themselves (lucas-kanade along the epipolar line): in each window, the shift
// that best explains left(x) = right(x - d) once right is linearised about the current d.
struct SubpixelRefinerOptions {
  // gauss-newton steps; 0 keeps the matcher's disparities. one removes the locking; more add
  // little on flat ground and lose accuracy at depth edges, where a window sees two surfaces
  int iterations = 1;
  int window = 5;         // px, odd side of the window whose residuals are summed
  double max_step = 1.0;  // px, a larger total change is not a subpixel fix: the pixel is dropped

  std::string Validate() const;
};

// the refinement with its work buffers. they are kept between frames: on this machine a fresh
// 640x480 float image costs more in page faults than the arithmetic done on it. rows are
// processed in parallel (cv::parallel_for_); each pixel's result depends on its neighbourhood
// only, so the output does not depend on the number of threads
class SubpixelRefiner {
 public:
  // throws std::invalid_argument for invalid options
  explicit SubpixelRefiner(const SubpixelRefinerOptions& options);

  // refines `disparity` (CV_32F px, NaN invalid) of grey images left and right (CV_8UC1, the
  // size of disparity) in place
  void Refine(const cv::Mat& left, const cv::Mat& right, cv::Mat* disparity);

  const SubpixelRefinerOptions& options() const { return options_; }

 private:
  SubpixelRefinerOptions options_;
  cv::Mat rx_;               // d right / dx
  cv::Mat ge_, gg_;          // per pixel g e and g^2 of the linearised residual
  cv::Mat sum_ge_, sum_gg_;  // their window sums
  cv::Mat initial_;          // the matcher's disparities, for the max_step test
};

}  // namespace lander::render
