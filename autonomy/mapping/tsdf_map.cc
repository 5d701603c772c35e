#include "autonomy/mapping/tsdf_map.h"

#include <omp.h>
#include <open3d/camera/PinholeCameraIntrinsic.h>
#include <open3d/geometry/Image.h>
#include <open3d/geometry/PointCloud.h>
#include <open3d/geometry/RGBDImage.h>
#include <open3d/geometry/TriangleMesh.h>
#include <open3d/pipelines/integration/ScalableTSDFVolume.h>
#include <open3d/pipelines/integration/UniformTSDFVolume.h>
#include <open3d/utility/Helper.h>
#include <sys/types.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "core/validation.h"

namespace lander::mapping {

namespace geometry = open3d::geometry;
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
  if (!(resident_radius > 0.0)) {
    return FieldError("resident_radius", resident_radius, "must be > 0 m (infinity: never spill)");
  }
  return "";
}

namespace {

using Index = Eigen::Vector3i;  // a block's, as open3d keys volume_units_
using IndexSet = std::unordered_set<Index, open3d::utility::hash_eigen<Index>>;

bool Before(const Index& a, const Index& b) {
  return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
}

int FloorDiv(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

// a voxel in the spill file: its exact fields, so that a block read back is the one spilled
struct SpilledVoxel {
  float tsdf;
  float weight;
  double rgb[3];
};
static_assert(sizeof(SpilledVoxel) == 32);

// tiles of kTile x kTile block columns (12.8 m at 0.1 m voxels) are meshed one at a time: small
// beside the resident disc, large enough that the border faces copied for each stay few
constexpr int kTile = 8;

// the blocks open3d's ScalableTSDFVolume::Integrate (0.16) opens for a frame: it back-projects
// every stride-th depth pixel with its own CreateFromDepthImage (scale and cut-off as it passes
// them) and opens, per axis, each block within the truncation of a point. the same calls and the
// same rounding give the same blocks
IndexSet TouchedBlocks(const integration::ScalableTSDFVolume& v, const geometry::Image& depth,
                       const open3d::camera::PinholeCameraIntrinsic& intrinsic,
                       const Eigen::Matrix4d& extrinsic) {
  const auto cloud = geometry::PointCloud::CreateFromDepthImage(depth, intrinsic, extrinsic, 1000.0,
                                                                1000.0, v.depth_sampling_stride_);
  const Eigen::Vector3d trunc = Eigen::Vector3d::Constant(v.sdf_trunc_);
  const auto locate = [&](const Eigen::Vector3d& p) {
    return Index(static_cast<int>(std::floor(p(0) / v.volume_unit_length_)),
                 static_cast<int>(std::floor(p(1) / v.volume_unit_length_)),
                 static_cast<int>(std::floor(p(2) / v.volume_unit_length_)));
  };
  IndexSet touched;
  Index last_lo = Index::Constant(INT_MAX), last_hi = last_lo;
  for (const Eigen::Vector3d& p : cloud->points_) {
    const Index lo = locate(p - trunc), hi = locate(p + trunc);
    if (lo == last_lo && hi == last_hi) continue;  // neighbouring pixels open the same blocks
    last_lo = lo;
    last_hi = hi;
    for (int x = lo(0); x <= hi(0); ++x) {
      for (int y = lo(1); y <= hi(1); ++y) {
        for (int z = lo(2); z <= hi(2); ++z) touched.insert(Index(x, y, z));
      }
    }
  }
  return touched;
}

std::string SpillError(const char* what, const Index& i, int error) {
  return std::string("tsdf spill file: cannot ") + what + " block (" + std::to_string(i(0)) + ", " +
         std::to_string(i(1)) + ", " + std::to_string(i(2)) +
         "): " + (error != 0 ? std::strerror(error) : "short read or write");
}

// the vertices of the tiles meshed so far that lie on a tile border, by exact position. open3d
// computes an edge's vertex from the edge's two voxels alone, so the tiles on either side of it
// compute the same bits; the later one reuses the earlier one's vertex
struct Border {
  struct Vertex {
    int index;
    int tile;
  };
  std::unordered_map<Eigen::Vector3d, Vertex, open3d::utility::hash_eigen<Eigen::Vector3d>> at;
};

// appends a tile's mesh to out, joining the vertices it shares with earlier tiles. lo/hi: the
// tile's border planes (voxel indices) in x and y
void Stitch(const geometry::TriangleMesh& tile_mesh, int tile, const Eigen::Vector2i& lo,
            const Eigen::Vector2i& hi, double voxel, Border& border, geometry::TriangleMesh& out) {
  // where open3d puts a vertex on the plane of voxel index i; a loose test, exact keys decide
  const auto on = [voxel](double c, int i) {
    return std::abs(c - (voxel * 0.5 + voxel * i)) < 1e-3 * voxel;
  };
  std::vector<int> to_out(tile_mesh.vertices_.size());
  for (std::size_t v = 0; v < tile_mesh.vertices_.size(); ++v) {
    const Eigen::Vector3d& p = tile_mesh.vertices_[v];
    const int next = static_cast<int>(out.vertices_.size());
    if (on(p.x(), lo(0)) || on(p.x(), hi(0)) || on(p.y(), lo(1)) || on(p.y(), hi(1))) {
      const auto [it, inserted] = border.at.try_emplace(p, Border::Vertex{next, tile});
      // the same tile's vertices stay apart, as open3d left them (distinct edges can meet at a
      // voxel whose tsdf is exactly 0)
      if (!inserted && it->second.tile != tile) {
        to_out[v] = it->second.index;
        continue;
      }
    }
    to_out[v] = next;
    out.vertices_.push_back(p);
    out.vertex_colors_.push_back(tile_mesh.vertex_colors_[v]);
  }
  for (const Eigen::Vector3i& t : tile_mesh.triangles_) {
    out.triangles_.emplace_back(to_out[t(0)], to_out[t(1)], to_out[t(2)]);
  }
}

}  // namespace

struct TsdfMap::Volume {
  explicit Volume(const TsdfMapOptions& o)
      : tsdf(o.voxel_size, o.truncation, integration::TSDFVolumeColorType::RGB8, o.block_voxels,
             o.allocation_stride) {}
  ~Volume() {
    if (file != nullptr) std::fclose(file);
  }
  Volume(const Volume&) = delete;
  Volume& operator=(const Volume&) = delete;

