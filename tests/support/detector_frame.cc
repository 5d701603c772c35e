#include "tests/support/detector_frame.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace lander::test_support {

perception::FrameInput SceneFrame(const Scene& scene, const msgs::CameraIntrinsics& k,
                                  const Eigen::Isometry3d& T_W_C, double footprint_radius) {
  perception::FrameInput in;
  in.depth = RenderDepth(scene, k, T_W_C);
  in.intrinsics = k;
  in.T_W_C = T_W_C;
  in.vehicle_p_W = T_W_C.translation();
  in.footprint_radius = footprint_radius;
  return in;
}

perception::PaperDetectorOptions WithLayers() {
  perception::PaperDetectorOptions o;
  o.keep_layers = true;
  return o;
}

void ExpectCandidatesClearOfHoles(const cv::Mat& candidate_mask, const cv::Mat& valid,
                                  float radius_px) {
  cv::Mat to_hole;
  cv::distanceTransform(valid, to_hole, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  for (int v = 0; v < candidate_mask.rows; ++v)
    for (int u = 0; u < candidate_mask.cols; ++u) {
      if (!candidate_mask.at<uint8_t>(v, u)) continue;
      ASSERT_TRUE(valid.at<uint8_t>(v, u)) << u << "," << v;
      ASSERT_GE(to_hole.at<float>(v, u), radius_px - 1.0f) << u << "," << v;
    }
}

}  // namespace lander::test_support
