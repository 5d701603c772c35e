// the ground as one heightfield that collides and tiles of it that are drawn: the tiles together
// are the surface the grid describes, with no step, gap or bump at a seam, and the same surface
// as the field's; a body on a seam or rolling across one meets only the field.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "sim/mujoco_model.h"
#include "worlds/ground.h"
#include "worlds/height_map.h"
#include "worlds/materials.h"
#include "worlds/scene_mjcf.h"
#include "worlds/textures.h"
#include "worlds/world_document.h"

namespace lander::worlds {
namespace {

// a tilted plane with a ripple, so that every tile has its own lowest point and range: 40 m x
// 40 m at 0.25 m, in 8 m tiles centred on the origin, seams at x, y = +-4 m and +-12 m
constexpr double kSlopeX = 0.02, kSlopeY = 0.01;
double Plane(double x, double y) { return 0.5 + kSlopeX * x + kSlopeY * y; }

Ground SlopedGround(bool ripple) {
  const int n = 161;
  const double cell = 0.25, x0 = -20.0;
  std::vector<float> z(n * n);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const double x = x0 + c * cell, y = x0 + r * cell;
      z[r * n + c] = static_cast<float>(
          Plane(x, y) + (ripple ? 0.3 * std::sin(0.4 * x) * std::cos(0.3 * y) : 0.0));
    }
  }
  return Ground(std::move(z), n, n, x0, x0, cell);
}

Scene SceneOf(const Ground& ground) {
  Scene scene;
  AddStandardMaterials(scene, 0, 64, 4.0);
  ground.AddTo(scene, "ground", materials::kGround, true);
  return scene;
}

// the ground's geoms that touch body `body` now
std::set<int> GroundContacts(const mjModel* m, const mjData* d, int body) {
  std::set<int> geoms;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (m->geom_bodyid[c.geom1] == body) geoms.insert(c.geom2);
    if (m->geom_bodyid[c.geom2] == body) geoms.insert(c.geom1);
  }
  return geoms;
}

TEST(GroundTiles, TilesCoverTheGridOnceWithWholeTexturePeriodsBetweenTheirCentres) {
  const Ground ground = SlopedGround(true);
  const Scene scene = SceneOf(ground);
  ASSERT_EQ(scene.geoms.size(), 26u);  // the collision field and 5 x 5 tiles
  const Geom& field = scene.geoms[0];
  EXPECT_EQ(field.name, "ground");
  EXPECT_TRUE(field.collide);
  EXPECT_FALSE(field.visible);
  EXPECT_DOUBLE_EQ(scene.hfields[0].half_x, 20.0);
  EXPECT_DOUBLE_EQ(scene.hfields[0].half_y, 20.0);
  double area = 0;
  for (size_t i = 1; i < scene.geoms.size(); ++i) {
    EXPECT_FALSE(scene.geoms[i].collide) << scene.geoms[i].name;
    EXPECT_TRUE(scene.geoms[i].visible) << scene.geoms[i].name;
    const HfieldAsset& h = scene.hfields[i];
    area += 4 * h.half_x * h.half_y;
    // the inner tiles are 8 m (two 4 m texture periods) and centred a whole number of periods
    // from the origin: one seamless texture over them
    const Eigen::Vector3d& p = scene.geoms[i].pos;
    if (std::abs(p.x()) < 12 && std::abs(p.y()) < 12) {
      EXPECT_DOUBLE_EQ(h.half_x, 4.0);
      EXPECT_NEAR(std::remainder(p.x(), 4.0), 0.0, 1e-9) << scene.geoms[i].name;
      EXPECT_NEAR(std::remainder(p.y(), 4.0), 0.0, 1e-9) << scene.geoms[i].name;
    }
  }
  EXPECT_NEAR(area, 40.0 * 40.0, 1e-6);
  // a ground smaller than a tile stays one geom under its own name
  const Ground small(std::vector<float>(9, 0.0f), 3, 3, -1, -1, 1.0);
  const Scene one = SceneOf(small);
  ASSERT_EQ(one.geoms.size(), 1u);
  EXPECT_EQ(one.geoms[0].name, "ground");
  EXPECT_TRUE(one.geoms[0].collide);
  EXPECT_TRUE(one.geoms[0].visible);
}

