#include "render/stereo_rig.h"

#include <cmath>
#include <stdexcept>

#include "core/validation.h"
#include "render/depth_clip.h"
#include "sim/mujoco_model.h"
#include "sim/vehicle_mjcf.h"

namespace lander::render {
namespace {

const mjModel* CheckedModel(const mjModel* model, const sim::StereoCameraOptions& camera) {
  if (model == nullptr) throw std::invalid_argument("stereo rig: no model");
  ValidOrThrow(camera, "StereoCameraOptions");
  return model;
}

// pose of a site or camera in its parent body, from the model's pos and (w x y z) quat
Eigen::Isometry3d LocalPose(const mjtNum* pos, const mjtNum* quat) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]).normalized().matrix();
  T.translation() = Eigen::Vector3d(pos[0], pos[1], pos[2]);
  return T;
}

Eigen::Isometry3d SitePose(const mjModel* m, int site) {
  return LocalPose(m->site_pos + 3 * site, m->site_quat + 4 * site);
}

Eigen::Isometry3d CameraPose(const mjModel* m, int camera) {
  return LocalPose(m->cam_pos + 3 * camera, m->cam_quat + 4 * camera);
}

bool Near(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double tol) {
  return (a.linear() - b.linear()).cwiseAbs().maxCoeff() <= tol &&
         (a.translation() - b.translation()).norm() <= tol;
}

}  // namespace

std::string StereoRigOptions::Validate() const {
  if (!IsPositive(d_min)) return FieldError("d_min", d_min, "must be > 0");
  if (!std::isfinite(d_max) || d_max <= d_min) return FieldError("d_max", d_max, "must be > d_min");
  if (std::string e = noise.Validate(); !e.empty()) return "noise." + e;
  if (std::string e = matcher.Validate(); !e.empty()) return "matcher." + e;
  if (std::string e = render.Validate(); !e.empty()) return "render." + e;
  if (std::string e = image_noise.Validate(); !e.empty()) return "image_noise." + e;
  return "";
}

StereoRig::StereoRig(const mjModel* model, const sim::StereoCameraOptions& camera,
                     const StereoRigOptions& options, uint64_t seed)
    : options_(ValidOrThrow(options, "StereoRigOptions")),
      renderer_(CheckedModel(model, camera), camera.width, camera.height, options.render),
      left_camera_(renderer_.CameraId(sim::mjcf_names::kStereoLeft)),
      right_camera_(renderer_.CameraId(sim::mjcf_names::kStereoRight)),
      intrinsics_(msgs::CameraIntrinsics::FromFovy(camera.width, camera.height,
                                                   model->cam_fovy[left_camera_])),
      matcher_(options.matcher),
      noise_stream_(seed, "render.depth_noise"),
      image_noise_stream_(seed, "render.image_noise") {
  namespace n = sim::mjcf_names;
  const int body = sim::RequireId(model, mjOBJ_BODY, n::kVehicleBody);
  const int left_site = sim::RequireId(model, mjOBJ_SITE, n::kStereoLeft);
  const int right_site = sim::RequireId(model, mjOBJ_SITE, n::kStereoRight);
  for (int id : {left_site, right_site}) {
    if (model->site_bodyid[id] != body) {
      throw std::runtime_error("stereo rig: site '" +
                               std::string(mj_id2name(model, mjOBJ_SITE, id)) +
                               "' is not on the body '" + n::kVehicleBody + "'");
    }
  }
  for (int id : {left_camera_, right_camera_}) {
    if (model->cam_bodyid[id] != body) {
      throw std::runtime_error("stereo rig: camera '" +
                               std::string(mj_id2name(model, mjOBJ_CAMERA, id)) +
                               "' is not on the body '" + n::kVehicleBody + "'");
    }
  }
  if (model->cam_fovy[left_camera_] != model->cam_fovy[right_camera_]) {
    throw std::runtime_error("stereo rig: the two cameras have different fovy");
  }
  if (std::abs(model->cam_fovy[left_camera_] - camera.fovy_deg) > 1e-9) {
    throw std::runtime_error("stereo rig: model fovy differs from the camera options' fovy");
  }

  // a mujoco camera looks along its -z with +y up: the optical frame C turned 180 deg about x
  const Eigen::Isometry3d flip(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  constexpr double kTol = 1e-9;
  const Eigen::Isometry3d T_B_left = SitePose(model, left_site);
  const Eigen::Isometry3d T_B_right = SitePose(model, right_site);
  if (!Near(CameraPose(model, left_camera_), T_B_left * flip, kTol) ||
      !Near(CameraPose(model, right_camera_), T_B_right * flip, kTol)) {
    throw std::runtime_error("stereo rig: a camera does not sit at its site's optical frame");
  }
  // rectified: same orientation, the right optical centre at +baseline along x_C
  const Eigen::Vector3d p_C_right = T_B_left.inverse() * T_B_right.translation();
  if ((T_B_left.linear() - T_B_right.linear()).cwiseAbs().maxCoeff() > kTol ||
      std::abs(p_C_right.y()) > kTol || std::abs(p_C_right.z()) > kTol || p_C_right.x() <= 0.0) {
    throw std::runtime_error("stereo rig: the pair is not rectified along +x_C of the left camera");
  }
  baseline_ = p_C_right.x();
  if (std::abs(baseline_ - camera.baseline) > 1e-9) {
    throw std::runtime_error("stereo rig: model baseline differs from the camera options'");
  }
  T_B_C_ = T_B_left;
}

StereoRenderResult StereoRig::Render(mjData* data, double t) {
  StereoRenderResult out;
  msgs::StereoFrame& frame = out.frame;
  frame.t = t;
  frame.intrinsics = intrinsics_;
  frame.baseline = baseline_;
  frame.T_B_C = T_B_C_;

  const bool buffer_depth = options_.depth_mode != DepthMode::kStereo;
  out.status =
      renderer_.Render(data, left_camera_, &frame.left, buffer_depth ? &frame.depth : nullptr);
  if (!out.status.ok()) return out;
  if (options_.right_view || options_.depth_mode == DepthMode::kStereo) {
    out.status = renderer_.Render(data, right_camera_, &frame.right, nullptr);
    if (!out.status.ok()) return out;
  }
  // what the sensors make of the light: one exposure for the pair, then each view's own noise
  const double gain = ExposureGain(options_.image_noise, frame.left);
  AddImageNoise(options_.image_noise, gain, image_noise_stream_, &frame.left);
  AddImageNoise(options_.image_noise, gain, image_noise_stream_, &frame.right);

  switch (options_.depth_mode) {
    case DepthMode::kGroundTruth:
      ClipDepth(options_.d_min, options_.d_max, &frame.depth);
      break;
    case DepthMode::kGroundTruthNoise:
      AddAxialNoise(options_.noise, noise_stream_, &frame.depth);
      ClipDepth(options_.d_min, options_.d_max, &frame.depth);
      break;
    case DepthMode::kStereo:
      frame.depth = matcher_.Depth(frame.left, frame.right, intrinsics_.fx, baseline_,
                                   options_.d_min, options_.d_max);
      break;
  }
  return out;
}

}  // namespace lander::render
