#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <limits>
#include <opencv2/core.hpp>
#include <string>

#include "sim/world_mjcf.h"
#include "worlds/map_frame.h"
#include "worlds/safety_map.h"
#include "worlds/structure.h"
#include "worlds/world_spec.h"

namespace lander::worlds {

struct GroundTruthOptions {
  double cell = kTruthCell;  // m, side of a map cell (0.05)
  SafetyOptions safety;      // when a cell is safe to land on

  std::string Validate() const;  // "" or the first offending field, e.g. "safety.max_slope_deg ..."
};

// the world's true surface and where it is safe to land, for scoring and detector evaluation.
// computed once from the world itself; queries outside the map give NaN / not safe
class GroundTruth {
 public:
  // ray casts down onto the static collision geoms of a compiled model over the area
  static GroundTruth FromModel(const mjModel* m, const Eigen::AlignedBox2d& area,
                               const GroundTruthOptions& options);
  // compiles the world alone (sim::LoadMjcf) and casts onto it
  static GroundTruth FromWorld(const sim::WorldMjcf& world, const Eigen::AlignedBox2d& area,
                               const GroundTruthOptions& options);
  // from a height map already at hand (CV_32F metres, NaN where no surface)
  static GroundTruth FromHeightMap(cv::Mat height, const MapFrame& frame,
                                   const GroundTruthOptions& options);

  double HeightAt(double x, double y) const;  // m, surface height of the cell; NaN outside
  double SlopeAt(double x, double y) const;   // deg, of the plane over the footprint; NaN if none
  double RoughnessAt(double x, double y) const;   // m, largest |residual| from that plane
  double ProtrusionAt(double x, double y) const;  // m, largest residual above it
  bool SafeAt(double x, double y) const;

  const MapFrame& frame() const { return frame_; }
  const cv::Mat& height() const { return height_; }  // CV_32F m
  const SafetyMaps& safety() const { return safety_; }
  const GroundTruthOptions& options() const { return options_; }
  double SafeFraction() const;  // share of the map's cells that are safe

  // the structures the world's generator placed (World::structures); none for imported worlds
  const std::vector<Structure>& structures() const { return structures_; }
  void SetStructures(std::vector<Structure> structures) { structures_ = std::move(structures); }
  const Structure* FindStructure(int id) const;  // nullptr for an unknown id
  // share of the cells whose centre lies inside the polygon that are safe and at least
  // min_height (m, z) high (0 when no centre lies inside)
  double SafeFractionIn(const std::vector<Eigen::Vector2d>& polygon,
                        double min_height = -std::numeric_limits<double>::infinity()) const;

 private:
  float At(const cv::Mat& map, double x, double y) const;

  MapFrame frame_;
  cv::Mat height_;
  SafetyMaps safety_;
  GroundTruthOptions options_;
  std::vector<Structure> structures_;
};

}  // namespace lander::worlds
