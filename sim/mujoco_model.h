#pragma once

#include <mujoco/mujoco.h>

#include <map>
#include <memory>
#include <string>

namespace lander::sim {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// replaces mujoco's default handlers, which print "press enter to exit" and wait on stdin (a hang
// in ci): errors are reported on stderr and end the process with exit status 3; warnings are
// reported and the run goes on. safe to call more than once.
void InstallMujocoHandlers();

// compiles an MJCF document held in memory, with the files it names (bare name -> bytes), through
// a virtual file system, so nothing is written to disk; throws std::runtime_error carrying
// mujoco's message and the document's name. heightfield geoms get the bounding radius mujoco
// leaves 0, so collision and culling can skip those far away
ModelPtr LoadMjcf(const std::string& xml, const std::map<std::string, std::string>& files,
                  const std::string& name);

// id of a named object, or throws std::runtime_error naming what is missing
int RequireId(const mjModel* m, mjtObj type, const char* name);

}  // namespace lander::sim
