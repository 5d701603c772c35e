// ground-truth height and safety maps against analytic surfaces and built layouts.
#include "worlds/ground_truth.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "worlds/generator.h"
#include "worlds/ground.h"
#include "worlds/ground_truth_io.h"
#include "worlds/layout.h"
#include "worlds/materials.h"
#include "worlds/scene_mjcf.h"
#include "worlds/textures.h"

namespace lander::worlds {
namespace {

constexpr double kDeg = M_PI / 180.0;

// a height map of z = f(x, y) over a square of the given side
template <typename F>
GroundTruth Analytic(double side, F f) {
  const MapFrame frame = [&] {
    MapFrame m;
    m.cell = 0.05;
    m.rows = m.cols = static_cast<int>(side / m.cell);
    m.x_min = -0.5 * side;
    m.y_max = 0.5 * side;
    return m;
  }();
  cv::Mat z(frame.rows, frame.cols, CV_32F);
  for (int r = 0; r < frame.rows; ++r) {
    for (int c = 0; c < frame.cols; ++c) {
      const Eigen::Vector2d p = frame.CellCentre(r, c);
      z.at<float>(r, c) = static_cast<float>(f(p.x(), p.y()));
    }
  }
  return GroundTruth::FromHeightMap(z, frame, GroundTruthOptions{});
}

TEST(SafetyMap, PlaneOfKnownSlope) {
  // slope along a diagonal direction, so both plane coefficients matter
  for (double deg : {0.0, 8.0, 14.5, 15.5, 30.0}) {
    const double g = std::tan(deg * kDeg);
    const GroundTruth gt =
        Analytic(6.0, [&](double x, double y) { return 2.0 + g * (0.6 * x + 0.8 * y); });
    EXPECT_NEAR(gt.SlopeAt(0.3, -0.2), deg, 1e-3) << deg;
    EXPECT_LT(gt.RoughnessAt(0.3, -0.2), 1e-4) << deg;
    EXPECT_EQ(gt.SafeAt(0.3, -0.2), deg <= 15.0) << deg;
  }
}

TEST(SafetyMap, RoughnessAndProtrusionThresholds) {
  // a flat surface with one narrow spike of height h at the origin
  for (double h : {0.04, 0.07}) {
    const GroundTruth gt =
        Analytic(6.0, [&](double x, double y) { return std::hypot(x, y) < 0.04 ? h : 0.0; });
    // beside the spike, inside the footprint: unsafe only for the taller spike
    EXPECT_EQ(gt.SafeAt(0.3, 0.0), h <= 0.05) << h;
    // well away from it: safe
    EXPECT_TRUE(gt.SafeAt(1.5, 1.5)) << h;
    EXPECT_NEAR(gt.safety().protrusion.at<float>(gt.frame().rows / 2, gt.frame().cols / 2), h,
                0.01);
  }
  // near the map's edge the footprint leaves the surface: unsafe, no slope
  const GroundTruth flat = Analytic(6.0, [](double, double) { return 0.0; });
  EXPECT_FALSE(flat.SafeAt(2.9, 0.0));
  EXPECT_TRUE(std::isnan(flat.SlopeAt(2.9, 0.0)));
  EXPECT_TRUE(std::isnan(flat.HeightAt(10.0, 0.0)));
}

// a scene of flat ground with the given solids dropped onto it, compiled and ray-cast
GroundTruth Built(const std::vector<std::vector<Solid>>& groups,
                  std::vector<std::vector<Solid>>* placed = nullptr) {
  Scene scene;
  AddStandardMaterials(scene, 0, 64, 4.0);
  const Ground ground(std::vector<float>(21 * 21, 0.0f), 21, 21, -10, -10, 1.0);
  ground.AddTo(scene, "ground", materials::kGround, true);
  Layout layout(scene, ground, -10, 10, -10, 10);
  for (std::vector<Solid> g : groups) {
    layout.Drop(g);
    if (placed) placed->push_back(g);
  }
  const sim::WorldMjcf world = ToWorldMjcf(scene);
  return GroundTruth::FromWorld(world,
                                Eigen::AlignedBox2d(Eigen::Vector2d(-8, -8), Eigen::Vector2d(8, 8)),
                                GroundTruthOptions{});
}

Solid Slab(double tilt_deg, double side, const Eigen::Vector2d& xy) {
  return BoxSolid("slab", Eigen::Vector3d(xy.x(), xy.y(), 5.0),
                  Eigen::Quaterniond(Eigen::AngleAxisd(tilt_deg * kDeg, Eigen::Vector3d::UnitX())),
                  Eigen::Vector3d(0.5 * side, 0.5 * side, 0.1), materials::kSlab);
}

TEST(SafetyMap, ThreeMetreSlabTiltedTenDegreesIsSafeAndTwentyFiveIsNot) {
  for (double tilt : {10.0, 25.0}) {
    std::vector<std::vector<Solid>> placed;
    const GroundTruth gt = Built({{Slab(tilt, 3.0, {1.0, -2.0})}}, &placed);
    const Solid& slab = placed[0][0];
    // the slab's top surface through its centre: the height map reads it
    const Eigen::Vector3d top = slab.geom.pos + slab.geom.quat * Eigen::Vector3d(0, 0, 0.1);
    EXPECT_NEAR(gt.HeightAt(top.x(), top.y()), top.z(), 0.01) << tilt;
    EXPECT_NEAR(gt.SlopeAt(top.x(), top.y()), tilt, 0.1) << tilt;
    EXPECT_EQ(gt.SafeAt(top.x(), top.y()), tilt < 15.0) << tilt;
    // the flat ground far from the slab is safe, the slab's edge is not
    EXPECT_TRUE(gt.SafeAt(-5, 5));
    EXPECT_FALSE(gt.SafeAt(1.0 + 1.5, -2.0));
  }
}

TEST(SafetyMap, SmallBoxOnFlatSlabMakesTheCellsAroundItUnsafe) {
  std::vector<std::vector<Solid>> placed;
  const Eigen::Quaterniond I = Eigen::Quaterniond::Identity();
  const GroundTruth gt = Built({{Slab(0.0, 5.0, {0, 0})},
                                {BoxSolid("box", Eigen::Vector3d(0.5, 0.5, 5), I,
                                          Eigen::Vector3d::Constant(0.15), materials::kRubble)}},
                               &placed);
  const double slab_top = placed[0][0].geom.pos.z() + 0.1;
  EXPECT_NEAR(placed[1][0].geom.pos.z(), slab_top + 0.15, 1e-9);  // the box sits on the slab
  EXPECT_NEAR(gt.HeightAt(0.5, 0.5), slab_top + 0.3, 1e-4);
  EXPECT_NEAR(gt.HeightAt(-1.0, -1.0), slab_top, 1e-4);
  const double reach = gt.options().safety.footprint_radius + 0.15;  // footprint meets the box
  for (double angle = 0; angle < 2 * M_PI; angle += M_PI / 8) {
    const Eigen::Vector2d dir(std::cos(angle), std::sin(angle));
    const Eigen::Vector2d near = Eigen::Vector2d(0.5, 0.5) + (reach - 0.1) * dir;
    EXPECT_FALSE(gt.SafeAt(near.x(), near.y())) << angle;
  }
  // clear of the box and of the slab's edges: safe
  EXPECT_TRUE(gt.SafeAt(-1.2, -1.2));
  EXPECT_TRUE(gt.SafeAt(0.5 - (reach + 0.25 + 0.15), 0.5 - 0.0 - 1.4));
}

TEST(GroundTruth, SavesFloatTiffJsonAndPngs) {
  WorldSpec spec = Preset("flat_control");
  spec.size_x = spec.size_y = 12;
  spec.car_count = spec.tree_count = 1;
  const World world = Generate(spec);
  const auto dir = std::filesystem::temp_directory_path() / "lander_worlds_gt_io";
  std::filesystem::remove_all(dir);
  const GroundTruth gt = WriteWorldDirectory(world, GroundTruthOptions{}, dir);
  for (const char* f : {"world.xml", "gt_height.tiff", "gt_height.json", "gt_safety.png",
                        "preview.png", "gt_slope.tiff"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  }
  const cv::Mat height = cv::imread((dir / "gt_height.tiff").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(height.type(), CV_32F);
  EXPECT_EQ(height.rows, gt.frame().rows);
  EXPECT_EQ(cv::norm(height, gt.height(), cv::NORM_INF), 0.0);
  std::ifstream in(dir / "gt_height.json");
  const nlohmann::json meta = nlohmann::json::parse(in);
  EXPECT_DOUBLE_EQ(meta["cell_size"].get<double>(), 0.05);
  EXPECT_DOUBLE_EQ(meta["origin"]["x"].get<double>(), -6.0);
  EXPECT_DOUBLE_EQ(meta["origin"]["y"].get<double>(), 6.0);
  // the launch pad is flat at z = 0 and safe
  EXPECT_NEAR(gt.HeightAt(0.1, -0.2), 0.0, 1e-5);
  EXPECT_TRUE(gt.SafeAt(0.1, -0.2));
  const cv::Mat safety = cv::imread((dir / "gt_safety.png").string(), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(safety.type(), CV_8U);
  EXPECT_GT(gt.SafeFraction(), 0.3);
}

}  // namespace
}  // namespace lander::worlds
