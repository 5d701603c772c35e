#pragma once

#include <string>

namespace lander::perception {

// the paper's detector (section III-B); defaults are the simulation preset of DESIGN.md
struct PaperDetectorOptions {
  // valid sensor range d_min..d_max: depth outside it counts as invalid (NaN)
  double min_depth = 0.05;  // m
  double max_depth = 20.0;  // m

  // eq. 7 weights, each in [0, 1], summing to 1
  double weight_depth_accuracy = 0.05;  // c1, J_DE
  double weight_flatness = 0.40;        // c2, J_FL
  double weight_steepness = 0.40;       // c3, J_N
  double weight_energy = 0.15;          // c4, J_EC
  double threshold = 0.72;              // [0, 1]; pixels with J strictly above it are candidates

  // flatness (eq. 2-3). Canny runs on an 8-bit quantised depth map (see flatness.h for why):
  // depth steps, in metres, that continue (low) and start (high) an edge
  double canny_low_step = 0.05;          // m
  double canny_high_step = 0.10;         // m, >= canny_low_step
  double quantisation_min_step = 0.001;  // m per grey level, the finest quantisation allowed
  // pixels steeper than max_slope_deg count as edges for J_FL too: the near face of an obstacle
  // seen obliquely is a steep ramp in depth, where Canny may find no edge, and without this a
  // footprint could reach over its foot. false is eq. 3 exactly
  bool steep_pixels_are_edges = true;
  // footprint radii: a pixel this far or farther from every edge scores full flatness. eq. 3's
  // J_FL is a distance in pixels normalised per frame, so on a frame that also sees open street
  // the best slab of a pile scores low however clear its centre is, and a designated pile never
  // gets a site; capped, a clearance that is enough is enough everywhere. 0 is eq. 3 exactly
  double flatness_full_clearance = 3.0;  // >= 1 or 0

  // steepness (eq. 4-5)
  double max_slope_deg = 15.0;  // deg, theta_th: the steepest slope the vehicle perches on
  // the weighted sum alone lets a 20 deg plane through (J up to 0.76 with the sim weights), so a
  // pixel steeper than theta_th is never a site when set; the paper calls theta_th the maximum
  // tolerable slope
  bool reject_steeper = true;
  int normal_window = 5;  // px, 3, 5 or 7: 3D gradients are averaged over this square (eq. 4)
  // noisy depth (a real sensor, or gt plus noise): the geometry, i.e. the normals of J_N and the
  // edges of J_FL, is estimated on depth averaged over the smallest box that brings the slope
  // noise, measured on each frame, to at most this 1-sigma error; the box never exceeds the
  // footprint's radius. bumps and steps above canny_low_step are then found at a smaller scale
  // where the noise allows (surface_scale.h). exact depth measures well under 1 deg and is used
  // as it is, so this changes nothing there. 0 turns it off (eq. 3-4 on the raw depth always)
  double max_slope_noise_deg = 2.0;  // deg, in [0, max_slope_deg)

  // dense sites: the candidates of one frame are thinned to one per world cell of this size (the
  // pixel nearest the cell centre), so the global list gets a few thousand spots, not 300k pixels
  double dense_cell_size = 0.20;  // m, > 0; match SiteMapOptions::dedup_distance

  // copy every costmap and the candidate mask into FrameResult::layers (costs ~8 MB, 1 ms)
  bool keep_layers = false;

  // "" when valid, otherwise the first offending field and why
  std::string Validate() const;
};

}  // namespace lander::perception
