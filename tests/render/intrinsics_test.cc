// mujoco's projection convention, proven on the rasterised edges of a box top: the intrinsics
// put every edge between the pixel centres the rasteriser covered and the ones it did not.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <vector>

#include "render/camera_renderer.h"
#include "render/stereo_rig.h"
#include "sim/vehicle_mjcf.h"
#include "tests/render/test_scene.h"

namespace lander::render {
namespace {

// a rasteriser snaps vertices to 1/256 px; the edges here are within 7 deg of the pixel axes,
// so an edge moves by well under this at the rows and columns it is tested on
constexpr double kEdgeTolerance = 0.02;  // px

Eigen::Vector2d Project(const msgs::CameraIntrinsics& k, const Eigen::Isometry3d& T_W_C,
                        const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p_C = T_W_C.inverse() * p_W;
  return {k.fx * p_C.x() / p_C.z() + k.cx, k.fy * p_C.y() / p_C.z() + k.cy};
}

// where the line through a and b crosses the row v (as a column) or the column u (as a row)
double ColumnAtRow(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double v) {
  return a.x() + (b.x() - a.x()) * (v - a.y()) / (b.y() - a.y());
}
double RowAtColumn(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double u) {
  return a.y() + (b.y() - a.y()) * (u - a.x()) / (b.x() - a.x());
}

// least-squares y = slope x + offset
struct Line {
  double slope = 0.0, offset = 0.0;
};
Line Fit(const std::vector<Eigen::Vector2d>& points) {
  Eigen::MatrixXd A(points.size(), 2);
  Eigen::VectorXd y(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    A(i, 0) = points[i].x();
    A(i, 1) = 1.0;
    y(i) = points[i].y();
  }
  const Eigen::Vector2d s = A.colPivHouseholderQr().solve(y);
  return {s(0), s(1)};
}

class Intrinsics : public ::testing::Test {
 protected:
  // a 2.4 m x 1.8 m box top at 1.5 m, turned 7 deg about z; the camera 5 m up, above the top,
  // sees all its edges against the ground and none of its sides
  void SetUp() override {
    const Eigen::Quaterniond q(Eigen::AngleAxisd(kYaw, Eigen::Vector3d::UnitZ()));
    std::ostringstream box;
    box.precision(17);
    box << "<geom type=\"plane\" size=\"0 0 1\"/>\n<geom type=\"box\" pos=\"" << kCentre.x() << ' '
        << kCentre.y() << " 0.75\" size=\"" << kHalf.x() << ' ' << kHalf.y() << " 0.75\" quat=\""
        << q.w() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z() << "\"/>";
    scene_ = MakeScene(Geoms(box.str()));
    scene_.PlaceLeftCamera(Eigen::Vector3d(0.6, -0.4, 5.0));
    CameraRenderer renderer(scene_.model.get(), scene_.camera.width, scene_.camera.height);
    const RenderResult r = renderer.Render(
        scene_.data.get(), renderer.CameraId(sim::mjcf_names::kStereoLeft), nullptr, &depth_);
    ASSERT_TRUE(r.ok()) << r.message;

    k_ = msgs::CameraIntrinsics::FromFovy(scene_.camera.width, scene_.camera.height,
                                          scene_.camera.fovy_deg);
    const Eigen::Isometry3d T_W_C = scene_.SiteInWorld(sim::mjcf_names::kStereoLeft);
    // box-frame corners (+x+y, -x+y, -x-y, +x-y): with the vehicle at yaw 0, x_C = -y_W and
    // y_C = -x_W, so they land top-left, bottom-left, bottom-right, top-right in the image
    const std::array<Eigen::Vector2d, 4> signs = {Eigen::Vector2d(1, 1), Eigen::Vector2d(-1, 1),
                                                  Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, -1)};
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector2d xy = kCentre + Eigen::Rotation2Dd(kYaw) * signs[i].cwiseProduct(kHalf);
      corner_W_[i] = Eigen::Vector3d(xy.x(), xy.y(), 1.5);
      corner_[i] = Project(k_, T_W_C, corner_W_[i]);
    }
  }

  bool OnTop(int row, int col) const { return depth_.at<float>(row, col) < 4.25f; }

  // first and last column of the top in a row; first and last row of the top in a column
  std::pair<int, int> Columns(int row) const {
    int first = -1, last = -1;
    for (int col = 0; col < depth_.cols; ++col) {
      if (!OnTop(row, col)) continue;
      if (first < 0) first = col;
      last = col;
    }
    return {first, last};
  }
  std::pair<int, int> Rows(int col) const {
    int first = -1, last = -1;
    for (int row = 0; row < depth_.rows; ++row) {
      if (!OnTop(row, col)) continue;
      if (first < 0) first = row;
      last = row;
    }
    return {first, last};
  }

