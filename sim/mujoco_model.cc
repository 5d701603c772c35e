#include "sim/mujoco_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>

namespace lander::sim {
namespace {

void ReportError(const char* message) {
  std::fprintf(stderr, "lander: mujoco error: %s\n", message);
  std::fflush(stderr);
  std::exit(3);
}

void ReportWarning(const char* message) {
  std::fprintf(stderr, "lander: mujoco warning: %s\n", message);
}

// mjVFS holds fixed arrays for 2000 files: too big for the stack
struct VfsDeleter {
  void operator()(mjVFS* vfs) const {
    mj_deleteVFS(vfs);
    delete vfs;
  }
};

// mujoco 2.2.2 gives a heightfield geom no bounding sphere (rbound 0, as for a plane), so every
// tile of a ground is tested against every moving geom in every step: bound each by its box
// about the geom's origin (half sizes in x and y, z from -base to +elevation)
void BoundHeightfields(mjModel* m) {
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_type[g] != mjGEOM_HFIELD) continue;
    const mjtNum* size = m->hfield_size + 4 * m->geom_dataid[g];
    const mjtNum z = std::max(size[2], size[3]);
    m->geom_rbound[g] = std::sqrt(size[0] * size[0] + size[1] * size[1] + z * z);
  }
}

}  // namespace

void InstallMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = ReportError;
    mju_user_warning = ReportWarning;
  });
}

ModelPtr LoadMjcf(const std::string& xml, const std::map<std::string, std::string>& files,
                  const std::string& name) {
  InstallMujocoHandlers();
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  const std::string file = "lander_model.xml";
  auto add = [&](const std::string& file_name, const std::string& bytes) {
    if (file_name.size() >= mjMAXVFSNAME ||
        mj_makeEmptyFileVFS(vfs.get(), file_name.c_str(), static_cast<int>(bytes.size())) != 0) {
      throw std::runtime_error(name + ": cannot hold '" + file_name +
                               "' in mujoco's virtual file system (full, duplicate or long name)");
    }
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), file_name.c_str())], bytes.data(),
                bytes.size());
  };
  add(file, xml);
  for (const auto& [file_name, bytes] : files) add(file_name, bytes);

  char error[1024] = "";
  ModelPtr model(mj_loadXML(file.c_str(), vfs.get(), error, sizeof(error)));
  if (!model) throw std::runtime_error(name + ": " + error);
  BoundHeightfields(model.get());
  return model;
}

int RequireId(const mjModel* m, mjtObj type, const char* name) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) {
    throw std::runtime_error(std::string("model has no ") + mju_type2Str(type) + " named '" + name +
                             "'");
  }
  return id;
}

}  // namespace lander::sim
