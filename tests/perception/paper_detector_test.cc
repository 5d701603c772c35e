#include "autonomy/perception/paper_detector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "autonomy/perception/site_pipeline.h"
#include "tests/support/camera_poses.h"
#include "tests/support/detector_frame.h"
#include "tests/support/ray_caster.h"

namespace lander::perception {
namespace {

using test_support::Box;
using test_support::LookingDown;
using test_support::Plane;
using test_support::Scene;
using test_support::TiltedPlane;
using test_support::WithLayers;

constexpr double kFootprint = 0.5;  // m

FrameInput Frame(const Scene& scene, const msgs::CameraIntrinsics& k,
                 const Eigen::Isometry3d& T_W_C) {
  return test_support::SceneFrame(scene, k, T_W_C, kFootprint);
}

// the world point of every candidate pixel of a frame, with its pixel
struct CandidatePoint {
  int u, v;
  Eigen::Vector3d p_W;
};
std::vector<CandidatePoint> CandidatePoints(const FrameResult& r, const FrameInput& in,
                                            const msgs::CameraIntrinsics& k,
                                            const Eigen::Isometry3d& T_W_C) {
  std::vector<CandidatePoint> out;
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      if (!r.candidate_mask.at<uint8_t>(v, u)) continue;
      out.push_back({u, v, test_support::PixelToWorld(k, T_W_C, u, v, in.depth.at<float>(v, u))});
    }
  return out;
}

// distance in px from pixel (u, v) to the first pixel outside the image
double BorderDistance(int u, int v, int cols, int rows) {
  return std::min(std::min(u + 1, cols - u), std::min(v + 1, rows - v));
}

TEST(PaperDetector, LevelPlaneHasSitesEverywhereButWithinTheFootprintOfTheBorder) {
  const auto k = msgs::CameraIntrinsics::FromFovy(320, 240, 60.0);
  const FrameInput in = Frame({{Plane{}}, {}, {}}, k, LookingDown({0, 0, 10}));
  PaperDetector detector(WithLayers());
  const FrameResult r = detector.Detect(in);
  ASSERT_EQ(r.status, FrameStatus::kOk) << r.message;
  EXPECT_EQ(r.valid_pixels, k.width * k.height);
  const double radius_px = k.fx * kFootprint / 10.0;  // pinhole projection of the footprint
  int wrong = 0;
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      const bool expected = BorderDistance(u, v, k.width, k.height) >= radius_px;
      wrong += expected != (r.candidate_mask.at<uint8_t>(v, u) != 0);
    }
  EXPECT_EQ(wrong, 0);
  ASSERT_FALSE(r.dense.empty());
  for (const DenseSite& s : r.dense) {
    EXPECT_NEAR(s.p_W.z(), 0.0, 1e-4);
    EXPECT_NEAR(s.slope_deg, 0.0, 0.1);
  }
}

class TiltedPlaneTest : public ::testing::TestWithParam<double> {};  // camera roll, deg

TEST_P(TiltedPlaneTest, TenDegreesGivesSitesTwentyDoesNot) {
  const double roll = GetParam();
  const auto k = msgs::CameraIntrinsics::FromFovy(320, 240, 60.0);
  const Eigen::Isometry3d T_W_C = LookingDown({0, 0, 10}, roll);
  PaperDetector detector(WithLayers());

  const FrameResult ten = detector.Detect(Frame({{TiltedPlane(10.0)}, {}, {}}, k, T_W_C));
  ASSERT_EQ(ten.status, FrameStatus::kOk) << ten.message;
  EXPECT_GT(ten.candidate_pixels, k.width * k.height / 4);
  ASSERT_FALSE(ten.dense.empty());
  // normals are in the world frame: the slope is the plane's whatever the camera's roll
  for (const DenseSite& s : ten.dense) EXPECT_NEAR(s.slope_deg, 10.0, 0.2);

  const FrameResult twenty = detector.Detect(Frame({{TiltedPlane(20.0)}, {}, {}}, k, T_W_C));
  ASSERT_EQ(twenty.status, FrameStatus::kOk) << twenty.message;
  EXPECT_EQ(twenty.candidate_pixels, 0);
  EXPECT_TRUE(twenty.dense.empty());
}

INSTANTIATE_TEST_SUITE_P(CameraLevelAndRolled, TiltedPlaneTest, ::testing::Values(0.0, 10.0));