  static constexpr double kYaw = 7.0 * M_PI / 180.0;
  const Eigen::Vector2d kCentre{0.4, -0.3};
  const Eigen::Vector2d kHalf{1.2, 0.9};
  TestScene scene_;
  cv::Mat depth_;
  msgs::CameraIntrinsics k_;
  std::array<Eigen::Vector3d, 4> corner_W_;
  std::array<Eigen::Vector2d, 4>
      corner_;  // projected: top-left, bottom-left, bottom-right, top-right
};

TEST_F(Intrinsics, FollowMujocosProjection) {
  EXPECT_DOUBLE_EQ(k_.fx, k_.fy);
  EXPECT_NEAR(k_.fy, 240.0 / std::tan(M_PI / 6.0), 1e-9);
  EXPECT_DOUBLE_EQ(k_.cx, 319.5);
  EXPECT_DOUBLE_EQ(k_.cy, 239.5);
}

TEST_F(Intrinsics, LeftAndRightEdgesFallBetweenCoveredAndUncoveredPixelCentres) {
  // rows crossed by the two near-vertical edges only, away from the corners
  const int first = static_cast<int>(std::ceil(std::max(corner_[0].y(), corner_[3].y()))) + 2;
  const int last = static_cast<int>(std::floor(std::min(corner_[1].y(), corner_[2].y()))) - 2;
  ASSERT_GT(last - first, 100);
  for (int row = first; row <= last; ++row) {
    const auto [c_first, c_last] = Columns(row);
    // a pixel is covered when its centre is inside: the edge lies in (c_first - 1, c_first]
    const double left = ColumnAtRow(corner_[0], corner_[1], row);
    const double right = ColumnAtRow(corner_[3], corner_[2], row);
    EXPECT_GE(left, c_first - 1 - kEdgeTolerance) << "row " << row;
    EXPECT_LE(left, c_first + kEdgeTolerance) << "row " << row;
    EXPECT_GE(right, c_last - kEdgeTolerance) << "row " << row;
    EXPECT_LE(right, c_last + 1 + kEdgeTolerance) << "row " << row;
  }
}

TEST_F(Intrinsics, TopAndBottomEdgesFallBetweenCoveredAndUncoveredPixelCentres) {
  const int first = static_cast<int>(std::ceil(std::max(corner_[0].x(), corner_[1].x()))) + 2;
  const int last = static_cast<int>(std::floor(std::min(corner_[3].x(), corner_[2].x()))) - 2;
  ASSERT_GT(last - first, 100);
  for (int col = first; col <= last; ++col) {
    const auto [r_first, r_last] = Rows(col);
    const double top = RowAtColumn(corner_[0], corner_[3], col);
    const double bottom = RowAtColumn(corner_[1], corner_[2], col);
    EXPECT_GE(top, r_first - 1 - kEdgeTolerance) << "column " << col;
    EXPECT_LE(top, r_first + kEdgeTolerance) << "column " << col;
    EXPECT_GE(bottom, r_last - kEdgeTolerance) << "column " << col;
    EXPECT_LE(bottom, r_last + 1 + kEdgeTolerance) << "column " << col;
  }
}

TEST_F(Intrinsics, KnownCornerReprojectsToItsPixel) {
  // the top-left corner measured as the crossing of the left and top edges, each edge fitted
  // through the mid-points between its last uncovered and first covered pixel centres
  std::vector<Eigen::Vector2d> left_edge, top_edge;  // (v, u) and (u, v)
  const int row_first = static_cast<int>(std::ceil(corner_[0].y())) + 2;
  const int row_last = static_cast<int>(std::floor(corner_[1].y())) - 2;
  for (int row = row_first; row <= row_last; ++row) {
    left_edge.emplace_back(row, Columns(row).first - 0.5);
  }
  const int col_first = static_cast<int>(std::ceil(corner_[0].x())) + 2;
  const int col_last = static_cast<int>(std::floor(corner_[3].x())) - 2;
  for (int col = col_first; col <= col_last; ++col) {
    top_edge.emplace_back(col, Rows(col).first - 0.5);
  }
  const Line left = Fit(left_edge);  // u = a v + b
  const Line top = Fit(top_edge);    // v = c u + d
  const double u = (left.slope * top.offset + left.offset) / (1.0 - left.slope * top.slope);
  const double v = top.slope * u + top.offset;
  EXPECT_NEAR(u, corner_[0].x(), 0.5);
  EXPECT_NEAR(v, corner_[0].y(), 0.5);
  // and the pixels just inside and just outside the projected corner are top and ground
  const int row = static_cast<int>(std::lround(corner_[0].y()));
  const int col = static_cast<int>(std::lround(corner_[0].x()));
  EXPECT_TRUE(OnTop(row + 2, col + 2));
  EXPECT_FALSE(OnTop(row - 2, col - 2));
}

}  // namespace
}  // namespace lander::render
