#include "autonomy/perception/px4_detector.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "autonomy/perception/stage_timer.h"
#include "core/validation.h"

namespace lander::perception {
namespace {

// shifts a row-major n x n grid by (dx, dy) cells: new(i, j) = old(i + dx, j + dy), fill outside
template <class T>
void Shift(std::vector<T>& grid, int n, int dx, int dy, T fill) {
  std::vector<T> out(grid.size(), fill);
  for (int i = 0; i < n; ++i) {
    const int si = i + dx;
    if (si < 0 || si >= n) continue;
    for (int j = 0; j < n; ++j) {
      const int sj = j + dy;
      if (sj >= 0 && sj < n)
        out[static_cast<size_t>(i) * n + j] = grid[static_cast<size_t>(si) * n + sj];
    }
  }
  grid.swap(out);
}

// a display map, north up: row = n - 1 - j, column = i
template <class T>
cv::Mat NorthUp(const std::vector<T>& grid, int n, const std::vector<int>* count = nullptr) {
  cv::Mat out(n, n, CV_32F);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const size_t k = static_cast<size_t>(i) * n + j;
      out.at<float>(n - 1 - j, i) = (count && (*count)[k] == 0)
                                        ? std::numeric_limits<float>::quiet_NaN()
                                        : static_cast<float>(grid[k]);
    }
  return out;
}

}  // namespace

Px4Detector::Px4Detector(const Px4DetectorOptions& options)
    : options_(ValidOrThrow(options, "Px4DetectorOptions")) {
  // Grid::resize: ceil(grid_size / cell_size) cells a side
  n_ = static_cast<int>(std::ceil(options_.grid_size / options_.cell_size - 1e-9));
  Reset();
}

void Px4Detector::Reset() {
  const size_t cells = static_cast<size_t>(n_) * n_;
  count_.assign(cells, 0);
  mean_now_.assign(cells, 0.0f);
  var_now_.assign(cells, 0.0f);
  mean_.assign(cells, 0.0f);
  var_.assign(cells, 0.0f);
  seen_.assign(cells, 0);
  land_.assign(cells, 0);
  hysteresis_.assign(cells, 0.0f);
  hysteresis_seen_.assign(cells, 0);
  can_land_.assign(cells, 0);
  anchored_ = false;
}

FrameResult Px4Detector::Detect(const FrameInput& input) {
  FrameResult result;
  if (std::string error = ValidateFrameInput(input); !error.empty()) {
    result.status = FrameStatus::kInvalidInput;
    result.message = std::move(error);
    return result;
  }
  StageTimes& timing = result.timing;
  Stopwatch watch;

  AnchorGrid(input.vehicle_p_W);
  const int valid = BinPointCloud(input);
  timing.Add("binning", watch.Lap(), count_.size() * (sizeof(int) + 2 * sizeof(float)));
  result.valid_pixels = valid;
  if (valid == 0) {
    result.status = FrameStatus::kNoValidDepth;
    result.message = "no pixel has depth in [" + std::to_string(options_.min_depth) + ", " +
                     std::to_string(options_.max_depth) + "] m: no sites";
    return result;
  }

  FilterOverFrames();
  timing.Add("filter", watch.Lap(), mean_.size() * (2 * sizeof(float) + 1));

  DecideLandable();
  timing.Add("landability", watch.Lap(), 2 * land_.size());

  ApplyHysteresis();
  timing.Add("hysteresis", watch.Lap(), hysteresis_.size() * (sizeof(float) + 2));

  FindLandablePatches(input, result.dense);
  result.verdicts = JudgePixels(input);
  result.candidate_pixels = static_cast<int>(result.dense.size());
  timing.Add("sites", watch.Lap(), result.dense.capacity() * sizeof(DenseSite));

  result.message = std::to_string(result.dense.size()) + " landable patch centres in a " +
                   std::to_string(n_) + "x" + std::to_string(n_) + " grid";
  if (options_.keep_layers) KeepLayers(result);
  return result;
}

// the grid follows the vehicle in whole cells (SafeLandingPlanner::setFilterLimits)
void Px4Detector::AnchorGrid(const Eigen::Vector3d& vehicle_p_W) {
  const double cell = options_.cell_size;
  const int64_t ox = static_cast<int64_t>(std::floor(vehicle_p_W.x() / cell)) - n_ / 2;
  const int64_t oy = static_cast<int64_t>(std::floor(vehicle_p_W.y() / cell)) - n_ / 2;
  if (anchored_ && (ox != origin_x_ || oy != origin_y_))
    ShiftHistory(static_cast<int>(ox - origin_x_), static_cast<int>(oy - origin_y_));
  origin_x_ = ox;
  origin_y_ = oy;
  anchored_ = true;
}

void Px4Detector::ShiftHistory(int dx, int dy) {
  if (std::abs(dx) >= n_ || std::abs(dy) >= n_) {
    Reset();
    return;
  }
  Shift(mean_, n_, dx, dy, 0.0f);
  Shift(var_, n_, dx, dy, 0.0f);
  Shift(seen_, n_, dx, dy, uint8_t{0});
  Shift(hysteresis_, n_, dx, dy, 0.0f);
  Shift(hysteresis_seen_, n_, dx, dy, uint8_t{0});
}