TEST(PaperDetector, SteepnessScoreIsTheGaussianOfTheWorldFrameSlope) {
  const auto k = msgs::CameraIntrinsics::FromFovy(160, 120, 60.0);
  PaperDetector detector(WithLayers());
  for (const double roll : {0.0, 10.0}) {
    const FrameResult r =
        detector.Detect(Frame({{TiltedPlane(10.0)}, {}, {}}, k, LookingDown({0, 0, 10}, roll)));
    const cv::Mat& j_n = r.FindLayer("steepness")->map;
    const double theta = 10.0 / 15.0;  // in units of theta_th
    EXPECT_NEAR(j_n.at<float>(60, 80), std::exp(-theta * theta / 2.0), 1e-3) << "roll " << roll;
  }
}

// horizontal distance from p to an axis-aligned box's footprint (0 inside)
double DistanceToBox(const Eigen::Vector3d& p, const Box& b) {
  const double dx = std::max({b.min.x() - p.x(), 0.0, p.x() - b.max.x()});
  const double dy = std::max({b.min.y() - p.y(), 0.0, p.y() - b.max.y()});
  return std::hypot(dx, dy);
}

TEST(PaperDetector, NoSiteFootprintOverlapsABoxOrItsEdge) {
  const auto k = msgs::CameraIntrinsics::FromFovy(640, 480, 60.0);
  const Box box{{1.0, 0.5, 0.0}, {1.5, 1.0, 0.5}};
  const Eigen::Isometry3d T_W_C = LookingDown({0, 0, 10});
  const FrameInput in = Frame({{Plane{}}, {box}, {}}, k, T_W_C);
  // an edge is located to a pixel: allow one pixel's width at the ground (~2.4 cm at 10 m)
  const double pixel_m = 10.0 / k.fx;
  // the sim preset, and a low threshold that leaves the footprint filter as the binding test
  for (const double threshold : {0.72, 0.3}) {
    PaperDetectorOptions options = WithLayers();
    options.threshold = threshold;
    PaperDetector detector(options);
    const FrameResult r = detector.Detect(in);
    ASSERT_EQ(r.status, FrameStatus::kOk) << r.message;
    ASSERT_GT(r.candidate_pixels, 0);
    double closest = 1e9;
    for (const auto& [u, v, p] : CandidatePoints(r, in, k, T_W_C)) {
      ASSERT_LT(p.z(), 0.01) << "a site on the box top at " << u << "," << v;
      closest = std::min(closest, DistanceToBox(p, box));
    }
    EXPECT_GE(closest, kFootprint - pixel_m) << "threshold " << threshold;
    if (threshold < 0.5) {
      EXPECT_LT(closest, kFootprint + 10 * pixel_m) << "the footprint filter is far too cautious";
    }
    for (const DenseSite& s : r.dense) EXPECT_GE(DistanceToBox(s.p_W, box), kFootprint - pixel_m);
  }

  // the same frame as often as a site needs views to be offered (SiteMapOptions::min_views)
  const PerceptionOptions options;
  SitePipeline pipeline(options);
  PipelineResult p;
  for (int view = 0; view < options.sites.min_views; ++view) p = pipeline.Process(in);
  ASSERT_FALSE(p.clusters.sites.empty());
  for (const LandingSite& s : p.clusters.sites)
    EXPECT_GE(DistanceToBox(s.p_W, box), kFootprint - pixel_m) << "site " << s.id;
}

