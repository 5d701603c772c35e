#include "autonomy/perception/paper_detector.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "autonomy/perception/decision_map.h"
#include "autonomy/perception/dense_sites.h"
#include "autonomy/perception/depth_accuracy.h"
#include "autonomy/perception/energy.h"
#include "autonomy/perception/flatness.h"

namespace lander::perception {
namespace {

size_t Bytes(const cv::Mat& m) { return m.total() * m.elemSize(); }

const PaperDetectorOptions& Checked(const PaperDetectorOptions& options) {
  if (const std::string error = options.Validate(); !error.empty())
    throw std::invalid_argument("PaperDetectorOptions: " + error);
  return options;
}

// a display copy of a map with NaN wherever the depth is invalid
cv::Mat MaskedCopy(const cv::Mat& map, const cv::Mat& valid, double a = 1.0, double b = 0.0) {
  cv::Mat out;
  map.convertTo(out, CV_32F, a, b);
  out.setTo(std::numeric_limits<float>::quiet_NaN(), valid == 0);
  return out;
}

}  // namespace

PaperDetector::PaperDetector(const PaperDetectorOptions& options) : options_(Checked(options)) {}

FrameResult PaperDetector::Detect(const FrameInput& input) {
  FrameResult result;
  if (std::string error = ValidateFrameInput(input); !error.empty()) {
    result.status = FrameStatus::kInvalidInput;
    result.message = std::move(error);
    return result;
  }
  const int rows = input.depth.rows, cols = input.depth.cols;
  if (rows < options_.normal_window || cols < options_.normal_window) {
    result.status = FrameStatus::kImageTooSmall;
    result.message = "depth image " + std::to_string(cols) + "x" + std::to_string(rows) +
                     " is smaller than normal_window " + std::to_string(options_.normal_window);
    return result;
  }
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

  // eq. 4-5, in the world frame (before flatness, which can use the slopes)
  Stopwatch steep_watch;
  const Eigen::Matrix3d R_W_C = input.T_W_C.linear();
  BackProjectToWorld(depth_, input.intrinsics, R_W_C, points_);
  ComputeSteepness(points_, options_.normal_window, options_.max_slope_deg * M_PI / 180.0, du_, dv_,
                   cos_tilt_, j_n_);
  const Elapsed steepness_time = steep_watch.Lap();
  const float min_cos_tilt = static_cast<float>(std::cos(options_.max_slope_deg * M_PI / 180.0));

  // eq. 2-3
  FlatnessOptions flat;
  flat.canny_low_step = options_.canny_low_step;
  flat.canny_high_step = options_.canny_high_step;
  flat.quantisation_min_step = options_.quantisation_min_step;
  if (options_.steep_pixels_are_edges) {
    flat.cos_tilt = &cos_tilt_;
    flat.min_cos_tilt = min_cos_tilt;
  }
  watch.Lap();
  const FlatnessStats flatness =
      ComputeFlatness(depth_, valid_, range, flat, quantised_, edges_, free_space_, j_fl_);
  timing.Add("flatness", watch.Lap(),
             Bytes(quantised_) + Bytes(edges_) + Bytes(free_space_) + Bytes(j_fl_));
  timing.Add("steepness", steepness_time,
             Bytes(points_) + Bytes(du_) + Bytes(dv_) + Bytes(cos_tilt_) + Bytes(j_n_));

  const Eigen::Vector3d camera_p_W = input.T_W_C.translation();
  const EnergyStats energy = ComputeEnergy(points_, camera_p_W - input.vehicle_p_W, valid_, j_ec_);
  timing.Add("energy", watch.Lap(), Bytes(j_ec_));

  // min-max normalisation and eq. 6. J_DE's range follows from the depth range: its largest
  // value is 1 (at min D), its smallest min D^2 / max D^2 (at max D)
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
  timing.Add("final_map", watch.Lap(), Bytes(decision_));

  DenseSiteInputs dense_in{&decision_, &depth_, &j_fl_, &cos_tilt_, &points_, &du_, &dv_};
  dense_in.camera_p_W = camera_p_W;
  dense_in.threshold = options_.threshold;
  dense_in.focal_px = std::max(input.intrinsics.fx, input.intrinsics.fy);
  dense_in.footprint_radius = input.footprint_radius;
  dense_in.min_cos_tilt = options_.reject_steeper ? min_cos_tilt : -2.0f;
  dense_in.cell_size = options_.dense_cell_size;
  result.candidate_pixels = ExtractDenseSites(dense_in, cells_, candidates_, result.dense);
  timing.Add("dense_detection", watch.Lap(),
             Bytes(candidates_) + cells_.bytes() + result.dense.capacity() * sizeof(DenseSite));

  result.message = std::to_string(result.candidate_pixels) + " candidate pixels, " +
                   std::to_string(result.dense.size()) + " dense sites";
  if (options_.keep_layers) {
    result.layers.push_back({"depth", depth_.clone(), true});
    result.layers.push_back({"depth_accuracy", MaskedCopy(j_de_, valid_), true});
    result.layers.push_back({"flatness", MaskedCopy(j_fl_, valid_), true});
    result.layers.push_back({"edges", MaskedCopy(edges_, valid_), true});
    result.layers.push_back({"steepness", MaskedCopy(j_n_, valid_), true});
    // the energy score as it enters J (less distance scores higher)
    result.layers.push_back(
        {"energy", MaskedCopy(j_ec_, valid_, decision_in.ec.a, decision_in.ec.b), true});
    result.layers.push_back({"decision", decision_.clone(), true});
    result.candidate_mask = candidates_.clone();
  }
  return result;
}

}  // namespace lander::perception