// processPointcloud: online mean and variance of z per cell (Welford, population variance).
// returns the pixels with depth in range
int Px4Detector::BinPointCloud(const FrameInput& input) {
  const int n = n_;
  const double cell = options_.cell_size;
  std::fill(count_.begin(), count_.end(), 0);
  std::fill(mean_now_.begin(), mean_now_.end(), 0.0f);
  std::fill(var_now_.begin(), var_now_.end(), 0.0f);
  const msgs::CameraIntrinsics& k = input.intrinsics;
  const Eigen::Matrix3d R = input.T_W_C.linear();
  // the point relative to the grid corner, in cells
  const Eigen::Vector3d t =
      input.T_W_C.translation() - Eigen::Vector3d(static_cast<double>(origin_x_) * cell,
                                                  static_cast<double>(origin_y_) * cell, 0.0);
  const float lo = static_cast<float>(options_.min_depth),
              hi = static_cast<float>(options_.max_depth);
  int valid = 0;
  pixel_cell_.assign(static_cast<size_t>(input.depth.rows) * input.depth.cols, -1);
  for (int v = 0; v < input.depth.rows; ++v) {
    const float* d = input.depth.ptr<float>(v);
    const double y = (v - k.cy) / k.fy;
    for (int u = 0; u < input.depth.cols; ++u) {
      const float z = d[u];
      if (!(z >= lo && z <= hi)) continue;
      ++valid;
      const Eigen::Vector3d p = R * Eigen::Vector3d((u - k.cx) / k.fx * z, y * z, z) + t;
      const double ci = p.x() / cell, cj = p.y() / cell;
      if (!(ci > 0.0 && ci < n && cj > 0.0 && cj < n)) continue;  // isInsideGrid, strict
      const size_t c = At(static_cast<int>(ci), static_cast<int>(cj));
      pixel_cell_[static_cast<size_t>(v) * input.depth.cols + u] = static_cast<int>(c);
      const float pz = static_cast<float>(p.z());
      const float seq = static_cast<float>(++count_[c]);
      const float prev_mean = mean_now_[c];
      const float mean = (prev_mean * (seq - 1.0f) + pz) / seq;
      const float m2 = var_now_[c] * (seq - 1.0f) + (pz - prev_mean) * (pz - mean);
      mean_now_[c] = mean;
      var_now_[c] = m2 / seq;
    }
  }
  return valid;
}

// Grid::combine: mean and variance low-pass filtered over frames
void Px4Detector::FilterOverFrames() {
  const float alpha = static_cast<float>(options_.alpha);
  for (size_t c = 0; c < mean_.size(); ++c) {
    if (options_.warm_start && !seen_[c]) {
      if (count_[c] == 0) continue;
      mean_[c] = mean_now_[c];
      var_[c] = var_now_[c];
      seen_[c] = 1;
      continue;
    }
    mean_[c] = alpha * mean_[c] + (1.0f - alpha) * mean_now_[c];
    var_[c] = alpha * var_[c] + (1.0f - alpha) * var_now_[c];
    seen_[c] = 1;
  }
}

// isLandingPossible: enough points and a small std dev, then the neighbourhood smoothing
void Px4Detector::DecideLandable() {
  const int n = n_;
  std::vector<uint8_t> land0(land_.size());
  for (size_t c = 0; c < land0.size(); ++c)
    land0[c] = !(count_[c] < options_.n_points_threshold ||
                 std::sqrt(var_[c]) > options_.std_dev_threshold);
  const int s = options_.smoothing_size;
  if (s <= 0) {
    land_ = land0;
    return;
  }
  const float mean_thr = static_cast<float>(options_.mean_diff_threshold);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      int land_count = 0, diff_count = 0;
      const float m = mean_[At(i, j)];
      for (int a = i - s; a <= i + s; ++a)
        for (int b = j - s; b <= j + s; ++b) {
          const bool inside = a >= 0 && a < n && b >= 0 && b < n;
          // the padding is zero for both the decision and the mean, as PX4's padded matrices
          land_count += inside ? land0[At(a, b)] : 0;
          diff_count += std::abs(m - (inside ? mean_[At(a, b)] : 0.0f)) > mean_thr;
        }
      land_[At(i, j)] =
          land_count > options_.min_n_land_cells && diff_count <= options_.max_n_mean_diff_cells;
    }
}

// WaypointGenerator::runLoiter: the decision filtered over frames and thresholded
void Px4Detector::ApplyHysteresis() {
  const float beta = static_cast<float>(options_.beta);
  for (size_t c = 0; c < land_.size(); ++c) {
    if (options_.warm_start && !hysteresis_seen_[c])
      hysteresis_[c] = land_[c];
    else
      hysteresis_[c] = beta * hysteresis_[c] + (1.0f - beta) * land_[c];
    hysteresis_seen_[c] = 1;
    can_land_[c] = hysteresis_[c] > options_.can_land_threshold;
  }
}