// a 3 m square slab 2 m high in open ground, seen from 12 m: its centre is 1.5 m (3 footprint
// radii) from its edges, the open ground far more. eq. 3 normalised over the frame scores the
// slab's centre low against the open ground, and no pixel of the slab is a candidate; with the
// flatness capped at 3 footprint radii (the default) the slab holds candidates, all a footprint
// from its edges. either way the verdict on the slab's centre is safe
TEST(PaperDetector, CappedFlatnessLetsAClearSlabScoreBesideOpenGround) {
  const auto k = msgs::CameraIntrinsics::FromFovy(640, 480, 60.0);
  const Box slab{{1.0, 0.0, 0.0}, {4.0, 3.0, 2.0}};
  const Eigen::Isometry3d T_W_C = LookingDown({-3, 0, 12});
  const FrameInput in = Frame({{Plane{}}, {slab}, {}}, k, T_W_C);
  const double pixel_m = 10.0 / k.fx;
  const auto on_slab = [&](const FrameResult& r) {
    int n = 0;
    for (const auto& [u, v, p] : CandidatePoints(r, in, k, T_W_C)) {
      if (p.z() < 1.99) continue;
      ++n;
      const double clearance = std::min(std::min(p.x() - slab.min.x(), slab.max.x() - p.x()),
                                        std::min(p.y() - slab.min.y(), slab.max.y() - p.y()));
      EXPECT_GE(clearance, kFootprint - pixel_m) << u << "," << v;
    }
    return n;
  };
  PaperDetectorOptions eq3 = WithLayers();
  eq3.flatness_full_clearance = 0.0;
  const FrameResult uncapped = PaperDetector(eq3).Detect(in);
  ASSERT_EQ(uncapped.status, FrameStatus::kOk) << uncapped.message;
  EXPECT_GT(uncapped.candidate_pixels, 0);  // the open ground holds sites
  EXPECT_EQ(on_slab(uncapped), 0);
  // the verdict that the evidence over frames counts is the geometry's, not the score's: the
  // slab's centre is safe though not a candidate, the ground beside its foot unsafe
  const auto verdict = [&](const Eigen::Vector3d& p_W) {
    const Eigen::Vector3d p_C = T_W_C.inverse() * p_W;
    const int u = static_cast<int>(std::lround(k.fx * p_C.x() / p_C.z() + k.cx));
    const int v = static_cast<int>(std::lround(k.fy * p_C.y() / p_C.z() + k.cy));
    return static_cast<PixelVerdict>(uncapped.verdicts.verdict.at<uint8_t>(v, u));
  };
  EXPECT_EQ(verdict({2.5, 1.5, 2.0}), PixelVerdict::kSafe);
  EXPECT_EQ(verdict({0.8, 1.5, 0.0}), PixelVerdict::kUnsafe);
  const FrameResult capped = PaperDetector(WithLayers()).Detect(in);
  ASSERT_EQ(capped.status, FrameStatus::kOk) << capped.message;
  EXPECT_GT(on_slab(capped), 100);
}

TEST(PaperDetector, NanHolesNeverBecomeSitesAndKeepAFootprintAway) {
  const auto k = msgs::CameraIntrinsics::FromFovy(320, 240, 60.0);
  FrameInput in = Frame({{Plane{}}, {}, {}}, k, LookingDown({0, 0, 10}));
  cv::circle(in.depth, {100, 120}, 15, cv::Scalar(std::nan("")), cv::FILLED);
  for (int i = 0; i < 40; ++i) in.depth.at<float>((i * 37) % 240, (i * 91) % 320) = std::nanf("");
  in.depth.at<float>(10, 300) = 50.0f;  // beyond max_depth: invalid too
  PaperDetector detector(WithLayers());
  const FrameResult r = detector.Detect(in);
  ASSERT_EQ(r.status, FrameStatus::kOk) << r.message;
  ASSERT_GT(r.candidate_pixels, 0);

  const cv::Mat valid = (in.depth == in.depth) & (in.depth <= 20.0f);  // NaN != NaN
  const float radius_px = static_cast<float>(k.fx * kFootprint / 10.0);
  ASSERT_NO_FATAL_FAILURE(
      test_support::ExpectCandidatesClearOfHoles(r.candidate_mask, valid, radius_px));
  for (const DenseSite& s : r.dense)
    EXPECT_TRUE(valid.at<uint8_t>(cvRound(s.pixel.y), cvRound(s.pixel.x)));
}

TEST(PaperDetector, DegenerateImagesGiveEmptyResults) {
  PaperDetector detector;
  FrameInput in;
  in.intrinsics = msgs::CameraIntrinsics::FromFovy(64, 48, 60.0);
  in.depth = cv::Mat(48, 64, CV_32F, cv::Scalar(std::nan("")));
  FrameResult r = detector.Detect(in);
  EXPECT_EQ(r.status, FrameStatus::kNoValidDepth);
  EXPECT_TRUE(r.dense.empty());
  EXPECT_NE(r.message.find("no sites"), std::string::npos) << r.message;

  for (const int size : {1, 2, 4}) {
    in.intrinsics = msgs::CameraIntrinsics::FromFovy(size, size, 60.0);
    in.depth = cv::Mat(size, size, CV_32F, cv::Scalar(10.0f));
    r = detector.Detect(in);
    EXPECT_EQ(r.status, FrameStatus::kImageTooSmall) << size;
    EXPECT_TRUE(r.dense.empty());
  }
  in.intrinsics = msgs::CameraIntrinsics::FromFovy(5, 5, 60.0);
  in.depth = cv::Mat(5, 5, CV_32F, cv::Scalar(10.0f));
  r = detector.Detect(in);
  EXPECT_EQ(r.status, FrameStatus::kOk) << r.message;
  EXPECT_TRUE(r.dense.empty()) << "a 5x5 image cannot hold a 0.5 m footprint at 10 m";
}

