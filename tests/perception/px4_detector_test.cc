#include "autonomy/perception/px4_detector.h"

#include <gtest/gtest.h>

#include "autonomy/perception/site_pipeline.h"
#include "tests/support/camera_poses.h"
#include "tests/support/detector_frame.h"
#include "tests/support/ray_caster.h"

namespace lander::perception {
namespace {

// the testbed's camera: 640x480, 60 deg vertical field of view
FrameInput Frame(const test_support::Scene& scene, const Eigen::Vector3d& camera_p_W) {
  return test_support::SceneFrame(scene, msgs::CameraIntrinsics::FromFovy(640, 480, 60.0),
                                  test_support::LookingDown(camera_p_W));
}

TEST(Px4Detector, FlatPlaneIsLandable) {
  Px4Detector detector;
  EXPECT_EQ(detector.cells(), 40);  // 10 m / 0.25 m, as PX4
  const FrameResult r = detector.Detect(Frame({{test_support::Plane{}}, {}, {}}, {0.1, -0.2, 6.0}));
  ASSERT_EQ(r.status, FrameStatus::kOk) << r.message;
  ASSERT_FALSE(r.dense.empty());
  bool under_vehicle = false;
  for (const DenseSite& s : r.dense) {
    EXPECT_NEAR(s.p_W.z(), 0.0, 1e-3);
    EXPECT_NEAR(s.slope_deg, 0.0, 0.1);
    EXPECT_GT(s.score, 0.4f);
    under_vehicle |= std::hypot(s.p_W.x() - 0.1, s.p_W.y() + 0.2) < 0.25;
  }
  EXPECT_TRUE(under_vehicle);
}

// a 0.25 m cell at range r holds (0.25 fy / r)^2 points: at the hard suite's 12 m survey 75 of
// them, fewer than PX4's own 100 (which judged no cell there), more than the 25 the baseline needs
TEST(Px4Detector, AFlatPlaneAtTheSurveyAltitudeIsLandable) {
  const test_support::Scene plane{{test_support::Plane{}}, {}, {}};
  Px4Detector detector;
  const FrameResult r = detector.Detect(Frame(plane, {0.0, 0.0, 12.0}));
  ASSERT_EQ(r.status, FrameStatus::kOk) << r.message;
  EXPECT_FALSE(r.dense.empty());

  Px4DetectorOptions px4_own;
  px4_own.n_points_threshold = 100.0;
  Px4Detector as_shipped_by_px4(px4_own);
  EXPECT_TRUE(as_shipped_by_px4.Detect(Frame(plane, {0.0, 0.0, 12.0})).dense.empty());
}

TEST(Px4Detector, RubbleLikeRandomSurfaceIsNot) {
  test_support::Scene rubble{
      {test_support::Plane{}}, {}, test_support::RandomColumns({-6, -6}, 60, 60, 0.2, 0.6, 42)};
  Px4Detector detector;
  const FrameResult r = detector.Detect(Frame(rubble, {0, 0, 6.0}));
  ASSERT_EQ(r.status, FrameStatus::kOk) << r.message;
  EXPECT_TRUE(r.dense.empty()) << r.dense.size() << " sites on rubble";
}

TEST(Px4Detector, WithoutWarmStartItWaitsLikePx4) {
  Px4DetectorOptions o;
  o.warm_start = false;
  Px4Detector detector(o);
  const FrameInput in = Frame({{test_support::Plane{}}, {}, {}}, {0, 0, 6.0});
  // the hysteresis starts at 0 and needs 1 - 0.9^n > 0.4, i.e. n >= 5 frames
  for (int frame = 1; frame <= 4; ++frame) EXPECT_TRUE(detector.Detect(in).dense.empty()) << frame;
  EXPECT_FALSE(detector.Detect(in).dense.empty());
  detector.Reset();
  EXPECT_TRUE(detector.Detect(in).dense.empty());
}

TEST(Px4Detector, SwapsInBehindTheSameInterface) {
  PerceptionOptions o;
  o.detector = DetectorKind::kPx4;
  SitePipeline pipeline(o);
  EXPECT_EQ(pipeline.detector().Name(), "px4");
  // as many views as a site needs to be offered (SiteMapOptions::min_views)
  PipelineResult r;
  for (int view = 0; view < o.sites.min_views; ++view) {
    r = pipeline.Process(Frame({{test_support::Plane{}}, {}, {}}, {0, 0, 6.0}));
  }
  ASSERT_EQ(r.frame.status, FrameStatus::kOk);
  ASSERT_EQ(r.clusters.sites.size(), 1u);
  EXPECT_NEAR(r.clusters.sites[0].p_W.head<2>().norm(), 0.0, 0.5);
  EXPECT_GT(r.timing.stages.size(), 5u);
}

TEST(Px4Detector, TheGridFollowsTheVehicle) {
  Px4Detector detector;
  const test_support::Scene plane{{test_support::Plane{}}, {}, {}};
  detector.Detect(Frame(plane, {0, 0, 6.0}));
  const FrameResult moved = detector.Detect(Frame(plane, {20, 0, 6.0}));
  ASSERT_FALSE(moved.dense.empty());
  for (const DenseSite& s : moved.dense) EXPECT_NEAR(s.p_W.x(), 20.0, 5.0);
}

TEST(Px4Detector, AllNanDepthGivesNoSites) {
  Px4Detector detector;
  FrameInput in = Frame({{}, {}, {}}, {0, 0, 6.0});
  const FrameResult r = detector.Detect(in);
  EXPECT_EQ(r.status, FrameStatus::kNoValidDepth);
  EXPECT_TRUE(r.dense.empty());
}

}  // namespace
}  // namespace lander::perception