// WaypointGenerator::evaluatePatch: a site at the centre of every circular patch
// (hypot < r + 0.5) that is all landable
void Px4Detector::FindLandablePatches(const FrameInput& input, std::vector<DenseSite>& dense) {
  const int n = n_;
  patch_centre_.assign(static_cast<size_t>(n) * n, 0);
  patch_score_.assign(static_cast<size_t>(n) * n, 0.0f);
  const double cell = options_.cell_size;
  const msgs::CameraIntrinsics& k = input.intrinsics;
  const int r = options_.smoothing_land_cell;
  const Eigen::Isometry3d T_C_W = input.T_W_C.inverse();
  for (int i = r; i + r < n; ++i)
    for (int j = r; j + r < n; ++j) {
      bool all = true;
      float h_sum = 0.0f;
      int cells = 0;
      for (int a = -r; a <= r && all; ++a)
        for (int b = -r; b <= r; ++b) {
          if (!(std::hypot(a, b) < r + 0.5)) continue;
          if (!can_land_[At(i + a, j + b)]) {
            all = false;
            break;
          }
          h_sum += hysteresis_[At(i + a, j + b)];
          ++cells;
        }
      if (!all) continue;
      DenseSite site;
      site.p_W =
          Eigen::Vector3d((static_cast<double>(origin_x_) + i + 0.5) * cell,
                          (static_cast<double>(origin_y_) + j + 0.5) * cell, mean_[At(i, j)]);
      // slope of the filtered means by central differences across the cell
      const double gx =
          (i > 0 && i + 1 < n) ? (mean_[At(i + 1, j)] - mean_[At(i - 1, j)]) / (2 * cell) : 0.0;
      const double gy =
          (j > 0 && j + 1 < n) ? (mean_[At(i, j + 1)] - mean_[At(i, j - 1)]) / (2 * cell) : 0.0;
      site.normal_W = Eigen::Vector3d(-gx, -gy, 1.0).normalized().cast<float>();
      site.slope_deg = static_cast<float>(std::atan(std::hypot(gx, gy)) * 180.0 / M_PI);
      site.score = cells > 0 ? h_sum / static_cast<float>(cells) : 0.0f;
      patch_centre_[At(i, j)] = 1;
      patch_score_[At(i, j)] = site.score;
      site.clearance = static_cast<float>((r + 0.5) * cell);
      const Eigen::Vector3d p_C = T_C_W * site.p_W;
      site.pixel = p_C.z() > 0.0 ? cv::Point2f(static_cast<float>(k.fx * p_C.x() / p_C.z() + k.cx),
                                               static_cast<float>(k.fy * p_C.y() / p_C.z() + k.cy))
                                 : cv::Point2f(std::numeric_limits<float>::quiet_NaN(),
                                               std::numeric_limits<float>::quiet_NaN());
      dense.push_back(site);
    }
}

PixelVerdicts Px4Detector::JudgePixels(const FrameInput& input) const {
  PixelVerdicts out;
  out.verdict = cv::Mat::zeros(input.depth.rows, input.depth.cols, CV_8U);
  out.score = cv::Mat(input.depth.rows, input.depth.cols, CV_32F,
                      cv::Scalar(std::numeric_limits<float>::quiet_NaN()));
  for (int v = 0; v < input.depth.rows; ++v) {
    uint8_t* verdict = out.verdict.ptr<uint8_t>(v);
    float* score = out.score.ptr<float>(v);
    for (int u = 0; u < input.depth.cols; ++u) {
      const int c = pixel_cell_[static_cast<size_t>(v) * input.depth.cols + u];
      if (c < 0 || count_[c] < options_.n_points_threshold) continue;
      // a patch about a cell this near the grid's edge leaves the grid: never a centre, unjudged
      const int i = c / n_, j = c % n_, r = options_.smoothing_land_cell;
      if (i < r || j < r || i + r >= n_ || j + r >= n_) continue;
      if (patch_centre_[c]) {
        verdict[u] = static_cast<uint8_t>(PixelVerdict::kSafe);
        score[u] = patch_score_[c];
      } else {
        verdict[u] = static_cast<uint8_t>(PixelVerdict::kUnsafe);
      }
    }
  }
  return out;
}

// display maps of the grid, north up
void Px4Detector::KeepLayers(FrameResult& result) const {
  result.layers.push_back({"mean_z", NorthUp(mean_, n_), false});
  std::vector<float> std_dev(var_.size());
  for (size_t c = 0; c < var_.size(); ++c) std_dev[c] = std::sqrt(var_[c]);
  result.layers.push_back({"std_dev", NorthUp(std_dev, n_), false});
  result.layers.push_back({"points", NorthUp(count_, n_), false});
  result.layers.push_back({"land", NorthUp(land_, n_), false});
  result.layers.push_back({"can_land", NorthUp(hysteresis_, n_), false});
}

}  // namespace lander::perception
