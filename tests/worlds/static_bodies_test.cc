// the static geoms grouped into bodies for mujoco's collision pass: no two static bodies that the
// broadphase could pair go unexcluded, and what a moving body is tested against each step does
// not grow with the world.
#include "worlds/static_bodies.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <memory>
#include <random>
#include <set>

#include "sim/mujoco_model.h"
#include "worlds/generator.h"
#include "worlds/world_document.h"

namespace lander::worlds {
namespace {

using DataPtr = std::unique_ptr<mjData, void (*)(mjData*)>;

sim::ModelPtr Compile(const sim::WorldMjcf& world) {
  return sim::LoadMjcf(WorldDocument(world), world.files, "static_bodies_test");
}

sim::WorldMjcf World(double side, const std::string& extra_body = "") {
  WorldSpec spec = Preset("collapsed_block");
  spec.size_x = spec.size_y = side;
  spec.ground_cell = 0.25;
  sim::WorldMjcf world = Generate(spec).mjcf;
  world.worldbody += extra_body;
  return world;
}

// the broadphase's box of a body along the axes of frame (rows), as mujoco 2.2.2 makes it
Eigen::Matrix<double, 3, 2> BodyBox(const mjModel* m, const mjData* d, int body,
                                    const Eigen::Matrix3d& frame) {
  Eigen::Matrix<double, 3, 2> box;
  box.col(0).setConstant(1e300);
  box.col(1).setConstant(-1e300);
  for (int g = m->body_geomadr[body]; g < m->body_geomadr[body] + m->body_geomnum[body]; ++g) {
    const Eigen::Vector3d along = frame * Eigen::Vector3d(d->geom_xpos + 3 * g);
    const double r = m->geom_rbound[g] + m->geom_margin[g];
    box.col(0) = box.col(0).cwiseMin(along.array().matrix() - Eigen::Vector3d::Constant(r));
    box.col(1) = box.col(1).cwiseMax(along + Eigen::Vector3d::Constant(r));
  }
  return box;
}

TEST(StaticBodies, EveryPairOfStaticBodiesTheBroadphaseCouldMeetIsExcluded) {
  const sim::ModelPtr m = Compile(World(60.0));
  DataPtr d(mj_makeData(m.get()), mj_deleteData);
  mj_kinematics(m.get(), d.get());
  std::set<int> excluded(m->exclude_signature, m->exclude_signature + m->nexclude);
  auto signature = [](int a, int b) { return ((a + 1) << 16) + b + 1; };

  // the world body holds only the ground's collision field; every other geom is in a static body
  for (int g = m->body_geomadr[0]; g < m->body_geomadr[0] + m->body_geomnum[0]; ++g) {
    EXPECT_EQ(m->geom_type[g], mjGEOM_HFIELD);
  }
  // the static bodies the broadphase boxes: those with a geom that collides
  std::vector<int> statics;
  for (int b = 1; b < m->nbody; ++b) {
    ASSERT_EQ(m->body_weldid[b], 0);
    EXPECT_EQ(excluded.count(signature(0, b)), 1u) << mj_id2name(m.get(), mjOBJ_BODY, b);
    for (int g = m->body_geomadr[b]; g < m->body_geomadr[b] + m->body_geomnum[b]; ++g) {
      if (m->geom_contype[g] || m->geom_conaffinity[g]) {
        statics.push_back(b);
        break;
      }
    }
  }
  ASSERT_GT(statics.size(), 10u);

  // the broadphase boxes bodies in the principal axes of the moving geoms, any frame: the world
  // frame and random ones
  std::mt19937 rng(5);
  std::normal_distribution<double> n;
  std::vector<Eigen::Matrix3d> frames{Eigen::Matrix3d::Identity()};
  for (int k = 0; k < 20; ++k) {
    frames.push_back(Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().matrix());
  }
  int overlapping = 0;
  for (const Eigen::Matrix3d& frame : frames) {
    std::vector<Eigen::Matrix<double, 3, 2>> boxes;
    for (int b : statics) boxes.push_back(BodyBox(m.get(), d.get(), b, frame));
    for (size_t i = 0; i < statics.size(); ++i) {
      for (size_t j = i + 1; j < statics.size(); ++j) {
        const bool overlap = (boxes[i].col(0).array() <= boxes[j].col(1).array()).all() &&
                             (boxes[j].col(0).array() <= boxes[i].col(1).array()).all();
        if (!overlap) continue;
        ++overlapping;
        EXPECT_EQ(excluded.count(signature(statics[i], statics[j])), 1u)
            << mj_id2name(m.get(), mjOBJ_BODY, statics[i]) << " and "
            << mj_id2name(m.get(), mjOBJ_BODY, statics[j]);
      }
    }
  }
  EXPECT_GT(overlapping, 0);  // the check met some
}

// geom pairs mujoco considers in one collision pass: its contact filter callback sees each
int pairs_considered = 0;
int CountPair(const mjModel*, mjData*, int, int) {
  ++pairs_considered;
  return 1;  // and discards it: only the count matters here
}

int PairsConsidered(const mjModel* m, mjData* d) {
  pairs_considered = 0;
  mjcb_contactfilter = CountPair;
  mj_collision(m, d);
  mjcb_contactfilter = nullptr;
  return pairs_considered;
}

// a 0.2 m ball over the launch pad of a 30 m and of a 120 m world (16 times the static geoms).
// mujoco 2.2.2 tested it against every geom of the world body. now, 40 m up, out of reach of every
// static body's box, it is tested against the ground's field alone, whatever the world's size;
// 3 m up, against the field and the geoms of the static bodies whose boxes overlap its own
TEST(StaticBodies, WhatAMovingBodyIsTestedAgainstDoesNotGrowWithTheWorld) {
  const double sides[2] = {30.0, 120.0};
  int statics[2];
  for (int k = 0; k < 2; ++k) {
    for (const double height : {40.0, 3.0}) {
      const sim::ModelPtr m = Compile(
          World(sides[k], "\n    <body name=\"ball\" pos=\"0 0 " + std::to_string(height) +
                              "\"><freejoint/><geom type=\"sphere\" size=\"0.2\"/></body>"));
      DataPtr d(mj_makeData(m.get()), mj_deleteData);
      mj_kinematics(m.get(), d.get());
      statics[k] = m->ngeom - 1;
      const int considered = PairsConsidered(m.get(), d.get());
      if (height > 10.0) {
        EXPECT_EQ(considered, 1) << sides[k] << " m world";
      } else {
        EXPECT_LT(considered, statics[k] / 4) << sides[k] << " m world";
      }
    }
  }
  EXPECT_GT(statics[1], 10 * statics[0]);
}

}  // namespace
}  // namespace lander::worlds
