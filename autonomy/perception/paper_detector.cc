#include "autonomy/perception/paper_detector.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <opencv2/core.hpp>
#include <stdexcept>

#include "autonomy/perception/dense_sites.h"
#include "core/validation.h"

namespace lander::perception {
namespace {

size_t Bytes(const cv::Mat& m) { return m.total() * m.elemSize(); }

// a display copy of a map with NaN wherever the depth is invalid
cv::Mat MaskedCopy(const cv::Mat& map, const cv::Mat& valid, double a = 1.0, double b = 0.0) {
  cv::Mat out;
  map.convertTo(out, CV_32F, a, b);
  out.setTo(std::numeric_limits<float>::quiet_NaN(), valid == 0);
  return out;
}

}  // namespace

PaperDetector::PaperDetector(const PaperDetectorOptions& options)
    : options_(ValidOrThrow(options, "PaperDetectorOptions")),
      max_slope_(options_.max_slope_deg * M_PI / 180.0),
      min_cos_tilt_(static_cast<float>(std::cos(max_slope_))) {}

FrameResult PaperDetector::Detect(const FrameInput& input) {
  FrameResult result;
  if (!CheckInput(input, result)) return result;
  StageTimes& timing = result.timing;
  Stopwatch watch;

  // eq. 1
  const DepthStats range = ComputeDepthAccuracy(input.depth, options_.min_depth, options_.max_depth,
                                                depth_, valid_, j_de_);
  timing.Add("depth_accuracy", watch.Lap(), Bytes(depth_) + Bytes(valid_) + Bytes(j_de_));
  result.valid_pixels = range.valid;
  if (range.valid == 0) {
    result.status = FrameStatus::kNoValidDepth;
    result.message = "no pixel has depth in [" + std::to_string(options_.min_depth) + ", " +
                     std::to_string(options_.max_depth) + "] m: no sites";
    return result;
  }

  // steepness runs before flatness, which uses its slopes and its geometry, but is reported
  // after it, in the order of Table I
  Stopwatch steep_watch;
  const Geometry geometry = ChooseGeometry(input, result);
  ComputeWorldSteepness(input, geometry);
  const Elapsed steepness_time = steep_watch.Lap();

  // eq. 2-3
  const FlatnessOptions flat = FlatnessSettings(input, geometry);
  watch.Lap();
  const FlatnessStats flatness = ComputeFlatness(*geometry.depth, *geometry.valid, range, flat,
                                                 quantised_, edges_, free_space_, j_fl_);
  timing.Add("flatness", watch.Lap(),
             Bytes(quantised_) + Bytes(edges_) + Bytes(free_space_) + Bytes(j_fl_));
  timing.Add("steepness", steepness_time, SteepnessBytes(geometry));

  // J_EC, eq. 6 approximated by the distance to fly
  const EnergyStats energy =
      ComputeEnergy(points_, input.T_W_C.translation() - input.vehicle_p_W, *geometry.valid, j_ec_);
  timing.Add("energy", watch.Lap(), Bytes(j_ec_));

  const Normalisation energy_score = ComputeFinalMap(range, flatness, energy);
  timing.Add("final_map", watch.Lap(), Bytes(decision_));

  result.candidate_pixels = DetectDenseSites(input, geometry, result.dense);
  result.verdicts = {verdicts_.verdict.clone(), verdicts_.score.clone()};
  timing.Add("dense_detection", watch.Lap(),
             Bytes(candidates_) + cells_.bytes() + result.dense.capacity() * sizeof(DenseSite));

  result.message = Describe(result);
  if (options_.keep_layers) KeepLayers(energy_score, result);
  return result;
}

// false, with the status and why, when the frame cannot be used
bool PaperDetector::CheckInput(const FrameInput& input, FrameResult& result) const {
  if (std::string error = ValidateFrameInput(input); !error.empty()) {
    result.status = FrameStatus::kInvalidInput;
    result.message = std::move(error);
    return false;
  }
  const int rows = input.depth.rows, cols = input.depth.cols;
  if (rows < options_.normal_window || cols < options_.normal_window) {
    result.status = FrameStatus::kImageTooSmall;
    result.message = "depth image " + std::to_string(cols) + "x" + std::to_string(rows) +
                     " is smaller than normal_window " + std::to_string(options_.normal_window);
    return false;
  }
  return true;
}

// the scale of the geometry (surface_scale.h): the depth as it is, or on noisy depth its
// average over the smallest box that keeps the slope noise within max_slope_noise_deg. the
// normals, edges and the footprint's size then come from that surface; J_DE uses the raw depth
PaperDetector::Geometry PaperDetector::ChooseGeometry(const FrameInput& input,
                                                      FrameResult& result) {
  Geometry geometry{&depth_, &valid_};
  if (!(options_.max_slope_noise_deg > 0.0)) return geometry;
  SurfaceScaleOptions scale_options;
  scale_options.max_slope_noise = std::tan(options_.max_slope_noise_deg * M_PI / 180.0);
  scale_options.focal_px = std::max(input.intrinsics.fx, input.intrinsics.fy);
  scale_options.footprint_radius = input.footprint_radius;
  scale_options.rough_step = options_.canny_low_step;
  const SurfaceScale scale = ChooseSurfaceScale(depth_, scale_options, scale_work_);
  result.smoothing_box = scale.box;
  result.slope_noise_deg = static_cast<float>(std::atan(scale.slope_noise) * 180.0 / M_PI);
  result.raw_slope_noise_deg = static_cast<float>(std::atan(scale.raw_slope_noise) * 180.0 / M_PI);
  if (scale.box > 1) {
    SmoothDepth(scale_work_, scale.box, smooth_depth_, smooth_valid_);
    // holes stay holes (edges for J_FL): a matcher drops exactly what sticks out (occlusions,
    // thin poles its speckle filter removed). the average only spans them for the normals
    cv::bitwise_and(smooth_valid_, valid_, smooth_valid_);
    RoughEdges(scale_work_, smooth_depth_, scale, options_.canny_low_step, rough_);
    result.edge_box = scale.edge_box;
    geometry = {&smooth_depth_, &smooth_valid_, scale.box};
  }
  return geometry;
}

// eq. 4-5, in the world frame
void PaperDetector::ComputeWorldSteepness(const FrameInput& input, const Geometry& geometry) {
  const Eigen::Matrix3d R_W_C = input.T_W_C.linear();
  BackProjectToWorld(*geometry.depth, input.intrinsics, R_W_C, points_);
  if (geometry.smoothed()) {
    // the gradient between the two boxes beside each pixel: over 2 boxes, at most the footprint
    ComputeSteepnessAtScale(points_, (geometry.box + 1) / 2, max_slope_, du_, dv_, cos_tilt_, j_n_);
  } else {
    ComputeSteepness(points_, options_.normal_window, max_slope_, du_, dv_, cos_tilt_, j_n_);
  }
}

// the steepness stage's buffers, with the surface scale's when it averaged the depth
size_t PaperDetector::SteepnessBytes(const Geometry& geometry) const {
  size_t bytes = Bytes(points_) + Bytes(du_) + Bytes(dv_) + Bytes(cos_tilt_) + Bytes(j_n_);
  if (geometry.smoothed())
    bytes += Bytes(scale_work_.zeroed) + Bytes(scale_work_.valid01) + Bytes(scale_work_.depth_sum) +
             Bytes(scale_work_.valid_count) + Bytes(smooth_depth_) + Bytes(smooth_valid_) +
             Bytes(rough_);
  return bytes;
}

// eq. 2-3's edges: the depth steps, and the steep pixels and rough patches when asked or found
FlatnessOptions PaperDetector::FlatnessSettings(const FrameInput& input,
                                                const Geometry& geometry) const {
  FlatnessOptions flat;
  flat.full_clearance = options_.flatness_full_clearance * input.footprint_radius *
                        std::max(input.intrinsics.fx, input.intrinsics.fy);
  flat.canny_low_step = options_.canny_low_step;
  flat.canny_high_step = options_.canny_high_step;
  flat.quantisation_min_step = options_.quantisation_min_step;
  if (options_.steep_pixels_are_edges) {
    flat.cos_tilt = &cos_tilt_;
    flat.min_cos_tilt = min_cos_tilt_;
  }
  if (geometry.smoothed()) flat.extra_edges = &rough_;
  return flat;
}

// min-max normalisation and eq. 7. J_DE's range follows from the depth range: its largest
// value is 1 (at min D), its smallest min D^2 / max D^2 (at max D). returns the energy's
// normalisation, which the energy layer shows
Normalisation PaperDetector::ComputeFinalMap(const DepthStats& range, const FlatnessStats& flatness,
                                             const EnergyStats& energy) {
  DecisionInputs decision_in{&j_de_,
                             &j_fl_,
                             &j_n_,
                             &j_ec_,
                             {},
                             {},
                             {},
                             static_cast<float>(options_.weight_depth_accuracy),
                             static_cast<float>(options_.weight_flatness),
                             static_cast<float>(options_.weight_steepness),
                             static_cast<float>(options_.weight_energy)};
  decision_in.de = Normalisation::MinMax(range.min * range.min / (range.max * range.max), 1.0f);
  decision_in.fl = Normalisation::MinMax(flatness.min, flatness.max);
  // the energy sign: less distance to fly is less energy, so it scores higher
  decision_in.ec = Normalisation::MinMax(energy.min, energy.max, /*flip=*/true);
  ComputeDecisionMap(decision_in, decision_);
  return decision_in.ec;
}

// the dense candidates: J above the threshold and room for the footprint. it is projected at the
// geometry's depth (on noisy depth the average: the raw one would jitter its size); J is NaN
// wherever the raw depth is, so holes stay no sites. returns the candidate pixels
int PaperDetector::DetectDenseSites(const FrameInput& input, const Geometry& geometry,
                                    std::vector<DenseSite>& dense) {
  DenseSiteInputs dense_in{&decision_, geometry.depth, &j_fl_, &cos_tilt_, &points_, &du_, &dv_};
  dense_in.camera_p_W = input.T_W_C.translation();
  dense_in.threshold = options_.threshold;
  dense_in.focal_px = std::max(input.intrinsics.fx, input.intrinsics.fy);
  dense_in.footprint_radius = input.footprint_radius;
  dense_in.min_cos_tilt = options_.reject_steeper ? min_cos_tilt_ : -2.0f;
  dense_in.cell_size = options_.dense_cell_size;
  return ExtractDenseSites(dense_in, cells_, candidates_, dense, &verdicts_);
}

// the frame in one line: what was found, and the scale used on noisy depth
std::string PaperDetector::Describe(const FrameResult& result) const {
  std::string message = std::to_string(result.candidate_pixels) + " candidate pixels, " +
                        std::to_string(result.dense.size()) + " dense sites";
  if (result.smoothing_box > 1) {
    char note[160];
    std::snprintf(note, sizeof note,
                  "; noisy depth (slope noise %.1f deg): normals and edges on a %d px box average "
                  "(%.1f deg), bumps and steps at %d px",
                  result.raw_slope_noise_deg, result.smoothing_box, result.slope_noise_deg,
                  result.edge_box);
    message += note;
  }
  return message;
}

// display copies of every map, NaN where the depth is invalid
void PaperDetector::KeepLayers(const Normalisation& energy_score, FrameResult& result) const {
  result.layers.push_back({"depth", depth_.clone(), true});
  if (result.smoothing_box > 1)
    result.layers.push_back({"smoothed_depth", smooth_depth_.clone(), true});
  result.layers.push_back({"depth_accuracy", MaskedCopy(j_de_, valid_), true});
  result.layers.push_back({"flatness", MaskedCopy(j_fl_, valid_), true});
  cv::Mat all_edges = edges_;
  if (result.smoothing_box > 1) all_edges = edges_ | rough_;
  result.layers.push_back({"edges", MaskedCopy(all_edges, valid_), true});
  result.layers.push_back({"steepness", MaskedCopy(j_n_, valid_), true});
  // the energy score as it enters J (less distance scores higher)
  result.layers.push_back(
      {"energy", MaskedCopy(j_ec_, valid_, energy_score.a, energy_score.b), true});
  result.layers.push_back({"decision", decision_.clone(), true});
  result.candidate_mask = candidates_.clone();
}

}  // namespace lander::perception
