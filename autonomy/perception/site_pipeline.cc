#include "autonomy/perception/site_pipeline.h"

#include <stdexcept>

#include "core/validation.h"

namespace lander::perception {
namespace {}  // namespace

SitePipeline::SitePipeline(const PerceptionOptions& options)
    : detector_(MakeDetector(ValidOrThrow(options, "PerceptionOptions"))),
      site_map_(options.sites) {}

PipelineResult SitePipeline::Process(const FrameInput& input) {
  PipelineResult result;
  result.frame = detector_->Detect(input);
  result.timing = result.frame.timing;
  result.insert = site_map_.Insert(result.frame.dense, frames_);
  result.observe = site_map_.Observe(
      {&input.depth, input.intrinsics, input.T_W_C, &result.frame.verdicts}, frames_);
  ++frames_;
  Elapsed list = result.insert.time;
  list.ms += result.observe.time.ms;
  list.cpu_ms += result.observe.time.cpu_ms;
  result.timing.Add("global_list", list,
                    site_map_.size() * (sizeof(GlobalSite) + 2 * sizeof(size_t)));
  result.clusters = site_map_.Cluster();
  result.timing.Add("clustering", result.clusters.time, result.clusters.bytes);
  return result;
}

void SitePipeline::Reset() {
  detector_->Reset();
  site_map_.Clear();
  frames_ = 0;
}

}  // namespace lander::perception
