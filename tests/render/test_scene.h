// the vehicle model in an analytic world, posed by hand: what the render tests look through.
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "sim/camera_options.h"
#include "sim/mujoco_model.h"
#include "sim/world_mjcf.h"

namespace lander::render {

struct TestScene {
  sim::StereoCameraOptions camera;
  sim::ModelPtr model;
  sim::DataPtr data;

  // puts the vehicle's body origin at p_W with attitude q_W_B, at rest, and recomputes the
  // kinematics the renderer reads
  void PlaceBody(const Eigen::Vector3d& p_W,
                 const Eigen::Quaterniond& q_W_B = Eigen::Quaterniond::Identity());
  // places a level vehicle so that the left camera's optical centre is at p_W
  void PlaceLeftCamera(const Eigen::Vector3d& p_W, double yaw = 0.0);

  // pose of a site (the optical frame C of the camera of that name) in W, from the kinematics
  Eigen::Isometry3d SiteInWorld(const char* name) const;
};

// the vehicle (default options) in `world`, with the given camera
TestScene MakeScene(const sim::WorldMjcf& world, const sim::StereoCameraOptions& camera = {});

// `worldbody` fragments spliced into a world with a light, and no ground
sim::WorldMjcf Geoms(const std::string& worldbody, const std::string& assets = "");

}  // namespace lander::render
