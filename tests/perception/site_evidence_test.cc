// evidence over frames in the global list: a site is offered to the clustering only once its last
// min_views views found it safe, an unsafe view withdraws it, a hidden one says nothing. the
// frames here are a camera 10 m above level ground at z = 0 with hand-made verdict maps
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "autonomy/perception/site_map.h"
#include "tests/support/camera_poses.h"

namespace lander::perception {
namespace {

const msgs::CameraIntrinsics kK = msgs::CameraIntrinsics::FromFovy(64, 48, 60.0);
const Eigen::Isometry3d kT_W_C = test_support::LookingDown({0.0, 0.0, 10.0});

DenseSite At(double x, double y, float score = 0.9f) {
  DenseSite s;
  s.p_W = {x, y, 0.0};
  s.score = score;
  return s;
}

// one frame: depth 10 m everywhere (the ground), every pixel given the same verdict and score
struct Frame {
  cv::Mat depth = cv::Mat(48, 64, CV_32F, cv::Scalar(10.0f));
  PixelVerdicts verdicts{cv::Mat(48, 64, CV_8U, cv::Scalar(0)),
                         cv::Mat(48, 64, CV_32F, cv::Scalar(std::nanf("")))};
  Frame(PixelVerdict verdict, float score = 0.8f) {
    verdicts.verdict.setTo(static_cast<int>(verdict));
    if (verdict == PixelVerdict::kSafe) verdicts.score.setTo(score);
  }
  FrameView View() const { return {&depth, kK, kT_W_C, &verdicts}; }
};

TEST(SiteEvidence, ASiteIsOfferedOnlyAfterMinViewsSafeViews) {
  SiteMap map;  // min_views 3
  ASSERT_EQ(map.options().min_views, 3);
  map.Insert({At(0.0, 0.0)}, 0);  // the first safe view: the dense site itself
  EXPECT_TRUE(map.Cluster().sites.empty());
  const Frame safe(PixelVerdict::kSafe, 0.7f);
  EXPECT_EQ(map.Observe(safe.View(), 1).safe, 1);
  EXPECT_TRUE(map.Cluster().sites.empty());
  const ObserveResult third = map.Observe(safe.View(), 2);
  EXPECT_EQ(third.confirmed, 1);
  const ClusterResult r = map.Cluster();
  ASSERT_EQ(r.sites.size(), 1u);
  const GlobalSite& g = map.sites()[0];
  EXPECT_EQ(g.safe_views, 3);
  EXPECT_EQ(g.unsafe_views, 0);
  // scores 0.9, 0.7, 0.7: mean 0.7667, sample std dev 0.1155, range 0.7..0.9
  EXPECT_NEAR(g.score_mean, (0.9 + 0.7 + 0.7) / 3, 1e-6);
  EXPECT_NEAR(g.ScoreStdDev(), std::sqrt(((0.9 - 0.76667) * (0.9 - 0.76667) +
                                          2 * (0.7 - 0.76667) * (0.7 - 0.76667)) /
                                         2),
              1e-4);
  EXPECT_FLOAT_EQ(g.score_min, 0.7f);
  EXPECT_FLOAT_EQ(g.score_max, 0.9f);
  EXPECT_NEAR(r.sites[0].mean_score, g.score_mean, 1e-6);
}

TEST(SiteEvidence, ALaterUnsafeViewWithdrawsItUntilConfirmedAgain) {
  SiteMap map;
  map.Insert({At(1.0, -0.5)}, 0);
  const Frame safe(PixelVerdict::kSafe), unsafe(PixelVerdict::kUnsafe);
  map.Observe(safe.View(), 1);
  map.Observe(safe.View(), 2);
  ASSERT_EQ(map.Cluster().sites.size(), 1u);
  EXPECT_EQ(map.Observe(unsafe.View(), 3).withdrawn, 1);
  EXPECT_TRUE(map.Cluster().sites.empty());
  EXPECT_EQ(map.sites()[0].unsafe_views, 1);
  map.Observe(safe.View(), 4);
  map.Observe(safe.View(), 5);
  EXPECT_TRUE(map.Cluster().sites.empty());  // two safe views since: not yet
  map.Observe(safe.View(), 6);
  EXPECT_EQ(map.Cluster().sites.size(), 1u);
}

TEST(SiteEvidence, AHiddenOrUnjudgedSiteGetsNoView) {
  SiteMap map;
  map.Insert({At(0.0, 0.0)}, 0);
  Frame hidden(PixelVerdict::kUnsafe);
  hidden.depth.setTo(9.0f);  // something 1 m in front of it, beyond 0.15 m + 3 % of 10 m
  EXPECT_EQ(map.Observe(hidden.View(), 1).judged, 0);
  Frame near(PixelVerdict::kUnsafe);
  near.depth.setTo(9.6f);  // 0.4 m: within 0.45 m, the same surface
  EXPECT_EQ(map.Observe(near.View(), 2).unsafe, 1);
  const Frame unjudged(PixelVerdict::kUnjudged);
  EXPECT_EQ(map.Observe(unjudged.View(), 3).judged, 0);
  // behind the camera, or outside the image: not viewed
  SiteMap far;
  far.Insert({At(40.0, 0.0)}, 0);
  EXPECT_EQ(far.Observe(Frame(PixelVerdict::kUnsafe).View(), 1).judged, 0);
  EXPECT_EQ(map.sites()[0].unsafe_views, 1);
}

TEST(SiteEvidence, ADenseSiteOfTheFrameCountsOnceAndBeforeThePixel) {
  SiteMap map;
  map.Insert({At(0.0, 0.0), At(0.05, 0.0)}, 0);  // two dense sites of one frame, one listed site
  EXPECT_EQ(map.size(), 1u);
  EXPECT_EQ(map.sites()[0].safe_views, 1);
  // a frame that found it again as a dense site, whatever its pixel says
  map.Insert({At(0.02, 0.01)}, 1);
  EXPECT_EQ(map.Observe(Frame(PixelVerdict::kUnsafe).View(), 1).judged, 0);
  EXPECT_EQ(map.sites()[0].safe_views, 2);
  EXPECT_EQ(map.sites()[0].unsafe_views, 0);
}

// single linkage over the offered sites only: withdrawing the middle of a chain splits it
TEST(SiteEvidence, WithdrawingTheLinkOfAChainSplitsItsCluster) {
  SiteMapOptions options;
  options.min_views = 1;
  SiteMap map(options);
  map.Insert({At(-0.8, 0.0), At(-0.4, 0.0), At(0.0, 0.0), At(0.4, 0.0), At(0.8, 0.0)}, 0);
  ASSERT_EQ(map.Cluster().sites.size(), 1u);  // 0.4 m apart: one chain
  // the next frame judges only the middle, unsafe
  Frame frame(PixelVerdict::kUnjudged);
  const Eigen::Vector3d p_C = kT_W_C.inverse() * Eigen::Vector3d(0, 0, 0);
  const int u = static_cast<int>(std::lround(kK.fx * p_C.x() / p_C.z() + kK.cx));
  const int v = static_cast<int>(std::lround(kK.fy * p_C.y() / p_C.z() + kK.cy));
  frame.verdicts.verdict.at<uint8_t>(v, u) = static_cast<uint8_t>(PixelVerdict::kUnsafe);
  EXPECT_EQ(map.Observe(frame.View(), 1).withdrawn, 1);
  const ClusterResult split = map.Cluster();
  ASSERT_EQ(split.sites.size(), 2u);
  EXPECT_EQ(split.sites[0].members + split.sites[1].members, 4);
}

// min_views 1 without withdrawal is the paper's list: every inserted site clusters at once and
// stays, whatever later frames say
TEST(SiteEvidence, OneViewWithoutWithdrawalIsThePapersSingleFrameList) {
  SiteMapOptions options;
  options.min_views = 1;
  options.withdraw_unsafe = false;
  SiteMap map(options);
  map.Insert({At(0.0, 0.0), At(3.0, 0.0)}, 0);
  EXPECT_EQ(map.Cluster().sites.size(), 2u);
  map.Observe(Frame(PixelVerdict::kUnsafe).View(), 1);
  EXPECT_EQ(map.Cluster().sites.size(), 2u);
  EXPECT_EQ(map.sites()[0].unsafe_views, 1);
}

TEST(SiteEvidence, OptionsAreValidated) {
  SiteMapOptions options;
  EXPECT_EQ(options.Validate(), "");
  options.min_views = 0;
  EXPECT_NE(options.Validate().find("min_views"), std::string::npos);
  options = {};
  options.depth_tolerance = -1;
  EXPECT_NE(options.Validate().find("depth_tolerance"), std::string::npos);
}

}  // namespace
}  // namespace lander::perception
