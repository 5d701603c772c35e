#pragma once

#include <opencv2/core/mat.hpp>
#include <vector>

namespace lander::perception {

// the scale at which the detector estimates geometry (normals for J_N, edges for J_FL).
//
// on exact depth a pixel-sized neighbourhood gives the surface (the 5 px window of the average
// 3D gradients). on a real sensor it does not: at 10 m a pixel is 2.4 cm wide, and the axial
// noise of a depth camera there is centimetres (stereo, sigma_z = z^2 sigma_d / (f B)) to
// decimetres (Nguyen et al.'s kinect model, the paper's section III-B.1), so a 5 px normal is
// mostly noise and steeper than theta_th almost everywhere. what the vehicle needs is the slope of
// the surface under its feet, i.e. over its footprint. so the depth is averaged over the smallest
// square box that brings the slope noise below a bound, and never over more than the footprint.
//
// the slope noise is measured on the frame itself, not assumed from a sensor model: at box size
// b, three adjacent boxes of a row (or column) centred at offsets -(b+1), 0, +(b+1) px give the
// second difference delta = B(-) - 2 B(0) + B(+) of the box means B. on a plane it is zero (to
// first order), on noise of box-mean standard deviation sigma_b its standard deviation is
// sqrt(6) sigma_b. a gradient from two such boxes, B(+h) - B(-h) over (b + 1) px of D / f metres
// each, then has slope noise (tan) sqrt(2) sigma_b f / ((b + 1) D). sigma_b is the robust one,
// 1.4826 * median |delta|, so edges and relief (a minority of the samples) do not count as noise,
// and correlated noise (block matching) is measured as it is at that scale.
//
// averaging over the footprint hides what is smaller than it: a 20 cm rock becomes a gentle bump.
// so, once a box b > 1 is chosen, an edge scale e < b is chosen too: the smallest odd box whose
// mean departs from the surface (B_e - B_b, zero on a plane) by noise alone less than a quarter of
// rough_step at the median depth (4 robust sigmas, measured the same way on the sample grid, and
// scaled with depth^2 as axial noise is, in both the stereo and the kinect model). RoughEdges then
// marks where |B_e - B_b| exceeds both rough_step and 4 sigmas at the pixel's depth: a step or a
// protrusion of that height, at the edge scale. it is the job Canny does on exact depth (eq. 3's
// depth discontinuities), at a scale where it is not noise.
struct SurfaceScaleOptions {
  double max_slope_noise = 0.035;  // tan of the 1-sigma slope error allowed (0.035 ~ 2 deg), > 0
  double focal_px = 1.0;           // px, the larger of fx, fy
  double footprint_radius = 0.5;   // m: the box never exceeds the footprint's radius in px
  double rough_step = 0.05;        // m, > 0: a departure from the surface this big is an edge
  int sample_stride = 8;           // px, grid of the sampled second differences
};

struct SurfaceScale {
  // px, odd side of the averaging box; 1: none, the depth is used as it is
  int box = 1;
  double slope_noise = 0.0;      // tan, estimated at the chosen box
  double raw_slope_noise = 0.0;  // tan, estimated without averaging (box 1)
  int largest_box = 1;           // px, the cap: the footprint's radius at the median depth
  int samples = 0;               // second differences the raw estimate used
  // px, odd side of the edge scale's box (< box; only when box > 1), and the noise of B_e - B_b
  int edge_box = 1;
  double edge_noise = 0.0;    // 1/m: the 1-sigma noise of B_e - B_b at depth z is edge_noise z^2
  double median_depth = 0.0;  // m, of the sampled valid pixels
};

// the work buffers of one frame, kept by the caller so the next frame of the size reuses them
struct SurfaceScaleWork {
  cv::Mat zeroed, valid01;         // the depth with NaN as 0 (CV_32F); 1 where valid (CV_8U)
  cv::Mat depth_sum, valid_count;  // their integral images, CV_64F and CV_32S, (rows+1) x (cols+1)
  bool has_integrals = false;      // set by ChooseSurfaceScale when it made them (box > 1)
  std::vector<float> samples, depths;
};

// chooses the box (and the edge box) for one depth frame (CV_32F, NaN where invalid). when a box
// > 1 is needed, it fills work's integral images, which SmoothDepth and RoughEdges read; exact
// depth costs a few thousand sampled second differences and makes none
SurfaceScale ChooseSurfaceScale(const cv::Mat& depth, const SurfaceScaleOptions& options,
                                SurfaceScaleWork& work);

// the mean of the valid depth in the box x box square around every pixel (clipped at the image
// border), from work's integral images (ChooseSurfaceScale's). NaN where fewer than half the box's
// pixels are valid, so a small hole gets a value from around it (the normals beside it are not
// lost); whether a hole may be landed near is the caller's call. writes smoothed (CV_32F) and
// valid (CV_8U, 255 where smoothed is defined)
void SmoothDepth(const SurfaceScaleWork& work, int box, cv::Mat& smoothed, cv::Mat& valid);

// 255 where the mean of the scale.edge_box square departs from `smoothed` (SmoothDepth's, of
// scale.box) by more than rough_step and 4 sigmas of its noise there, CV_8U; 0 where either is
// undefined (holes are handled as holes elsewhere) and within scale.box / 2 of the border
void RoughEdges(const SurfaceScaleWork& work, const cv::Mat& smoothed, const SurfaceScale& scale,
                double rough_step, cv::Mat& rough);

}  // namespace lander::perception
