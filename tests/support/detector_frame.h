// what the landing-site detector tests feed the detectors (an analytic scene's exact depth), and a
// check of what they give
#pragma once

#include <Eigen/Geometry>

#include "autonomy/perception/frame.h"
#include "autonomy/perception/paper_detector.h"
#include "tests/support/ray_caster.h"

namespace lander::test_support {

// the exact depth of scene at T_W_C, the vehicle at the camera, with the given footprint
perception::FrameInput SceneFrame(
    const Scene& scene, const msgs::CameraIntrinsics& k, const Eigen::Isometry3d& T_W_C,
    double footprint_radius = perception::FrameInput{}.footprint_radius);

// the paper's detector keeping its cost maps, for the tests that read them
perception::PaperDetectorOptions WithLayers();

// every candidate pixel holds valid depth (valid: CV_8U, nonzero there) and lies at least
// radius_px - 1 px from the nearest invalid one: unknown ground keeps a footprint away. stops at
// the first pixel that does not; wrap it in ASSERT_NO_FATAL_FAILURE
void ExpectCandidatesClearOfHoles(const cv::Mat& candidate_mask, const cv::Mat& valid,
                                  float radius_px);

}  // namespace lander::test_support
