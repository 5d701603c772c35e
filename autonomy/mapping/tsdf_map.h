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
//
// bounded memory over a long survey (issue #17): open3d keeps every block it ever allocated,
// ~0.15 MB per m^2 of terrain seen (1.5 GB for 100 m x 100 m). so blocks farther than
// resident_radius from the camera are streamed to a temporary file and dropped (std::tmpfile():
// unnamed, gone with the map; in /tmp whatever TMPDIR says, so a tmpfs /tmp holds it in memory).
// before each frame the blocks open3d will touch are predicted the way its Integrate finds them
// and spilled ones read back, so a revisit fuses into the same voxels (no second surface). the
// extent is not capped: the operator gets the whole survey's mesh, extracted in tiles of blocks,
// each with copies of the neighbour faces marching cubes reads across its border, so no block is
// meshed twice and no crack opens between tiles. resident memory is then bounded by the disc
// around the camera; the file holds the rest (128 KiB a block: 32 bytes a voxel, the exact floats
// and doubles, so that a re-read block is bit for bit what was spilled and the mesh is the
// no-spill one).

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
  // m, blocks whose centre is farther than this from the camera (horizontally) are spilled to
  // the map's temporary file and read back when a frame touches them again. any value gives
  // the same mesh; the radius trades memory for re-reads. 30 m: the default camera (75 x 60
  // deg) looking down sees at most 19.3 m sideways at max_range (the footprint's half diagonal
  // at 20 m), and a block it touches has its centre within 1.6 m of a point it saw (half the
  // block's diagonal and the truncation): a survey never spills a block it is still seeing, with
  // ~9 m to spare (tilted any way, the camera sees up to 27.9 m sideways: still inside). resident
  // memory is then at most the disc's, ~0.15 MB per m^2 of flat terrain: ~420 MB at 30 m,
  // whatever the survey's size; less on a lawn mower, as a spilled block comes back only when a
  // frame touches it (Mapping/LongSurvey/Tsdf: 105 MB at most). infinity: never spill
  double resident_radius = 30.0;

  std::string Validate() const;
};

enum class TsdfStatus {
  kOk,
  kInvalidInput,  // wrong image type or size, bad intrinsics or a non-finite pose; nothing fused
  // the spill file could not be created, written or read (message: which block, the os error).
  // a failed read fuses nothing (fusing would start that block afresh: a second surface); a
  // failed write keeps the block in memory (the frame is fused, memory is no longer bounded)
  kSpillFailed,
};
const char* ToString(TsdfStatus status);

struct TsdfIntegrateResult {
  TsdfStatus status = TsdfStatus::kOk;
  std::string message;   // why, when not kOk
  int valid_pixels = 0;  // depth pixels inside [min_range, max_range] that were fused

  bool ok() const { return status == TsdfStatus::kOk; }
};

struct TsdfMeshStats {
  std::size_t peak_bytes = 0;  // voxel storage while meshing: the resident blocks and the tile's
  int tiles = 0;               // tiles meshed (0: nothing was spilled, one pass of open3d)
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
  // area-weighted vertex normals, over the whole survey: spilled blocks too. same frames in the
  // same order => the same mesh. with nothing spilled it is open3d's own extraction; else the
  // same triangles, vertices and colours in tile order, normals equal to rounding (their sums
  // run in another order; and where a voxel's tsdf is exactly 0 on a tile border, vertices of
  // distinct edges meeting there at one point are joined). throws std::runtime_error when the
  // spill file cannot be read (a mesh with holes would pass for the survey's). not concurrently
  // with Integrate or another ExtractMesh: they share the file
  TriangleMesh ExtractMesh(TsdfMeshStats* stats = nullptr) const;

  int frames() const { return frames_; }
  std::size_t blocks() const;          // resident (in memory) blocks
  std::size_t memory_bytes() const;    // voxel storage of the resident blocks
  std::size_t spilled_blocks() const;  // blocks in the spill file, not in memory
  const TsdfMapOptions& options() const { return options_; }

 private:
  struct Volume;  // the open3d volume
  TsdfMapOptions options_;
  std::unique_ptr<Volume> volume_;
  int frames_ = 0;
};

}  // namespace lander::mapping