  std::size_t BlockVoxels() const {
    const std::size_t n = tsdf.volume_unit_resolution_;
    return n * n * n;
  }
  std::size_t BlockBytes() const { return BlockVoxels() * sizeof(geometry::TSDFVoxel); }
  bool Exists(const Index& i) const {
    return tsdf.volume_units_.count(i) != 0 || spilled.count(i) != 0;
  }

  // an empty block as ScalableTSDFVolume::OpenVolumeUnit makes it
  std::shared_ptr<integration::UniformTSDFVolume> NewBlock(const Index& i) const {
    return std::make_shared<integration::UniformTSDFVolume>(
        tsdf.volume_unit_length_, tsdf.volume_unit_resolution_, tsdf.sdf_trunc_, tsdf.color_type_,
        i.cast<double>() * tsdf.volume_unit_length_);
  }

  // writes a resident block to a slot of the file and drops it; "" or why not (it stays)
  std::string Spill(const Index& i) {
    if (file == nullptr && (file = std::tmpfile()) == nullptr) {
      return SpillError("create the file (std::tmpfile) for", i, errno);
    }
    const auto unit = tsdf.volume_units_.find(i);
    const std::vector<geometry::TSDFVoxel>& voxels = unit->second.volume_->voxels_;
    std::vector<SpilledVoxel> buffer(voxels.size());
    for (std::size_t k = 0; k < voxels.size(); ++k) {
      const Eigen::Vector3d& c = voxels[k].color_;
      buffer[k] = {voxels[k].tsdf_, voxels[k].weight_, {c(0), c(1), c(2)}};
    }
    const off_t slot = free_slots.empty() ? file_end : free_slots.back();
    errno = 0;
    if (fseeko(file, slot, SEEK_SET) != 0 ||
        std::fwrite(buffer.data(), sizeof(SpilledVoxel), buffer.size(), file) != buffer.size() ||
        std::fflush(file) != 0) {
      const int error = errno;
      std::clearerr(file);
      return SpillError("write", i, error);
    }
    if (slot == file_end) {
      file_end += static_cast<off_t>(buffer.size() * sizeof(SpilledVoxel));
    } else {
      free_slots.pop_back();
    }
    spilled.emplace(i, slot);
    tsdf.volume_units_.erase(unit);
    return "";
  }

  // fills block with spilled block i; "" or why not
  std::string Read(const Index& i, integration::UniformTSDFVolume& block) const {
    std::vector<SpilledVoxel> buffer(block.voxels_.size());
    errno = 0;
    if (fseeko(file, spilled.at(i), SEEK_SET) != 0 ||
        std::fread(buffer.data(), sizeof(SpilledVoxel), buffer.size(), file) != buffer.size()) {
      const int error = errno;
      std::clearerr(file);
      return SpillError("read", i, error);
    }
    for (std::size_t k = 0; k < buffer.size(); ++k) {
      geometry::TSDFVoxel& v = block.voxels_[k];
      v.tsdf_ = buffer[k].tsdf;
      v.weight_ = buffer[k].weight;
      v.color_ = Eigen::Vector3d(buffer[k].rgb[0], buffer[k].rgb[1], buffer[k].rgb[2]);
    }
    return "";
  }

