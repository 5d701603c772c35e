#include "autonomy/mapping/tsdf_map.h"

#include <omp.h>
#include <open3d/camera/PinholeCameraIntrinsic.h>
#include <open3d/geometry/Image.h>
#include <open3d/geometry/RGBDImage.h>
#include <open3d/geometry/TriangleMesh.h>
#include <open3d/pipelines/integration/ScalableTSDFVolume.h>
#include <open3d/pipelines/integration/UniformTSDFVolume.h>

#include <cmath>
#include <cstdlib>
#include <mutex>
#include <stdexcept>

#include "core/validation.h"

namespace lander::mapping {

namespace integration = open3d::pipelines::integration;

std::string TsdfMapOptions::Validate() const {
  if (!IsPositive(voxel_size)) return FieldError("voxel_size", voxel_size, "must be > 0");
  if (!(std::isfinite(truncation) && truncation >= voxel_size)) {
    return FieldError("truncation", truncation, "must be >= voxel_size");
  }
  if (!IsPositive(min_range)) return FieldError("min_range", min_range, "must be > 0");
  if (!(std::isfinite(max_range) && max_range > min_range)) {
    return FieldError("max_range", max_range, "must be > min_range");
  }
  if (block_voxels < 2) return FieldError("block_voxels", block_voxels, "must be >= 2");
  if (allocation_stride < 1) {
    return FieldError("allocation_stride", allocation_stride, "must be >= 1");
  }
  if (threads < 0) return FieldError("threads", threads, "must be >= 0 (0: all cores)");
  return "";
}

struct TsdfMap::Volume {
  explicit Volume(const TsdfMapOptions& o)
      : tsdf(o.voxel_size, o.truncation, integration::TSDFVolumeColorType::RGB8, o.block_voxels,
             o.allocation_stride) {}
  integration::ScalableTSDFVolume tsdf;
};

TsdfMap::TsdfMap(const TsdfMapOptions& options) : options_(options) {
  ValidOrThrow(options, "TsdfMapOptions");
  volume_ = std::make_unique<Volume>(options);
}

TsdfMap::~TsdfMap() = default;
TsdfMap::TsdfMap(TsdfMap&&) noexcept = default;
TsdfMap& TsdfMap::operator=(TsdfMap&&) noexcept = default;

namespace {

// runs open3d with `threads` openmp threads on this thread, then restores the caller's setting.
// open3d 0.16 sizes its parallel loops by the physical core count unless OMP_NUM_THREADS is
// set, and only then by omp_get_max_threads() (utility::EstimateMaxThreads), so the variable is
// set once (to the first limit asked for, unless the user set it) before any open3d call
class ThreadLimit {
 public:
  explicit ThreadLimit(int threads) : previous_(omp_get_max_threads()) {
    if (threads <= 0) return;
    static std::once_flag once;
    std::call_once(once, [threads] {
      setenv("OMP_NUM_THREADS", std::to_string(threads).c_str(), /*overwrite=*/0);
    });
    omp_set_num_threads(threads);
  }
  ~ThreadLimit() { omp_set_num_threads(previous_); }
  ThreadLimit(const ThreadLimit&) = delete;
  ThreadLimit& operator=(const ThreadLimit&) = delete;

 private:
  int previous_;
};

std::string CheckInput(const cv::Mat& depth, const cv::Mat& left, const msgs::CameraIntrinsics& K,
                       const Eigen::Isometry3d& T_W_C) {
  if (!(K.width > 0 && K.height > 0 && IsPositive(K.fx) && IsPositive(K.fy) &&
        std::isfinite(K.cx) && std::isfinite(K.cy))) {
    return "intrinsics: need width, height, fx, fy > 0 and a finite principal point";
  }
  if (depth.type() != CV_32F || depth.cols != K.width || depth.rows != K.height) {
    return "depth: need CV_32F of the intrinsics' size " + std::to_string(K.width) + "x" +
           std::to_string(K.height);
  }
  if ((left.type() != CV_8UC3 && left.type() != CV_8UC1) || left.size() != depth.size()) {
    return "left: need CV_8UC3 (bgr) or CV_8UC1 of the depth image's size";
  }
  if (!T_W_C.matrix().allFinite()) return "T_W_C: not finite";
  return "";
}

}  // namespace

const char* ToString(TsdfStatus status) {
  switch (status) {
    case TsdfStatus::kOk:
      return "ok";
    case TsdfStatus::kInvalidInput:
      return "invalid input";
  }
  return "unknown";
}

TsdfIntegrateResult TsdfMap::Integrate(const cv::Mat& depth, const cv::Mat& left,
                                       const msgs::CameraIntrinsics& K,
                                       const Eigen::Isometry3d& T_W_C) {
  TsdfIntegrateResult result;
  if (std::string error = CheckInput(depth, left, K, T_W_C); !error.empty()) {
    result.status = TsdfStatus::kInvalidInput;
    result.message = error;
    return result;
  }
  // open3d wants an rgb image and float depth in metres with 0 where invalid
  open3d::geometry::RGBDImage rgbd;
  rgbd.color_.Prepare(K.width, K.height, 3, 1);
  rgbd.depth_.Prepare(K.width, K.height, 1, 4);
  const bool grey = left.type() == CV_8UC1;
  for (int v = 0; v < K.height; ++v) {
    const float* d = depth.ptr<float>(v);
    const uint8_t* c = left.ptr<uint8_t>(v);
    float* out_d = rgbd.depth_.PointerAt<float>(0, v);
    uint8_t* out_c = rgbd.color_.PointerAt<uint8_t>(0, v, 0);
    for (int u = 0; u < K.width; ++u) {
      const bool valid =
          std::isfinite(d[u]) && d[u] >= options_.min_range && d[u] <= options_.max_range;
      out_d[u] = valid ? d[u] : 0.0f;
      result.valid_pixels += valid;
      for (int k = 0; k < 3; ++k) out_c[3 * u + k] = grey ? c[u] : c[3 * u + 2 - k];
    }
  }
  const open3d::camera::PinholeCameraIntrinsic intrinsic(K.width, K.height, K.fx, K.fy, K.cx, K.cy);
  // open3d's extrinsic maps world points into the camera: T_C_W
  const ThreadLimit limit(options_.threads);
  volume_->tsdf.Integrate(rgbd, intrinsic, T_W_C.inverse().matrix());
  ++frames_;
  return result;
}

TriangleMesh TsdfMap::ExtractMesh() const {
  const ThreadLimit limit(options_.threads);
  std::shared_ptr<open3d::geometry::TriangleMesh> o3d = volume_->tsdf.ExtractTriangleMesh();
  o3d->ComputeVertexNormals();
  TriangleMesh mesh;
  mesh.vertices_W = o3d->vertices_;
  mesh.normals_W = o3d->vertex_normals_;
  mesh.colours.reserve(o3d->vertex_colors_.size());
  for (const Eigen::Vector3d& c : o3d->vertex_colors_) mesh.colours.push_back(c.cast<float>());
  mesh.triangles = o3d->triangles_;
  return mesh;
}

std::size_t TsdfMap::blocks() const { return volume_->tsdf.volume_units_.size(); }

std::size_t TsdfMap::memory_bytes() const {
  const std::size_t n = options_.block_voxels;
  return blocks() * n * n * n * sizeof(open3d::geometry::TSDFVoxel);
}

}  // namespace lander::mapping
