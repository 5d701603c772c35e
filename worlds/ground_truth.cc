#include "worlds/ground_truth.h"

#include <limits>
#include <stdexcept>

#include "core/validation.h"
#include "sim/mujoco_model.h"
#include "worlds/height_map.h"
#include "worlds/world_document.h"

namespace lander::worlds {

std::string GroundTruthOptions::Validate() const {
  if (!IsPositive(cell) || cell > 1.0) return FieldError("cell", cell, "must be in (0, 1] m");
  if (std::string e = safety.Validate(); !e.empty()) return "safety." + e;
  if (safety.footprint_radius < cell) {
    return FieldError("safety.footprint_radius", safety.footprint_radius, "must be >= cell");
  }
  return "";
}

GroundTruth GroundTruth::FromHeightMap(cv::Mat height, const MapFrame& frame,
                                       const GroundTruthOptions& options) {
  if (const std::string error = options.Validate(); !error.empty()) {
    throw std::invalid_argument("ground truth options: " + error);
  }
  GroundTruth gt;
  gt.frame_ = frame;
  gt.height_ = std::move(height);
  gt.options_ = options;
  gt.safety_ = ComputeSafety(gt.height_, frame, options.safety);
  return gt;
}

GroundTruth GroundTruth::FromModel(const mjModel* m, const Eigen::AlignedBox2d& area,
                                   const GroundTruthOptions& options) {
  if (const std::string error = options.Validate(); !error.empty()) {
    throw std::invalid_argument("ground truth options: " + error);
  }
  const MapFrame frame = FrameOver(area, options.cell);
  return FromHeightMap(RayCastHeightMap(m, frame), frame, options);
}

GroundTruth GroundTruth::FromWorld(const sim::WorldMjcf& world, const Eigen::AlignedBox2d& area,
                                   const GroundTruthOptions& options) {
  const sim::ModelPtr model = sim::LoadMjcf(WorldDocument(world), world.files, "world");
  return FromModel(model.get(), area, options);
}

float GroundTruth::At(const cv::Mat& map, double x, double y) const {
  int r, c;
  if (!frame_.CellOf(x, y, &r, &c)) return std::numeric_limits<float>::quiet_NaN();
  return map.at<float>(r, c);
}

double GroundTruth::HeightAt(double x, double y) const { return At(height_, x, y); }
double GroundTruth::SlopeAt(double x, double y) const { return At(safety_.slope, x, y); }
double GroundTruth::RoughnessAt(double x, double y) const { return At(safety_.roughness, x, y); }
double GroundTruth::ProtrusionAt(double x, double y) const { return At(safety_.protrusion, x, y); }

bool GroundTruth::SafeAt(double x, double y) const {
  int r, c;
  return frame_.CellOf(x, y, &r, &c) && safety_.safe.at<uint8_t>(r, c) != 0;
}

const Structure* GroundTruth::FindStructure(int id) const {
  for (const Structure& s : structures_) {
    if (s.id == id) return &s;
  }
  return nullptr;
}

double GroundTruth::SafeFractionIn(const std::vector<Eigen::Vector2d>& polygon,
                                   double min_height) const {
  Eigen::AlignedBox2d box;
  for (const Eigen::Vector2d& p : polygon) box.extend(p);
  int r0, c0, r1, c1;
  const bool a = frame_.CellOf(box.min().x(), box.max().y(), &r0, &c0);
  const bool b = frame_.CellOf(box.max().x(), box.min().y(), &r1, &c1);
  if (!a) r0 = 0, c0 = 0;
  if (!b) r1 = frame_.rows - 1, c1 = frame_.cols - 1;
  int inside = 0, safe = 0;
  for (int r = std::max(0, r0); r <= std::min(frame_.rows - 1, r1); ++r) {
    for (int c = std::max(0, c0); c <= std::min(frame_.cols - 1, c1); ++c) {
      if (!ConvexPolygonContains(polygon, frame_.CellCentre(r, c))) continue;
      ++inside;
      safe += safety_.safe.at<uint8_t>(r, c) != 0 && height_.at<float>(r, c) >= min_height;
    }
  }
  return inside > 0 ? static_cast<double>(safe) / inside : 0.0;
}

double GroundTruth::SafeFraction() const {
  return static_cast<double>(cv::countNonZero(safety_.safe)) /
         std::max(1, frame_.rows * frame_.cols);
}

}  // namespace lander::worlds