TEST(GroundTiles, MujocosSurfaceIsTheGridsOnEitherSideOfEverySeam) {
  const Ground ground = SlopedGround(true);
  const Scene scene = SceneOf(ground);
  // the tiles' surface, made to collide alone so that the ray cast of the ground truth reads it
  Scene tiles = scene;
  tiles.geoms.erase(tiles.geoms.begin());
  for (Geom& g : tiles.geoms) g.collide = true;
  // a 5 cm map over a region with two seams through it (x = 4 and y = -4), its cell centres on
  // the seams and between them
  const MapFrame frame = FrameOver(
      Eigen::AlignedBox2d(Eigen::Vector2d(2.025, -6.025), Eigen::Vector2d(6.025, -1.975)), 0.05);
  for (const Scene* s : {&scene, static_cast<const Scene*>(&tiles)}) {
    const sim::WorldMjcf mjcf = ToWorldMjcf(*s);
    const sim::ModelPtr m = sim::LoadMjcf(WorldDocument(mjcf), mjcf.files, "tiles");
    const cv::Mat height = RayCastHeightMap(m.get(), frame);
    double worst = 0;
    for (int r = 0; r < frame.rows; ++r) {
      for (int c = 0; c < frame.cols; ++c) {
        const Eigen::Vector2d xy = frame.CellCentre(r, c);
        worst = std::max(worst, std::abs(height.at<float>(r, c) - ground.Height(xy.x(), xy.y())));
      }
    }
    // float samples normalised per field and per tile: micrometres
    EXPECT_LT(worst, 1e-5) << (s == &scene ? "the collision field" : "the drawn tiles");
  }
}

// a 0.4 m box dropped onto the corner where four tiles meet comes to rest as in a tile's middle:
// at the height and tilt of the plane, touching the collision field and no tile
TEST(GroundTiles, ABoxDroppedOnASeamRestsAsOnOneField) {
  const Ground ground = SlopedGround(false);
  sim::WorldMjcf mjcf = ToWorldMjcf(SceneOf(ground));
  mjcf.worldbody +=
      "\n    <body name=\"on_seam\" pos=\"4 4 1.2\"><freejoint/>"
      "<geom type=\"box\" size=\"0.2 0.2 0.2\" density=\"1000\" friction=\"1\"/></body>"
      "\n    <body name=\"in_tile\" pos=\"0 8 1.2\"><freejoint/>"
      "<geom type=\"box\" size=\"0.2 0.2 0.2\" density=\"1000\" friction=\"1\"/></body>";
  const sim::ModelPtr m = sim::LoadMjcf(WorldDocument(mjcf), mjcf.files, "box_on_seam");
  mjData* d = mj_makeData(m.get());
  for (int k = 0; k < 1500; ++k) mj_step(m.get(), d);  // 3 s
  const double lift = 0.2 * std::sqrt(1 + kSlopeX * kSlopeX + kSlopeY * kSlopeY);
  const double tilt = std::atan(std::hypot(kSlopeX, kSlopeY));
  double rest[2];
  int k = 0;
  for (const char* name : {"on_seam", "in_tile"}) {
    const int body = mj_name2id(m.get(), mjOBJ_BODY, name);
    const Eigen::Vector3d p(d->xpos + 3 * body);
    const Eigen::Vector3d z_W(d->xmat[9 * body + 2], d->xmat[9 * body + 5], d->xmat[9 * body + 8]);
    rest[k++] = p.z() - Plane(p.x(), p.y());
    EXPECT_NEAR(rest[k - 1], lift, 2e-3) << name;
    EXPECT_NEAR(std::acos(z_W.z()), tilt, 0.2 * M_PI / 180) << name;
    EXPECT_LT(Eigen::Vector3d(d->cvel + 6 * body + 3).norm(), 1e-3) << name;  // at rest
  }
  const int field = mj_name2id(m.get(), mjOBJ_GEOM, "ground");
  EXPECT_EQ(GroundContacts(m.get(), d, mj_name2id(m.get(), mjOBJ_BODY, "on_seam")),
            std::set<int>{field});
  EXPECT_NEAR(rest[0], rest[1], 2e-4);
  mj_deleteData(d);
}