  // makes spilled block i resident again, its slot free; "" or why not (it stays spilled)
  std::string Load(const Index& i) {
    const std::shared_ptr<integration::UniformTSDFVolume> block = NewBlock(i);
    if (std::string error = Read(i, *block); !error.empty()) return error;
    integration::ScalableTSDFVolume::VolumeUnit& unit = tsdf.volume_units_[i];
    unit.volume_ = block;
    unit.index_ = i;
    free_slots.push_back(spilled.at(i));
    spilled.erase(i);
    return "";
  }

  // block i (resident or spilled) reduced to its low x, y and z faces: all that marching cubes
  // reads of it from a -x/-y neighbour's cubes. each cube of the stub itself has a corner off
  // those faces (weight 0), so open3d meshes nothing of it
  std::shared_ptr<integration::UniformTSDFVolume> Stub(const Index& i) const {
    const std::shared_ptr<integration::UniformTSDFVolume> stub = NewBlock(i);
    if (const auto unit = tsdf.volume_units_.find(i); unit != tsdf.volume_units_.end()) {
      stub->voxels_ = unit->second.volume_->voxels_;
    } else if (std::string error = Read(i, *stub); !error.empty()) {
      throw std::runtime_error(error);
    }
    const int n = stub->resolution_;
    for (int x = 1; x < n; ++x) {
      for (int y = 1; y < n; ++y) {
        for (int z = 1; z < n; ++z) stub->voxels_[stub->IndexOf(x, y, z)] = geometry::TSDFVoxel();
      }
    }
    return stub;
  }

  // the mesh of every block, resident and spilled, a tile of block columns at a time: the
  // tile's blocks (resident ones shared, spilled ones read) and stubs of the blocks past its +x
  // and +y borders in one open3d volume, so its cubes see the voxels they see in the whole map
  std::shared_ptr<geometry::TriangleMesh> ExtractTiled(TsdfMeshStats& stats) const {
    using Tile = std::pair<int, int>;
    const auto tile_of = [](const Index& i) {
      return Tile(FloorDiv(i(0), kTile), FloorDiv(i(1), kTile));
    };
    std::map<Tile, std::vector<Index>> tiles;
    for (const auto& unit : tsdf.volume_units_) tiles[tile_of(unit.first)].push_back(unit.first);
    for (const auto& block : spilled) tiles[tile_of(block.first)].push_back(block.first);

    const std::size_t resident_bytes = tsdf.volume_units_.size() * BlockBytes();
    const int res = tsdf.volume_unit_resolution_;
    auto out = std::make_shared<geometry::TriangleMesh>();
    Border border;
    stats.peak_bytes = resident_bytes;
    for (auto& [tile, indices] : tiles) {
      // sorted, so that open3d's map and hence the order of the mesh depend on the blocks alone
      std::sort(indices.begin(), indices.end(), Before);
      integration::ScalableTSDFVolume part(tsdf.voxel_length_, tsdf.sdf_trunc_, tsdf.color_type_,
                                           res, tsdf.depth_sampling_stride_);
      std::size_t allocated = 0;
      for (const Index& i : indices) {
        integration::ScalableTSDFVolume::VolumeUnit& unit = part.volume_units_[i];
        unit.index_ = i;
        if (const auto r = tsdf.volume_units_.find(i); r != tsdf.volume_units_.end()) {
          unit.volume_ = r->second.volume_;
        } else {
          unit.volume_ = NewBlock(i);
          if (std::string error = Read(i, *unit.volume_); !error.empty()) {
            throw std::runtime_error(error);
          }
          ++allocated;
        }
      }
      std::vector<Index> stubs;
      for (const Index& i : indices) {
        for (int d = 1; d < 8; ++d) {
          const Index n = i + Index(d & 1, (d >> 1) & 1, (d >> 2) & 1);
          if (tile_of(n) != tile && Exists(n)) stubs.push_back(n);
        }
      }
      std::sort(stubs.begin(), stubs.end(), Before);
      stubs.erase(std::unique(stubs.begin(), stubs.end()), stubs.end());
      for (const Index& n : stubs) {
        integration::ScalableTSDFVolume::VolumeUnit& unit = part.volume_units_[n];
        unit.index_ = n;
        unit.volume_ = Stub(n);
      }
      allocated += stubs.size();
      stats.peak_bytes = std::max(stats.peak_bytes, resident_bytes + allocated * BlockBytes());
      const Eigen::Vector2i lo = Eigen::Vector2i(tile.first, tile.second) * kTile * res;
      Stitch(*part.ExtractTriangleMesh(), stats.tiles, lo,
             lo + Eigen::Vector2i::Constant(kTile * res), tsdf.voxel_length_, border, *out);
      ++stats.tiles;
    }
    return out;
  }

