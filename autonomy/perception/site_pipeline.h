#pragma once

#include <memory>

#include "autonomy/perception/detector.h"
#include "autonomy/perception/presets.h"
#include "autonomy/perception/site_map.h"

namespace lander::perception {

struct PipelineResult {
  FrameResult frame;       // the detector's output for this frame
  InsertResult insert;     // what went into the global list
  ObserveResult observe;   // the evidence this frame added to the listed sites
  ClusterResult clusters;  // the sparse landing sites after this frame
  // the frame's stages, then global_list (insert and evidence) and clustering: one row each of
  // the paper's Table I
  StageTimes timing;
};

// one frame through the whole chain: the chosen detector, the global list, the clustering
class SitePipeline {
 public:
  // throws std::invalid_argument when options.Validate() fails
  explicit SitePipeline(const PerceptionOptions& options);

  PipelineResult Process(const FrameInput& input);
  void Reset();

  Detector& detector() { return *detector_; }
  const SiteMap& site_map() const { return site_map_; }
  SiteMap& site_map() { return site_map_; }
  int frames() const { return frames_; }

 private:
  std::unique_ptr<Detector> detector_;
  SiteMap site_map_;
  int frames_ = 0;
};

}  // namespace lander::perception
