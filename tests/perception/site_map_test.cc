#include "autonomy/perception/site_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "autonomy/perception/site_pipeline.h"
#include "tests/support/camera_poses.h"
#include "tests/support/detector_frame.h"
#include "tests/support/ray_caster.h"

namespace lander::perception {
namespace {

DenseSite At(double x, double y, double z, float score = 0.9f) {
  DenseSite s;
  s.p_W = {x, y, z};
  s.score = score;
  return s;
}

// the paper's single-frame list: every inserted site offered at once and never withdrawn (the
// evidence over frames has its own tests, site_evidence_test.cc)
SiteMapOptions SingleFrame() {
  SiteMapOptions options;
  options.min_views = 1;
  options.withdraw_unsafe = false;
  return options;
}

// a square patch of side `side` centred on (cx, cy) with the given spacing
std::vector<DenseSite> Patch(double cx, double cy, double z, double side, double spacing,
                             float score = 0.9f) {
  std::vector<DenseSite> out;
  const int n = static_cast<int>(std::round(side / spacing));
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      out.push_back(At(cx - side / 2 + i * spacing, cy - side / 2 + j * spacing, z, score));
  return out;
}

TEST(SiteMap, TheSameSiteSeenInManyFramesStaysOneEntry) {
  SiteMap map;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  for (int frame = 0; frame < 50; ++frame) {
    const InsertResult r =
        map.Insert({At(3 + jitter(rng), -2 + jitter(rng), 1 + jitter(rng) * 0.1)}, frame);
    EXPECT_EQ(r.offered, 1);
  }
  ASSERT_EQ(map.size(), 1u);
  EXPECT_EQ(map.sites()[0].observations, 50);
  EXPECT_EQ(map.sites()[0].safe_views, 50);
  EXPECT_EQ(map.sites()[0].frame, 0);
}

TEST(SiteMap, ManyFramesOfOnePlaneDoNotGrowTheList) {
  const auto k = msgs::CameraIntrinsics::FromFovy(320, 240, 60.0);
  SitePipeline pipeline(PerceptionOptions{});
  test_support::Scene scene{{test_support::Plane{}}, {}, {}};
  size_t after_first = 0;
  for (int frame = 0; frame < 10; ++frame) {
    const FrameInput in = test_support::SceneFrame(
        scene, k, test_support::LookingDown({0.01 * frame, -0.01 * frame, 10.0}));
    const PipelineResult r = pipeline.Process(in);
    ASSERT_EQ(r.frame.status, FrameStatus::kOk);
    if (frame == 0) after_first = pipeline.site_map().size();
    // offered once the plane's sites have had min_views views
    const size_t expected = frame + 1 >= PerceptionOptions{}.sites.min_views ? 1u : 0u;
    ASSERT_EQ(r.clusters.sites.size(), expected) << "one level plane is one landing site";
  }
  EXPECT_GT(after_first, 100u);
  EXPECT_LE(pipeline.site_map().size(), after_first + after_first / 10);
}

TEST(SiteMap, TwoGroupsTwoMetresApartGiveTwoSitesAtTheirCentroids) {
  SiteMap map(SingleFrame());
  std::vector<DenseSite> dense = Patch(0.0, 0.0, 0.0, 1.2, 0.3);
  const std::vector<DenseSite> second = Patch(2.0, 0.0, 0.0, 1.2, 0.3, 0.8f);
  dense.insert(dense.end(), second.begin(), second.end());
  EXPECT_EQ(map.Insert(dense, 0).added, 50);
  const ClusterResult r = map.Cluster();
  ASSERT_EQ(r.sites.size(), 2u);
  // by score: the first patch first
  EXPECT_LT((r.sites[0].p_W - Eigen::Vector3d(0, 0, 0)).norm(), 1e-9);
  EXPECT_LT((r.sites[1].p_W - Eigen::Vector3d(2, 0, 0)).norm(), 1e-9);
  EXPECT_EQ(r.sites[0].members, 25);
  EXPECT_EQ(r.sites[1].members, 25);
  EXPECT_FALSE(r.sites[0].snapped);
  EXPECT_NEAR(r.sites[0].mean_score, 0.9, 1e-6);
  EXPECT_NEAR(r.sites[1].mean_score, 0.8, 1e-6);
}

TEST(SiteMap, AZStepSplitsOverlappingGroups) {
  SiteMap map(SingleFrame());  // sim preset: 0.01 m in z
  std::vector<DenseSite> dense = Patch(0, 0, 0.0, 1.2, 0.3);
  const std::vector<DenseSite> roof = Patch(1.35, 0, 0.5, 1.2, 0.3);
  dense.insert(dense.end(), roof.begin(), roof.end());
  map.Insert(dense, 0);
  EXPECT_EQ(map.Cluster().sites.size(), 2u);
}

TEST(SiteMap, ARingSnapsToAMemberInsteadOfItsEmptyCentre) {
  SiteMap map(SingleFrame());
  std::vector<DenseSite> ring;
  for (int i = 0; i < 60; ++i) {
    const double a = 2 * M_PI * i / 60;
    ring.push_back(At(5 + 3 * std::cos(a), 2 * std::sin(a) + 1, 0.0, i == 17 ? 0.95f : 0.8f));
  }
  map.Insert(ring, 0);
  const ClusterResult r = map.Cluster();
  ASSERT_EQ(r.sites.size(), 1u);
  const LandingSite& s = r.sites[0];
  EXPECT_EQ(s.members, 60);
  EXPECT_TRUE(s.snapped);
  EXPECT_NEAR(s.centroid_W.x(), 5.0, 1e-9);
  // the site is itself a detected spot
  bool is_member = false;
  for (const GlobalSite& g : map.sites()) is_member |= g.p_W == s.p_W;
  EXPECT_TRUE(is_member);
  EXPECT_EQ(map.sites()[s.representative].p_W, s.p_W);
}

TEST(SiteMap, IdsAreStableAndOrderIsDeterministic) {
  SiteMap a(SingleFrame()), b(SingleFrame());
  const std::vector<DenseSite> first = Patch(0, 0, 0, 1.2, 0.3);
  a.Insert(first, 0);
  b.Insert(first, 0);
  const int id = a.Cluster().sites.at(0).id;
  // the cluster grows; a second, better group appears
  const std::vector<DenseSite> more = Patch(0.9, 0, 0, 0.6, 0.3);
  const std::vector<DenseSite> other = Patch(10, 0, 0, 1.2, 0.3, 0.99f);
  for (SiteMap* m : {&a, &b}) {
    m->Insert(more, 1);
    m->Insert(other, 2);
  }
  const ClusterResult ra = a.Cluster(), rb = b.Cluster();
  ASSERT_EQ(ra.sites.size(), 2u);
  EXPECT_EQ(ra.sites[1].id, id) << "the grown cluster keeps its id";
  EXPECT_GT(ra.sites[0].mean_score, ra.sites[1].mean_score);
  ASSERT_EQ(ra.sites.size(), rb.sites.size());
  for (size_t i = 0; i < ra.sites.size(); ++i) {
    EXPECT_EQ(ra.sites[i].id, rb.sites[i].id);
    EXPECT_EQ(ra.sites[i].p_W, rb.sites[i].p_W);
    EXPECT_EQ(ra.sites[i].members, rb.sites[i].members);
  }
}

TEST(SiteMap, MinMembersDropsSmallClusters) {
  SiteMapOptions o = SingleFrame();
  o.min_members = 3;
  SiteMap map(o);
  map.Insert({At(0, 0, 0), At(0.3, 0, 0), At(5, 5, 0)}, 0);
  EXPECT_TRUE(map.Cluster().sites.empty());
  map.Insert({At(0.6, 0, 0)}, 1);
  EXPECT_EQ(map.Cluster().sites.size(), 1u);
}

TEST(SiteMap, InvalidOptionsThrowNamingTheField) {
  SiteMapOptions o;
  o.cluster_dz = -0.01;
  try {
    SiteMap map(o);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cluster_dz"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace lander::perception