  integration::ScalableTSDFVolume tsdf;  // the resident blocks
  std::unordered_map<Index, off_t, open3d::utility::hash_eigen<Index>> spilled;  // -> slot
  std::vector<off_t> free_slots;  // of blocks read back: reused before the file grows
  off_t file_end = 0;
  std::FILE* file = nullptr;  // created at the first spill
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
    case TsdfStatus::kSpillFailed:
      return "spill failed";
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
  const Eigen::Matrix4d extrinsic = T_W_C.inverse().matrix();
  const ThreadLimit limit(options_.threads);
  Volume& volume = *volume_;
  auto& units = volume.tsdf.volume_units_;

  // spilled blocks this frame touches are read back first: open3d would start them afresh
  const bool predict = !volume.spilled.empty();
  std::size_t expected = 0;
  if (predict) {
    const IndexSet touched = TouchedBlocks(volume.tsdf, rgbd.depth_, intrinsic, extrinsic);
    std::vector<Index> back;
    for (const Index& i : touched) {
      if (volume.spilled.count(i) != 0) back.push_back(i);
    }
    std::sort(back.begin(), back.end(), Before);
    for (const Index& i : back) {
      if (std::string error = volume.Load(i); !error.empty()) {
        result.status = TsdfStatus::kSpillFailed;
        result.message = error + "; frame not fused";
        return result;
      }
    }
    for (const Index& i : touched) expected += units.count(i) == 0;
    expected += units.size();
  }
  volume.tsdf.Integrate(rgbd, intrinsic, extrinsic);
  ++frames_;
  if (predict && units.size() != expected) {
    result.status = TsdfStatus::kSpillFailed;
    result.message =
        "tsdf spill: open3d opened blocks the prediction of its Integrate missed (has open3d "
        "changed?); a spilled one may now hold a second surface";
  }

  // blocks now out of the radius go to the file, in index order so that its layout is the same
  // each run
  if (std::isinf(options_.resident_radius)) return result;
  const Eigen::Vector2d camera = T_W_C.translation().head<2>();
  const double unit = volume.tsdf.volume_unit_length_;
  std::vector<Index> far;
  for (const auto& [i, block] : units) {
    const Eigen::Vector2d centre = (i.head<2>().cast<double>().array() + 0.5) * unit;
    if ((centre - camera).norm() > options_.resident_radius) far.push_back(i);
  }
  std::sort(far.begin(), far.end(), Before);
  for (const Index& i : far) {
    if (std::string error = volume.Spill(i); !error.empty()) {
      result.status = TsdfStatus::kSpillFailed;
      result.message = error + "; frame fused, blocks kept in memory";
      break;
    }
  }
  return result;
}

TriangleMesh TsdfMap::ExtractMesh(TsdfMeshStats* stats) const {
  const ThreadLimit limit(options_.threads);
  TsdfMeshStats measured;
  std::shared_ptr<open3d::geometry::TriangleMesh> o3d;
  if (volume_->spilled.empty()) {
    o3d = volume_->tsdf.ExtractTriangleMesh();
    measured.peak_bytes = memory_bytes();
  } else {
    o3d = volume_->ExtractTiled(measured);
  }
  o3d->ComputeVertexNormals();
  TriangleMesh mesh;
  mesh.vertices_W = o3d->vertices_;
  mesh.normals_W = o3d->vertex_normals_;
  mesh.colours.reserve(o3d->vertex_colors_.size());
  for (const Eigen::Vector3d& c : o3d->vertex_colors_) mesh.colours.push_back(c.cast<float>());
  mesh.triangles = o3d->triangles_;
  if (stats != nullptr) *stats = measured;
  return mesh;
}

std::size_t TsdfMap::blocks() const { return volume_->tsdf.volume_units_.size(); }

std::size_t TsdfMap::memory_bytes() const { return blocks() * volume_->BlockBytes(); }

std::size_t TsdfMap::spilled_blocks() const { return volume_->spilled.size(); }

}  // namespace lander::mapping
