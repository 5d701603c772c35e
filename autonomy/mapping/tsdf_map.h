#pragma once

// the operator's mesh (paper section III-C, Voxblox there): a truncated signed distance field
// at 0.1 m, integrated from depth and the estimated camera pose, meshed with marching cubes
// and coloured from the left image.
//
// implementation choice: open3d's ScalableTSDFVolume (libopen3d-dev 0.16, Debian 12), a
// voxel-hashed TSDF of 16^3-voxel blocks with projective integration, colour and marching
// cubes, rather than a hand-written one. measured before choosing (2026-12-13, this machine):
// - rendering: a binary with open3d and lander::render renders byte-identical frames (mujoco
//   via osmesa); open3d brings libGL/libGLX (glvnd) into the process but no libEGL, so
//   mujoco's gl loader still finds osmesa (DESIGN.md).
// - cost: 32 Debian packages (21 MB download, 97 MB installed) on top of the rest of
//   tools/setup.sh; +0.8 s to link a binary.
// - speed/memory: Mapping/TsdfIntegrate in lander_bench, 11-16 ms cpu per 640x480 frame on one
//   thread (a loaded machine); 48 bytes per voxel (its voxel keeps a double rgb), 200 kB per
//   block: the 12-frame survey test holds 705 blocks, 139 MB. a hand-written volume could
//   store a quarter of that; not needed at the survey sizes of the paper.
// what it lacks: a weight cap (the running average weighs every frame alike, which suits a
// static world), NaN depth (invalid pixels are passed to it as 0, which it skips), and a
// thread count of its own (see TsdfMapOptions::threads). the open3d types stay in tsdf_map.cc.

#include <Eigen/Geometry>
#include <cstddef>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <string>

#include "autonomy/mapping/triangle_mesh.h"
#include "autonomy/msgs/stereo_frame.h"

namespace lander::mapping {

struct TsdfMapOptions {
  double voxel_size = 0.1;    // m, voxel edge (paper: 0.1 m mesh)
  double truncation = 0.3;    // m, the signed distance is clipped to +-truncation around the
                              // surface; at least one voxel so marching cubes sees a crossing
  double min_range = 0.05;    // m, nearer depth is ignored (the stereo camera's d_min)
  double max_range = 20.0;    // m, farther depth is ignored (d_max: stereo depth error grows
                              // with the square of the range)
  int block_voxels = 16;      // voxels along a block's edge (the unit of allocation)
  int allocation_stride = 4;  // px, every n-th pixel in rows and columns decides which blocks
                              // are allocated; all pixels are integrated into them
  // openmp threads open3d may use per frame (0: all cores). 1 keeps the lockstep loop
  // single-threaded and parallel monte carlo runs from oversubscribing the cores: under load,
  // open3d's spinning openmp threads took 840 ms a frame instead of 40 ms
  int threads = 1;

  std::string Validate() const;
};

enum class TsdfStatus {
  kOk,
  kInvalidInput,  // wrong image type or size, bad intrinsics or a non-finite pose; nothing fused
};
const char* ToString(TsdfStatus status);

struct TsdfIntegrateResult {
  TsdfStatus status = TsdfStatus::kOk;
  std::string message;   // why, when not kOk
  int valid_pixels = 0;  // depth pixels inside [min_range, max_range] that were fused

  bool ok() const { return status == TsdfStatus::kOk; }
};

class TsdfMap {
 public:
  // throws std::invalid_argument naming the field of invalid options
  explicit TsdfMap(const TsdfMapOptions& options);
  ~TsdfMap();
  TsdfMap(const TsdfMap&) = delete;
  TsdfMap& operator=(const TsdfMap&) = delete;
  TsdfMap(TsdfMap&&) noexcept;
  TsdfMap& operator=(TsdfMap&&) noexcept;

  // fuses one frame: depth is planar depth along z_C (m, CV_32F, NaN invalid), left the image
  // it was measured in (CV_8UC3 bgr or CV_8UC1), both intrinsics.width x intrinsics.height;
  // T_W_C the pose of that camera (p_W = T_W_C * p_C)
  TsdfIntegrateResult Integrate(const cv::Mat& depth, const cv::Mat& left,
                                const msgs::CameraIntrinsics& intrinsics,
                                const Eigen::Isometry3d& T_W_C);

  // the zero crossing of the field by marching cubes, with interpolated voxel colours and
  // area-weighted vertex normals. same frames in the same order => the same mesh
  TriangleMesh ExtractMesh() const;

  int frames() const { return frames_; }
  std::size_t blocks() const;        // allocated blocks
  std::size_t memory_bytes() const;  // voxel storage of the allocated blocks
  const TsdfMapOptions& options() const { return options_; }

 private:
  struct Volume;  // the open3d volume
  TsdfMapOptions options_;
  std::unique_ptr<Volume> volume_;
  int frames_ = 0;
};

}  // namespace lander::mapping