TEST(PaperDetector, BadInputIsReportedNotThrown) {
  PaperDetector detector;
  FrameInput in;
  in.intrinsics = msgs::CameraIntrinsics::FromFovy(64, 48, 60.0);
  in.depth = cv::Mat(48, 64, CV_64F, cv::Scalar(10.0));
  FrameResult r = detector.Detect(in);
  EXPECT_EQ(r.status, FrameStatus::kInvalidInput);
  EXPECT_NE(r.message.find("depth"), std::string::npos) << r.message;

  in.depth = cv::Mat(48, 64, CV_32F, cv::Scalar(10.0f));
  in.footprint_radius = -1.0;
  r = detector.Detect(in);
  EXPECT_EQ(r.status, FrameStatus::kInvalidInput);
  EXPECT_NE(r.message.find("footprint_radius"), std::string::npos) << r.message;

  in.footprint_radius = 0.5;
  in.intrinsics.fx = std::nan("");
  r = detector.Detect(in);
  EXPECT_NE(r.message.find("intrinsics.fx"), std::string::npos) << r.message;

  in.intrinsics = msgs::CameraIntrinsics::FromFovy(65, 48, 60.0);
  r = detector.Detect(in);
  EXPECT_NE(r.message.find("does not match"), std::string::npos) << r.message;
}

TEST(PaperDetector, EveryStageIsTimedInTableOrder) {
  const auto k = msgs::CameraIntrinsics::FromFovy(160, 120, 60.0);
  PaperDetector detector;
  const FrameResult r = detector.Detect(Frame({{Plane{}}, {}, {}}, k, LookingDown({0, 0, 10})));
  const char* stages[] = {"depth_accuracy", "flatness",  "steepness",
                          "energy",         "final_map", "dense_detection"};
  ASSERT_EQ(r.timing.stages.size(), std::size(stages));
  for (size_t i = 0; i < std::size(stages); ++i) {
    EXPECT_EQ(r.timing.stages[i].name, stages[i]);
    EXPECT_GE(r.timing.stages[i].ms, 0.0);
    EXPECT_GT(r.timing.stages[i].bytes, 0u);
  }
  EXPECT_NE(FormatTimingTable(r.timing).find("total"), std::string::npos);
}

TEST(PaperDetector, IsDeterministic) {
  const auto k = msgs::CameraIntrinsics::FromFovy(320, 240, 60.0);
  const FrameInput in =
      Frame({{Plane{}}, {Box{{1, 0.5, 0}, {1.5, 1, 0.5}}}, {}}, k, LookingDown({0.3, -0.2, 8}, 5));
  PaperDetector a, b;
  const FrameResult ra = a.Detect(in), rb = b.Detect(in), ra2 = a.Detect(in);
  ASSERT_EQ(ra.dense.size(), rb.dense.size());
  ASSERT_EQ(ra.dense.size(), ra2.dense.size());
  for (size_t i = 0; i < ra.dense.size(); ++i) {
    EXPECT_EQ(ra.dense[i].p_W, rb.dense[i].p_W);
    EXPECT_EQ(ra.dense[i].score, rb.dense[i].score);
    EXPECT_EQ(ra.dense[i].p_W, ra2.dense[i].p_W);
  }
}

TEST(PaperDetector, LargerFootprintNeverAddsCandidates) {
  const auto k = msgs::CameraIntrinsics::FromFovy(320, 240, 60.0);
  FrameInput in =
      Frame({{Plane{}}, {Box{{1, 0.5, 0}, {1.5, 1, 0.5}}}, {}}, k, LookingDown({0, 0, 10}));
  PaperDetector detector;
  int previous = k.width * k.height + 1;
  for (const double radius : {0.2, 0.5, 1.0, 2.0}) {
    in.footprint_radius = radius;
    const int candidates = detector.Detect(in).candidate_pixels;
    EXPECT_LE(candidates, previous) << radius;
    previous = candidates;
  }
}

}  // namespace
}  // namespace lander::perception