// two balls rolled down the same diagonal of the plane, one across two seams (x = 4 at y = 5,
// then y = 4 at x = 3), the other as far inside one tile, 20 cells away: mujoco's sphere on a
// heightfield rocks a little at every cell edge, and the seams must add nothing to it
TEST(GroundTiles, ABallRollsAcrossSeamsAsWithinATile) {
  const Ground ground = SlopedGround(false);
  sim::WorldMjcf mjcf = ToWorldMjcf(SceneOf(ground));
  const double radius = 0.1;
  const Eigen::Vector2d starts[] = {{6.0, 7.0}, {1.0, 2.0}};
  for (int i = 0; i < 2; ++i) {
    mjcf.worldbody += "\n    <body name=\"ball" + std::to_string(i) + "\" pos=\"" +
                      std::to_string(starts[i].x()) + " " + std::to_string(starts[i].y()) + " " +
                      std::to_string(Plane(starts[i].x(), starts[i].y()) + radius + 0.005) +
                      "\"><freejoint/><geom type=\"sphere\" size=\"0.1\" density=\"1000\"/></body>";
  }
  const sim::ModelPtr m = sim::LoadMjcf(WorldDocument(mjcf), mjcf.files, "balls_over_seams");
  mjData* d = mj_makeData(m.get());
  for (int k = 0; k < 250; ++k) mj_step(m.get(), d);  // settle on the plane
  // rolling at 1.5 m/s along the diagonal, spin matched (free joints turn in the body frame,
  // still the world's after settling)
  const double v = -1.5 / std::sqrt(2.0);
  int body[2], dof[2];
  std::set<int> touched[2];
  for (int i = 0; i < 2; ++i) {
    body[i] = mj_name2id(m.get(), mjOBJ_BODY, ("ball" + std::to_string(i)).c_str());
    dof[i] = m->jnt_dofadr[m->body_jntadr[body[i]]];
    d->qvel[dof[i] + 0] = d->qvel[dof[i] + 1] = v;
    d->qvel[dof[i] + 3] = -v / radius, d->qvel[dof[i] + 4] = v / radius;
  }
  const Eigen::Vector3d n = Eigen::Vector3d(-kSlopeX, -kSlopeY, 1).normalized();
  double worst_up[2] = {0, 0}, worst_sink[2] = {0, 0};
  while (d->xpos[3 * body[0]] > 1.5 && d->time < 10.0) {
    mj_step(m.get(), d);
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector3d p(d->xpos + 3 * body[i]);
      worst_up[i] = std::max(worst_up[i], std::abs(n.dot(Eigen::Vector3d(d->qvel + dof[i]))));
      worst_sink[i] = std::max(
          worst_sink[i],
          std::abs(n.dot(p - Eigen::Vector3d(p.x(), p.y(), Plane(p.x(), p.y()))) - radius));
      for (int g : GroundContacts(m.get(), d, body[i])) touched[i].insert(g);
    }
  }
  EXPECT_LE(d->xpos[3 * body[0]], 1.5);  // over both seams
  const std::set<int> field{mj_name2id(m.get(), mjOBJ_GEOM, "ground")};
  EXPECT_EQ(touched[0], field);
  EXPECT_EQ(touched[1], field);
  // the same roll. a 1 mm step at a seam would kick the ball off the plane at about
  // 1.5 sqrt(2 0.001 / 0.1) = 0.2 m/s; the rocking at cell edges is 0.03 m/s. (how far the two
  // drift apart, 1 cm over the 4.5 m, is chaos amplifying the rounding of their heights: they
  // roll on one field)
  EXPECT_LT(worst_up[0], worst_up[1] + 0.005);     // m/s off the plane
  EXPECT_LT(worst_sink[0], worst_sink[1] + 1e-4);  // m into the plane
  mj_deleteData(d);
}

}  // namespace
}  // namespace lander::worlds
